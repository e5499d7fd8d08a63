# An out-of-tree project built against an installed mechgen only:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<mechgen prefix> && cmake --build build
#   ./build/three_link_controller
cmake_minimum_required(VERSION 3.25)
project(three_link_balanced LANGUAGES CXX)

find_package(mechgen 0.1 CONFIG REQUIRED)

# The controller's model: the description as written, balanced (its counter-masses follow its
# payload, so gravity does no work: g# = 0).
mechgen_add_model(three_link_balanced_kernels three_link_balanced.yaml)
# The plant: the same description with the counter-masses as free parameters (--no-balance), so
# that a payload the controller does not know unbalances it.
mechgen_add_model(three_link_plant_kernels three_link_balanced.yaml NAME three_link_plant OPTIONS --no-balance)

add_executable(three_link_controller controller.cpp)
target_link_libraries(three_link_controller PRIVATE three_link_balanced_kernels three_link_plant_kernels)
