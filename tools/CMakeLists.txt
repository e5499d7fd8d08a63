# The tools over the runtime, never installed as a library:
#   mechgen_tools   what the programs below share and the tests check piece by piece: files
#                   written whole or not at all (atomic_file), gnuplot without a shell
#                   (child_process, tracking_plot), CSV (sample_csv, tracking_csv), one-line
#                   messages (message_text), the balancing study (study), and mechsim's commands
#                   (the K=V lists, the trajectory specifications, eval, simulate, their JSON;
#                   a description by its path: generated, compiled into a module, cached, loaded:
#                   compiled_model, module_cache, module_build, module_toolchain);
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
target_link_libraries(mechgen_tools PUBLIC mechgen_builtin nlohmann_json::nlohmann_json
                      PRIVATE mechgen_signal_cleanup PkgConfig::NETTLE ${CMAKE_DL_LIBS} mechgen_warnings)
# Where a description's module is built from (module_toolchain.cpp): this tree's mechgen and the
# runtime's headers, or, installed, those beside the program (bin/ to include/mechgen).
file(RELATIVE_PATH MECHGEN_INSTALLED_INCLUDE_DIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_INCLUDEDIR}/mechgen)
list(GET MECHGEN_MODULE_INCLUDE_DIRS 0 runtime_include)
list(GET MECHGEN_MODULE_INCLUDE_DIRS 1 abi_include)
set_property(SOURCE module_toolchain.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             MECHGEN_INSTALLED_INCLUDE_DIR="${MECHGEN_INSTALLED_INCLUDE_DIR}"
             MECHGEN_BUILD_MECHGEN="$<TARGET_FILE:mechgen>"
             MECHGEN_BUILD_RUNTIME_INCLUDE="${runtime_include}"
             MECHGEN_BUILD_ABI_INCLUDE="${abi_include}"
             MECHGEN_BUILD_CXX="${CMAKE_CXX_COMPILER}"
             MECHGEN_VERSION_STRING="${PROJECT_VERSION}")

add_executable(mechsim mechsim.cpp)
target_link_libraries(mechsim PRIVATE mechgen_tools CLI11::CLI11 mechgen_warnings)
add_dependencies(mechsim mechgen)  # a description given by its path runs this tree's mechgen

add_executable(mechgen_study balancing_study.cpp)
target_link_libraries(mechgen_study PRIVATE mechgen_tools mechgen_warnings)
