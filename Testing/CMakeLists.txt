# Tests: Core (VTK-free unit tests with brute-force oracles), Cxx (VTK filters), Python.
add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Benchmarks)
