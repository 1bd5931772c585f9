# Benchmarks: programs that print the measured tables of Testing/Benchmarks/README.md.
# Each also runs as a CTest test that fails when its documented goal is not met.

# Sec. 5 estimator accuracy on analytic surfaces (VTK-free, core only).
add_executable(BenchCurvatureAccuracy BenchCurvatureAccuracy.cxx)
target_include_directories(BenchCurvatureAccuracy PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Core")
target_link_libraries(BenchCurvatureAccuracy PRIVATE CurvatureCyclesCore)
target_compile_options(BenchCurvatureAccuracy PRIVATE ${curvaturecycles_warning_flags})
add_test(NAME Benchmark-CurvatureAccuracy COMMAND BenchCurvatureAccuracy)
