# The GiNaC program: description -> derivation -> CSE -> emitted text.
add_library(mechgen_core STATIC
  expression_parser.cpp
  load_description.cpp
  kinematics.cpp
  gibbs_appell.cpp
  mechanism_model.cpp
  balancing.cpp
  trig.cpp
  cse.cpp
  nesting.cpp
  fold_parameters.cpp
  recursive_dynamics.cpp
  shared_expressions.cpp
  emit.cpp
  write_files.cpp)
target_include_directories(mechgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mechgen_core PUBLIC PkgConfig::GINAC yaml-cpp kainjow_mustache nlohmann_json::nlohmann_json)
target_compile_options(mechgen_core PRIVATE ${MECHGEN_WARNINGS})
target_compile_definitions(mechgen_core PUBLIC MECHGEN_TEMPLATE_DIR="${CMAKE_SOURCE_DIR}/templates")

add_executable(mechgen main.cpp)
target_link_libraries(mechgen PRIVATE mechgen_core CLI11::CLI11)
target_compile_options(mechgen PRIVATE ${MECHGEN_WARNINGS})
