# Benchmarks (Google Benchmark): built with the project, never run by ctest (docs/performance.md).
#   build/bench/mechgen_bench --benchmark_min_time=0.5 --benchmark_format=json
# Not found: say how to build without the benchmarks rather than only that the package is missing.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(FATAL_ERROR "The benchmarks need Google Benchmark (Debian: libbenchmark-dev, which scripts/bootstrap.sh "
                      "installs); configure with -DMECHGEN_BUILD_BENCHMARKS=OFF to build without them.")
endif()
find_package(MuJoCo MODULE REQUIRED)  # the reference engine (cmake/FindMuJoCo.cmake)
add_executable(mechgen_bench forward_dynamics_bench.cpp control_bench.cpp generation_bench.cpp regressor_bench.cpp)
target_include_directories(mechgen_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_include_directories(mechgen_bench SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(mechgen_bench PRIVATE mechgen_builtin mechgen_core ${MUJOCO_LIBRARY} benchmark::benchmark_main
                      mechgen_warnings)
target_compile_definitions(mechgen_bench PRIVATE MECHGEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
