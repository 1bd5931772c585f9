# Benchmarks: programs that print the measured tables of Testing/Benchmarks/README.md.
# Each also runs as a CTest test that fails when its documented goal is not met.

# One benchmark program: NAME.cxx linked with the core and the test meshes (and LIBRARIES),
# the project's warnings, the Testing/ folders of INCLUDES on its include path, DATA: the
# bundled meshes' folder as CURVATURECYCLES_DATA_DIR, CLI: the command-line tool's path as
# CURVATURECYCLES_CLI_PATH (built first); its CTest run is TEST (by default
# Benchmark-<NAME less "Bench">Smoke) with the arguments ARGS.
function(curvaturecycles_add_benchmark name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "DATA;CLI" "TEST" "ARGS;INCLUDES;LIBRARIES")
  add_executable(${name} ${name}.cxx)
  foreach (folder IN LISTS arg_INCLUDES)
    target_include_directories(${name} PRIVATE "${CMAKE_SOURCE_DIR}/${folder}")
  endforeach ()
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} CurvatureCycles::Core
    CurvatureCyclesTestMeshes)
  target_compile_options(${name} PRIVATE ${curvaturecycles_warning_flags})
  if (arg_DATA)
    target_compile_definitions(${name} PRIVATE
      CURVATURECYCLES_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")
  endif ()
  if (arg_CLI)
    target_compile_definitions(${name} PRIVATE
      CURVATURECYCLES_CLI_PATH="$<TARGET_FILE:curvature-cycles>")
    add_dependencies(${name} curvature-cycles)
  endif ()
  if (NOT arg_TEST)
    string(REGEX REPLACE "^Bench" "" short "${name}")
    set(arg_TEST "Benchmark-${short}Smoke")
  endif ()
  add_test(NAME ${arg_TEST} COMMAND ${name} ${arg_ARGS})
endfunction ()

# Sec. 5 estimator accuracy on analytic surfaces (VTK-free, core only).
curvaturecycles_add_benchmark(BenchCurvatureAccuracy TEST Benchmark-CurvatureAccuracy
  INCLUDES Testing/Core)

# Sec. 4.1: contour walk and O(1) crossing query against the push-off count (issue 7).
# Run by hand for the table; the CTest run checks agreement on a small torus only.
curvaturecycles_add_benchmark(BenchContourCrossing ARGS --smoke INCLUDES Testing/Core)

# Issue 3: alignment of the min, max, uniform and merged cycle sets with the principal
# directions (VTK filters), geometric and weighted length measures. Run by hand for the
# table in README.md ("Cycle alignment"); the CTest run is the analytic torus only.
curvaturecycles_add_benchmark(BenchCycleAlignment ARGS --smoke INCLUDES Testing/Core Testing/Cxx
  LIBRARIES CurvatureCycles::Filters VTK::FiltersCore VTK::IOGeometry DATA)

# Issue 5: stage timings of the whole pipeline on generated meshes (Testing/Meshes/BenchMeshes.h), one
# thread and all cores, peak memory, and the command-line tool's peak memory on 2M faces.
# Run by hand (README.md, "Performance"); the CTest run is a correctness smoke test on a
# tiny mesh (2g cycles, identical selections and thread counts) and asserts no time.
curvaturecycles_add_benchmark(BenchPipeline ARGS --smoke LIBRARIES VTK::CommonCore CLI)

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
curvaturecycles_add_benchmark(BenchShortestBasis ARGS --smoke
  LIBRARIES CurvatureCycles::Filters VTK::CommonCore VTK::IOGeometry VTK::IOPLY VTK::IOXML DATA)
# Issue 12: the globally smooth cross field (Filters/Core/CrossField.h): accuracy and
# singularities on analytic and noisy surfaces against today's frame, and the field's time
# on the ~500k-face mesh with 1 and 2 threads (vtkSMPTools partitions the loops). Run by hand
# for the tables in README.md ("Cross field"); the CTest run is the tiny mesh only.
curvaturecycles_add_benchmark(BenchCrossField ARGS --smoke INCLUDES Testing/Core
  LIBRARIES VTK::CommonCore)

# Issue 13: handle / tunnel classification against the cycle stage, the three loop filters,
# seam lengths against the tree-cotree and a libigl-style cut graph, the command line with
# the loop flags. Run by hand (README.md, "Handles, tunnels and disks"); the CTest run is
# the tiny mesh (labels, checks, disks) and asserts no time.
curvaturecycles_add_benchmark(BenchLoops ARGS --smoke INCLUDES Testing/Core
  LIBRARIES CurvatureCycles::Filters VTK::CommonCore VTK::CommonDataModel CLI)
# Issue 16 item 3: MB/s of the mesh readers (new parser, new VTK readers, VTK's and the
# former OFF reader) on OFF/OBJ/PLY files of the genus-4 benchmark mesh, and the CLI as a
# whole process. Run by hand for the table in README.md ("Mesh readers"); the CTest run
# checks on a tiny mesh that every reader gives the same surface and times nothing.
curvaturecycles_add_benchmark(BenchMeshReaders ARGS --smoke --workdir "${CMAKE_CURRENT_BINARY_DIR}"
  INCLUDES Testing/Cxx
  LIBRARIES CurvatureCycles::Filters VTK::CommonCore VTK::FiltersCore VTK::IOGeometry VTK::IOPLY)

# Issue 12: route angle, edge angle and length of the default, min, merged, Euclidean
# shortest and nearer-metric shortest sets, Laplacian and optimal fields (README.md,
# "Curvature-aware bases"). Run by hand on OFF files; the CTest run is the generated animal
# (2g cycles in every set, Poincare-Hopf of the optimal field).
curvaturecycles_add_benchmark(BenchCurvatureBasis ARGS --smoke INCLUDES Testing/Core
  LIBRARIES CurvatureCycles::Filters VTK::CommonCore VTK::CommonDataModel)
# Issue 13: where the g + g handle-and-tunnel loops come from (the typed stream or its
# fallback), the stream's size and the loops' lengths, on OFF files or genus4. Run by hand
# for README.md ("Handles, tunnels and disks"); the CTest run checks on the tiny mesh that
# the per-root typed reduction gives the unreduced stream's loops (no time asserted).
curvaturecycles_add_benchmark(BenchTypedBasis ARGS --smoke INCLUDES Testing/Core
  LIBRARIES VTK::CommonCore)
# Issue 13: the self-intersection search of the loop filters (CheckEmbedding) on its own, by
# step, with the tested pairs by what they share and every component's result. Run by hand
# for README.md (issue 13, section 17); the CTest run is the generated bracket, once.
curvaturecycles_add_benchmark(BenchEmbedding ARGS --smoke LIBRARIES VTK::CommonCore)
