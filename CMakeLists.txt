cmake_minimum_required(VERSION 3.25)
project(mechgen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The tests (GoogleTest, MuJoCo) and the benchmarks (Google Benchmark, MuJoCo) are the only users
# of those packages: with both OFF, the generator and the runtime build and install without them.
option(MECHGEN_BUILD_TESTS "Build the test suites (tests/: GoogleTest, MuJoCo)" ON)
option(MECHGEN_BUILD_BENCHMARKS "Build the benchmarks (bench/: Google Benchmark, MuJoCo)" ON)
# find_package(MuJoCo MODULE), in tests/ and bench/ only, reads cmake/FindMuJoCo.cmake.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

# The project's own code is warning-free; so is the code it emits (compiled with the same flags).
# Every target of the project links mechgen_warnings PRIVATE: the flags apply to its own sources
# and never reach a target linking it (nor, through the installed package, a user's).
add_library(mechgen_warnings INTERFACE)
target_compile_options(mechgen_warnings INTERFACE -Wall -Wextra -Werror)
# The flags were the variable MECHGEN_WARNINGS once; a target still passing it would build
# without them, silently: reading it stops the configure instead.
function(mechgen_warnings_variable_is_gone variable access)
  if(access MATCHES "READ")
    message(FATAL_ERROR "${variable} is gone: link the target with mechgen_warnings instead "
                        "(target_link_libraries(<target> PRIVATE mechgen_warnings))")
  endif()
endfunction()
variable_watch(MECHGEN_WARNINGS mechgen_warnings_variable_is_gone)

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle>=3)  # SHA-256: mechsim's cache of compiled descriptions
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_path(KAINJOW_MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)
add_library(kainjow_mustache INTERFACE)
target_include_directories(kainjow_mustache SYSTEM INTERFACE ${KAINJOW_MUSTACHE_INCLUDE_DIR})

# Where `cmake --install` puts things (cmake/install.cmake); the generator finds its installed
# templates relative to its own executable.
include(GNUInstallDirs)
set(MECHGEN_INSTALL_TEMPLATEDIR ${CMAKE_INSTALL_DATADIR}/mechgen/templates)

add_subdirectory(generator)

# ---- the built-in kernel sets -----------------------------------------------------------
# Every description in mechanisms/ has its kernels committed in generated/. The build emits
# them afresh into the build folder (again whenever the description, a part it includes, a
# template or the generator changes) and compiles those; the test generated_is_fresh.* fails
# when the committed copy (or a description's derivation report, generated/<name>.md) differs,
# and `cmake --build build --target regenerate` refreshes both.
set(MECHGEN_MECHANISMS delta delta_balanced delta_rods five_bar five_bar_balanced point_mass rr rr_balanced rr_masses
    spatial_arm spring_arm_balanced five_bar_springs)
# Kernel sets: every mechanism, plus variants of a description generated with other options.
# five_bar_counter_masses: the balanced five-bar's description with its counter-masses as free
# parameters (--no-balance), a plant whose counter-masses stay put when its payload changes.
# rr_folded, five_bar_folded: the kernels with the parameters folded in (--fold-parameters), for
# the benchmarks (docs/performance.md); not registered with the runtime by name.
# spring_arm: the spring-balanced arm's description with its stiffness free (--no-balance), a plant
# whose spring does work. five_bar_springs_free: the same for the spring-balanced five-bar (its six
# stiffnesses free), for regressor_test (a balanced g# is 0: the springs' part is the plant's); not
# registered.
set(MECHGEN_KERNELS ${MECHGEN_MECHANISMS} five_bar_counter_masses spring_arm five_bar_springs_free rr_folded
    five_bar_folded)
# The kernel sets the runtime's registry knows by name (`mechsim list`): the one list of them, which
# runtime/CMakeLists.txt writes into the header runtime/registry.cpp includes.
set(MECHGEN_REGISTERED ${MECHGEN_MECHANISMS} five_bar_counter_masses spring_arm)
foreach(name IN LISTS MECHGEN_MECHANISMS)
  set(MECHGEN_KERNEL_${name}_DESCRIPTION ${name})
  set(MECHGEN_KERNEL_${name}_OPTIONS "")
endforeach()
set(MECHGEN_KERNEL_five_bar_counter_masses_DESCRIPTION five_bar_balanced)
set(MECHGEN_KERNEL_five_bar_counter_masses_OPTIONS --no-balance --name five_bar_counter_masses)
set(MECHGEN_KERNEL_spring_arm_DESCRIPTION spring_arm_balanced)
set(MECHGEN_KERNEL_spring_arm_OPTIONS --no-balance --name spring_arm)
set(MECHGEN_KERNEL_five_bar_springs_free_DESCRIPTION five_bar_springs)
set(MECHGEN_KERNEL_five_bar_springs_free_OPTIONS --no-balance --name five_bar_springs_free)
set(MECHGEN_KERNEL_rr_folded_DESCRIPTION rr)
set(MECHGEN_KERNEL_rr_folded_OPTIONS --fold-parameters --name rr_folded)
set(MECHGEN_KERNEL_five_bar_folded_DESCRIPTION five_bar)
set(MECHGEN_KERNEL_five_bar_folded_OPTIONS --fold-parameters --name five_bar_folded)
# Every built-in kernel set has the regressor in base parameters (mechgen --regressor), so that
# regressor_test, kernel_contract_test and the benchmarks cover it on all of them; the chains of
# the generation benchmark (mechanisms/bench/) are generated without it.
foreach(name IN LISTS MECHGEN_KERNELS)
  list(APPEND MECHGEN_KERNEL_${name}_OPTIONS --regressor)
endforeach()
# The derivation report of each description, committed beside its kernels (a variant's would
# repeat its description's: the report shows the derivation before --fold-parameters).
foreach(name IN LISTS MECHGEN_KERNELS)
  set(MECHGEN_KERNEL_${name}_REPORT)
  if(name IN_LIST MECHGEN_MECHANISMS)
    set(MECHGEN_KERNEL_${name}_REPORT --report ${CMAKE_SOURCE_DIR}/generated/${name}.md)
  endif()
endforeach()

# Before the kernels: mechgen_add_model() below links the runtime (mechgen::runtime).
add_subdirectory(runtime)

# Each kernel set is the library mechgen_model_<name>, made by the function users call
# (cmake/mechgen_add_model.cmake) with the in-tree generator and runtime under the installed
# package's names (ALIAS targets) and the source tree's templates.
include(cmake/mechgen_add_model.cmake)
set(MECHGEN_MODEL_TARGETS)
foreach(name IN LISTS MECHGEN_KERNELS)
  # A variant's name goes to NAME, which passes it as --name.
  set(name_argument)
  set(options ${MECHGEN_KERNEL_${name}_OPTIONS})
  if(NOT name STREQUAL MECHGEN_KERNEL_${name}_DESCRIPTION)
    set(name_argument NAME ${name})
    list(REMOVE_ITEM options --name ${name})
  endif()
  mechgen_add_model(mechgen_model_${name} mechanisms/${MECHGEN_KERNEL_${name}_DESCRIPTION}.yaml ${name_argument}
                    OPTIONS --templates ${PROJECT_SOURCE_DIR}/templates ${options})
  target_link_libraries(mechgen_model_${name} PRIVATE mechgen_warnings)
  list(APPEND MECHGEN_MODEL_TARGETS mechgen_model_${name})
endforeach()
# Every built-in kernel set, for the registry (runtime/), the tests and the benchmarks.
add_library(mechgen_models INTERFACE)
target_link_libraries(mechgen_models INTERFACE ${MECHGEN_MODEL_TARGETS})

# The tools over the runtime (not installed as a library): mechsim, mechgen_study and what they share.
add_subdirectory(tools)

add_custom_target(regenerate
  COMMENT "refresh the committed kernels and derivation reports in generated/")
foreach(name IN LISTS MECHGEN_KERNELS)
  add_custom_command(TARGET regenerate POST_BUILD
    COMMAND mechgen ${CMAKE_SOURCE_DIR}/mechanisms/${MECHGEN_KERNEL_${name}_DESCRIPTION}.yaml
            -o ${CMAKE_SOURCE_DIR}/generated --templates ${CMAKE_SOURCE_DIR}/templates
            ${MECHGEN_KERNEL_${name}_REPORT}
            ${MECHGEN_KERNEL_${name}_OPTIONS}
    VERBATIM)
endforeach()
add_dependencies(regenerate mechgen)

if(MECHGEN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
include(cmake/install.cmake)

if(MECHGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
