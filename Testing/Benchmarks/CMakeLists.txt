# Benchmarks: programs that print the measured tables of Testing/Benchmarks/README.md.
# Each also runs as a CTest test that fails when its documented goal is not met.

# Sec. 5 estimator accuracy on analytic surfaces (VTK-free, core only).
add_executable(BenchCurvatureAccuracy BenchCurvatureAccuracy.cxx)
target_include_directories(BenchCurvatureAccuracy PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Core")
target_link_libraries(BenchCurvatureAccuracy PRIVATE CurvatureCyclesCore)
target_compile_options(BenchCurvatureAccuracy PRIVATE ${curvaturecycles_warning_flags})
add_test(NAME Benchmark-CurvatureAccuracy COMMAND BenchCurvatureAccuracy)

# Sec. 4.1: contour walk and O(1) crossing query against the push-off count (issue 7).
# Run by hand for the table; the CTest run checks agreement on a small torus only.
add_executable(BenchContourCrossing BenchContourCrossing.cxx)
target_include_directories(BenchContourCrossing PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Core")
target_link_libraries(BenchContourCrossing PRIVATE CurvatureCyclesCore)
target_compile_options(BenchContourCrossing PRIVATE ${curvaturecycles_warning_flags})
add_test(NAME Benchmark-ContourCrossingSmoke COMMAND BenchContourCrossing --smoke)
