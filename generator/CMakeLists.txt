# The GiNaC program: description -> derivation -> CSE -> emitted text (and the derivation report).
include(${CMAKE_CURRENT_SOURCE_DIR}/loader_sources.cmake)
# Temporaries that SIGINT, SIGTERM and SIGHUP do not leave behind, for mechgen's outputs and for
# mechsim's builds of compiled descriptions (tools/module_build.cpp): no GiNaC in it.
add_library(mechgen_signal_cleanup STATIC remove_on_signal.cpp)
target_include_directories(mechgen_signal_cleanup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mechgen_signal_cleanup PRIVATE mechgen_warnings)
add_library(mechgen_core STATIC
  ${MECHGEN_LOADER_SOURCES}
  progress.cpp
  kinematics.cpp
  gibbs_appell.cpp
  mechanism_model.cpp
  balancing.cpp
  trig.cpp
  cse.cpp
  nesting.cpp
  fold_parameters.cpp
  recursive_dynamics.cpp
  regressor.cpp
  shared_expressions.cpp
  emit.cpp
  c_text.cpp
  model_outputs.cpp
  model_values.cpp
  coordinate_units.cpp
  generate.cpp
  generation_stamp.cpp
  latex.cpp
  report.cpp
  output_targets.cpp
  temporary_file.cpp
  write_files.cpp
  input_files.cpp
  template_dir.cpp)
target_include_directories(mechgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mechgen_core PUBLIC mechgen_signal_cleanup PkgConfig::GINAC yaml-cpp kainjow_mustache nlohmann_json::nlohmann_json)
target_link_libraries(mechgen_core PRIVATE mechgen_warnings)
target_compile_definitions(mechgen_core PUBLIC MECHGEN_TEMPLATE_DIR="${CMAKE_SOURCE_DIR}/templates")
# mechgen's default templates: the installed ones (share/mechgen/templates, found relative to the
# executable), else the source tree's (a mechgen run from the build folder). See template_dir.hpp.
file(RELATIVE_PATH MECHGEN_INSTALLED_TEMPLATE_DIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${MECHGEN_INSTALL_TEMPLATEDIR})
set_property(SOURCE template_dir.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             MECHGEN_INSTALLED_TEMPLATE_DIR="${MECHGEN_INSTALLED_TEMPLATE_DIR}")

add_executable(mechgen main.cpp)
target_link_libraries(mechgen PRIVATE mechgen_core CLI11::CLI11 mechgen_warnings)
# The installed package's name for it, so that mechgen_add_model() works in this tree too (the
# built-in kernel sets, top CMakeLists.txt).
add_executable(mechgen::mechgen ALIAS mechgen)
