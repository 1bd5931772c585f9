# Benchmarks: programs that print the measured tables of Testing/Benchmarks/README.md.
# Each also runs as a CTest test that fails when its documented goal is not met.

# Sec. 5 estimator accuracy on analytic surfaces (VTK-free, core only).
add_executable(BenchCurvatureAccuracy BenchCurvatureAccuracy.cxx)
target_include_directories(BenchCurvatureAccuracy PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Core")
target_link_libraries(BenchCurvatureAccuracy PRIVATE CurvatureCycles::Core CurvatureCyclesTestMeshes)
target_compile_options(BenchCurvatureAccuracy PRIVATE ${curvaturecycles_warning_flags})
add_test(NAME Benchmark-CurvatureAccuracy COMMAND BenchCurvatureAccuracy)

# Sec. 4.1: contour walk and O(1) crossing query against the push-off count (issue 7).
# Run by hand for the table; the CTest run checks agreement on a small torus only.
add_executable(BenchContourCrossing BenchContourCrossing.cxx)
target_include_directories(BenchContourCrossing PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Core")
target_link_libraries(BenchContourCrossing PRIVATE CurvatureCycles::Core CurvatureCyclesTestMeshes)
target_compile_options(BenchContourCrossing PRIVATE ${curvaturecycles_warning_flags})
add_test(NAME Benchmark-ContourCrossingSmoke COMMAND BenchContourCrossing --smoke)

# Issue 3: alignment of the min, max, uniform and merged cycle sets with the principal
# directions (VTK filters), geometric and weighted length measures. Run by hand for the
# table in README.md ("Cycle alignment"); the CTest run is the analytic torus only.
add_executable(BenchCycleAlignment BenchCycleAlignment.cxx)
target_include_directories(BenchCycleAlignment PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Core"
  "${CMAKE_SOURCE_DIR}/Testing/Cxx")
target_link_libraries(BenchCycleAlignment PRIVATE CurvatureCycles::Filters CurvatureCycles::Core
  CurvatureCyclesTestMeshes VTK::FiltersCore VTK::IOGeometry)
target_compile_options(BenchCycleAlignment PRIVATE ${curvaturecycles_warning_flags})
target_compile_definitions(BenchCycleAlignment PRIVATE
  CURVATURECYCLES_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")
add_test(NAME Benchmark-CycleAlignmentSmoke COMMAND BenchCycleAlignment --smoke)

# Issue 5: stage timings of the whole pipeline on generated meshes (Testing/Meshes/BenchMeshes.h), one
# thread and all cores, peak memory, and the command-line tool's peak memory on 2M faces.
# Run by hand (README.md, "Performance"); the CTest run is a correctness smoke test on a
# tiny mesh (2g cycles, identical selections and thread counts) and asserts no time.
add_executable(BenchPipeline BenchPipeline.cxx)
target_link_libraries(BenchPipeline PRIVATE CurvatureCycles::Core CurvatureCyclesTestMeshes VTK::CommonCore)
target_compile_options(BenchPipeline PRIVATE ${curvaturecycles_warning_flags})
target_compile_definitions(BenchPipeline PRIVATE
  CURVATURECYCLES_CLI_PATH="$<TARGET_FILE:curvature-cycles>")
add_dependencies(BenchPipeline curvature-cycles)
add_test(NAME Benchmark-PipelineSmoke COMMAND BenchPipeline --smoke)

# Optional peer (issue 5): CGAL's Surface_mesh_topology on the same meshes, only where
# Debian's libcgal-dev is installed. Run by hand; no CTest entry (it only prints timings).
find_package(CGAL QUIET)
if (CGAL_FOUND)
  # HugePageNew.cxx: the allocator of curvature-cycles, for both sides (see the program).
  add_executable(BenchCgalTopology BenchCgalTopology.cxx
    "${CMAKE_SOURCE_DIR}/Filters/Core/HugePageNew.cxx")
  target_link_libraries(BenchCgalTopology PRIVATE CurvatureCycles::Core CurvatureCyclesTestMeshes CGAL::CGAL)
endif ()

# Issue 11: the shortest homology basis against the paper's cycles, exact and certified,
# on the bundled and the generated meshes. Run by hand for the table in README.md
# ("Shortest homology basis"); the CTest run is a correctness smoke test (no time asserted).
add_executable(BenchShortestBasis BenchShortestBasis.cxx)
target_link_libraries(BenchShortestBasis PRIVATE CurvatureCycles::Filters CurvatureCycles::Core
  CurvatureCyclesTestMeshes VTK::CommonCore VTK::IOGeometry VTK::IOPLY VTK::IOXML)
target_compile_options(BenchShortestBasis PRIVATE ${curvaturecycles_warning_flags})
target_compile_definitions(BenchShortestBasis PRIVATE
  CURVATURECYCLES_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")
add_test(NAME Benchmark-ShortestBasisSmoke COMMAND BenchShortestBasis --smoke)
# Issue 12: the globally smooth cross field (Filters/Core/CrossField.h): accuracy and
# singularities on analytic and noisy surfaces against today's frame, and the field's time
# on the ~500k-face mesh with 1 and 2 threads (vtkSMPTools partitions the loops). Run by hand
# for the tables in README.md ("Cross field"); the CTest run is the tiny mesh only.
add_executable(BenchCrossField BenchCrossField.cxx)
target_include_directories(BenchCrossField PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Core")
target_link_libraries(BenchCrossField PRIVATE CurvatureCycles::Core CurvatureCyclesTestMeshes
  VTK::CommonCore)
target_compile_options(BenchCrossField PRIVATE ${curvaturecycles_warning_flags})
add_test(NAME Benchmark-CrossFieldSmoke COMMAND BenchCrossField --smoke)

# Issue 13: handle / tunnel classification against the cycle stage, the three loop filters,
# seam lengths against the tree-cotree and a libigl-style cut graph, the command line with
# the loop flags. Run by hand (README.md, "Handles, tunnels and disks"); the CTest run is
# the tiny mesh (labels, checks, disks) and asserts no time.
add_executable(BenchLoops BenchLoops.cxx)
target_include_directories(BenchLoops PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Core")
target_link_libraries(BenchLoops PRIVATE CurvatureCycles::Filters CurvatureCycles::Core
  CurvatureCyclesTestMeshes VTK::CommonCore VTK::CommonDataModel)
target_compile_options(BenchLoops PRIVATE ${curvaturecycles_warning_flags})
target_compile_definitions(BenchLoops PRIVATE
  CURVATURECYCLES_CLI_PATH="$<TARGET_FILE:curvature-cycles>")
add_dependencies(BenchLoops curvature-cycles)
add_test(NAME Benchmark-LoopsSmoke COMMAND BenchLoops --smoke)
# Issue 16 item 3: MB/s of the mesh readers (new parser, new VTK readers, VTK's and the
# former OFF reader) on OFF/OBJ/PLY files of the genus-4 benchmark mesh, and the CLI as a
# whole process. Run by hand for the table in README.md ("Mesh readers"); the CTest run
# checks on a tiny mesh that every reader gives the same surface and times nothing.
add_executable(BenchMeshReaders BenchMeshReaders.cxx)
target_include_directories(BenchMeshReaders PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Cxx")
target_link_libraries(BenchMeshReaders PRIVATE CurvatureCycles::Filters CurvatureCycles::Core
  CurvatureCyclesTestMeshes VTK::CommonCore VTK::FiltersCore VTK::IOGeometry VTK::IOPLY)
target_compile_options(BenchMeshReaders PRIVATE ${curvaturecycles_warning_flags})
add_test(NAME Benchmark-MeshReadersSmoke
  COMMAND BenchMeshReaders --smoke --workdir "${CMAKE_CURRENT_BINARY_DIR}")

# Issue 12: route angle, edge angle and length of the default, min, merged, Euclidean
# shortest and nearer-metric shortest sets, Laplacian and optimal fields (README.md,
# "Curvature-aware bases"). Run by hand on OFF files; the CTest run is the generated animal
# (2g cycles in every set, Poincare-Hopf of the optimal field).
add_executable(BenchCurvatureBasis BenchCurvatureBasis.cxx)
target_include_directories(BenchCurvatureBasis PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Core")
target_link_libraries(BenchCurvatureBasis PRIVATE CurvatureCycles::Filters CurvatureCycles::Core
  CurvatureCyclesTestMeshes VTK::CommonCore VTK::CommonDataModel)
target_compile_options(BenchCurvatureBasis PRIVATE ${curvaturecycles_warning_flags})
add_test(NAME Benchmark-CurvatureBasisSmoke COMMAND BenchCurvatureBasis --smoke)
# Issue 13: where the g + g handle-and-tunnel loops come from (the typed stream or its
# fallback), the stream's size and the loops' lengths, on OFF files or genus4. Run by hand
# for README.md ("Handles, tunnels and disks"); the CTest run checks on the tiny mesh that
# the per-root typed reduction gives the unreduced stream's loops (no time asserted).
add_executable(BenchTypedBasis BenchTypedBasis.cxx)
target_include_directories(BenchTypedBasis PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Core")
target_link_libraries(BenchTypedBasis PRIVATE CurvatureCycles::Core CurvatureCyclesTestMeshes
  VTK::CommonCore)
target_compile_options(BenchTypedBasis PRIVATE ${curvaturecycles_warning_flags})
add_test(NAME Benchmark-TypedBasisSmoke COMMAND BenchTypedBasis --smoke)
