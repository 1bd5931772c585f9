# VTK-free unit tests of the algorithm core: each links CurvatureCycles::Core and the test
# surfaces of Testing/Meshes (the one place for generated test meshes), nothing of VTK.
set(core_tests
  TestSurfaceMesh
  TestPrepareSurface
  TestSpanningTree
  TestCographBridges
  TestTreeLca
  TestWeightedCycleLength
  TestGeneratorSelection
  TestFundamentalCyclesCore
  TestContourCrossing
  TestCyclePairing
  TestCurvatureFrame
  TestCrossField
  TestConnectionMultigrid
  TestAlignment
  TestEdgeWeighting
  TestRandomSurfaces
  TestHomologyAnnotation
  TestShortestBasis
  TestLinking
  TestEmbedding
  TestMeshFileParsing
  TestPieceMerging
  TestGhostRings
  TestStageTimes
  TestCombinedBasis
  )
foreach (test IN LISTS core_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE CurvatureCycles::Core CurvatureCyclesTestMeshes)
  target_compile_options(${test} PRIVATE ${curvaturecycles_warning_flags})
  add_test(NAME Core-${test} COMMAND ${test})
endforeach ()
# TestCrossField runs the field on std::threads to check determinism across thread counts.
find_package(Threads REQUIRED)
target_link_libraries(TestCrossField PRIVATE Threads::Threads)
target_link_libraries(TestConnectionMultigrid PRIVATE Threads::Threads)
# TestShortestBasis: std::threads for the For hook.
target_link_libraries(TestShortestBasis PRIVATE Threads::Threads)

# Handles, tunnels and surgery along loops (issue 13), on the generated surfaces of
# Testing/Meshes as well.
foreach (test IN ITEMS TestHandleTunnel TestSurgery TestTypedBasis)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE CurvatureCycles::Core CurvatureCyclesTestMeshes)
  target_compile_options(${test} PRIVATE ${curvaturecycles_warning_flags})
  add_test(NAME Core-${test} COMMAND ${test})
endforeach ()
target_link_libraries(TestSurgery PRIVATE Threads::Threads)

# The executable's operator new of Filters/Core/HugePageNew.cxx (issue 16), linked into
# this test as it is into curvature-cycles.
add_executable(TestHugePageNew TestHugePageNew.cxx "${CMAKE_SOURCE_DIR}/Filters/Core/HugePageNew.cxx")
target_link_libraries(TestHugePageNew PRIVATE CurvatureCycles::Core)
target_compile_options(TestHugePageNew PRIVATE ${curvaturecycles_warning_flags})
add_test(NAME Core-TestHugePageNew COMMAND TestHugePageNew)
