# The tools over the runtime, never installed as a library:
#   mechgen_tools   what the programs below share and the tests check piece by piece: files
#                   written whole or not at all (atomic_file), gnuplot without a shell
#                   (child_process, tracking_plot), CSV (sample_csv, tracking_csv), one-line
#                   messages (message_text), the balancing study (study), and mechsim's commands
#                   (the K=V lists, the trajectory specifications, eval, simulate, their JSON);
#   mechsim         the built-in mechanisms from the command line (installed: cmake/install.cmake);
#   mechgen_study   the adaptive-balancing study: a table on stdout, CSV and SVG plots in out/.
# Headers are included as "tools/<file>.hpp", from the project's top folder, like the runtime's.
# Needs from the including project: mechgen_builtin (runtime/), CLI11::CLI11,
# nlohmann_json::nlohmann_json and mechgen_warnings.
get_filename_component(MECHGEN_TOOLS_INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)

file(GLOB MECHGEN_TOOLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM MECHGEN_TOOLS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mechsim.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/balancing_study.cpp)

add_library(mechgen_tools STATIC ${MECHGEN_TOOLS_SOURCES})
target_include_directories(mechgen_tools PUBLIC ${MECHGEN_TOOLS_INCLUDE_ROOT})
target_link_libraries(mechgen_tools PUBLIC mechgen_builtin nlohmann_json::nlohmann_json PRIVATE mechgen_warnings)

add_executable(mechsim mechsim.cpp)
target_link_libraries(mechsim PRIVATE mechgen_tools CLI11::CLI11 mechgen_warnings)

add_executable(mechgen_study balancing_study.cpp)
target_link_libraries(mechgen_study PRIVATE mechgen_tools mechgen_warnings)
