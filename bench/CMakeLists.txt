# Benchmarks (Google Benchmark): built with the project, never run by ctest.
#   build/bench/mechgen_bench --benchmark_min_time=0.2
find_package(benchmark REQUIRED)
add_executable(mechgen_bench forward_dynamics_bench.cpp)
target_link_libraries(mechgen_bench PRIVATE mechgen_runtime benchmark::benchmark_main)
target_compile_options(mechgen_bench PRIVATE ${MECHGEN_WARNINGS})
