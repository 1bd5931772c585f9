# The VTK-free algorithm core: plain C++17 on flat arrays, Eigen for small linear algebra.
# It must never include a VTK header (Testing/Core checks it builds without VTK).
set(curvaturecycles_core_sources
  SurfaceMesh.cxx
  SpanningTree.cxx
  Cograph.cxx
  TreeLca.cxx
  GeneratorSelection.cxx
  CycleTightening.cxx
  FundamentalCycles.cxx
  Intersection.cxx
  MeshRepair.cxx
  PrepareSurface.cxx
  StageTimes.cxx
  # Curvature frame and edge weights (paper Sec. 5)
  CurvatureFrame.cxx
  CrossField.cxx
  EdgeWeighting.cxx
  # Route and edge angle of cycles against the frame (issue 12)
  Alignment.cxx
  # Cycle pairing and merging (paper Sec. 4)
  ContourCrossing.cxx
  CyclePairing.cxx
  # Shortest homology basis (Erickson-Whittlesey greedy, issue 11)
  HomologyAnnotation.cxx
  SigmaSearch.cxx
  ShortestBasis.cxx
  CycleBasis.cxx
  # Handles and tunnels by linking numbers, surgery along loops (beyond Sec. 4)
  Embedding.cxx
  Linking.cxx
  # Pieces of a distributed surface: the gather's merging and ghost-ring growth (MPI runs;
  # the MPI calls themselves are in Filters/Parallel)
  PieceMerging.cxx
  GhostRings.cxx
  HandleTunnel.cxx
  Surgery.cxx
  # Mesh files (OFF, OBJ, PLY) parsed into a PolygonSoup for the readers
  HugePages.cxx
  MappedFile.cxx
  MeshFileParsing.cxx
  ObjParsing.cxx
  OffParsing.cxx
  PlyParsing.cxx
  # One greedy over the Euclidean and the curvature-aware candidates (issue 12)
  CombinedBasis.cxx
  )

# One library, CurvatureCycles::Core (target CurvatureCyclesCore), linked once by everything
# that uses it: shared like the module in the default build (BUILD_SHARED_LIBS), so that a
# test or tool that links the module and the core has one copy of each; installed and
# exported with the module (find_package(CurvatureCycles)). The ParaView plugin build links
# it statically into the plugin's module library, its only user there, so that the plugin
# stays one folder of libraries.
if (CURVATURECYCLES_PARAVIEW_PLUGIN)
  set(curvaturecycles_core_type STATIC)
else ()
  set(curvaturecycles_core_type) # BUILD_SHARED_LIBS decides
endif ()
add_library(CurvatureCyclesCore ${curvaturecycles_core_type} ${curvaturecycles_core_sources})
add_library(CurvatureCycles::Core ALIAS CurvatureCyclesCore)
set_target_properties(CurvatureCyclesCore PROPERTIES
  EXPORT_NAME Core
  VERSION "${PROJECT_VERSION}"
  SOVERSION 1)
target_include_directories(CurvatureCyclesCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/curvaturecycles>")
# Public: CrossField.h and Embedding.h use Eigen types.
target_link_libraries(CurvatureCyclesCore PUBLIC Eigen3::Eigen)
target_compile_options(CurvatureCyclesCore PRIVATE ${curvaturecycles_warning_flags})
# Boost.Graph (header only) for Edmonds' matching in CyclePairing.cxx; include directories
# only, so that no imported target enters the link interface (and the installed package).
find_package(Boost 1.74 REQUIRED)
target_include_directories(CurvatureCyclesCore SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})

if (NOT CURVATURECYCLES_PARAVIEW_PLUGIN)
  install(TARGETS CurvatureCyclesCore
    EXPORT CurvatureCycles
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  # Every header of the core, next to the module's (none of the names clash).
  file(GLOB curvaturecycles_core_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
  install(FILES ${curvaturecycles_core_headers}
    DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/curvaturecycles")
endif ()
