# Benchmarks (Google Benchmark): built with the project, never run by ctest (README: Performance).
#   build/bench/mechgen_bench --benchmark_min_time=0.5 --benchmark_format=json
find_package(benchmark REQUIRED)
add_executable(mechgen_bench forward_dynamics_bench.cpp control_bench.cpp generation_bench.cpp)
target_include_directories(mechgen_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_include_directories(mechgen_bench SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(mechgen_bench PRIVATE mechgen_builtin mechgen_core ${MUJOCO_LIBRARY} benchmark::benchmark_main
                      mechgen_warnings)
target_compile_definitions(mechgen_bench PRIVATE MECHGEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
