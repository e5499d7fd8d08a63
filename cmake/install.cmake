# `cmake --install build --prefix P`: the programs, the runtime library and its headers, the
# templates, and the CMake package that find_package(mechgen CONFIG) reads:
#   P/bin/mechgen, P/bin/mechsim
#   P/lib/libmechgen_runtime.a               mechgen::runtime (the model-independent numerics,
#                                            runtime/; the tools/ library stays in the build)
#   P/include/mechgen/runtime/*.hpp          included as "runtime/<file>.hpp"
#   P/share/mechgen/templates/*.mustache     mechgen's default templates when installed
#   P/lib/cmake/mechgen/                     mechgenConfig.cmake, its version file, the targets
#                                            (mechgen::runtime, mechgen::mechgen, mechgen::mechsim)
#                                            and mechgen_add_model()
include(CMakePackageConfigHelpers)

set(MECHGEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mechgen)

install(TARGETS mechgen mechsim mechgen_runtime
        EXPORT mechgenTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${MECHGEN_RUNTIME_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mechgen/runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/ DESTINATION ${MECHGEN_INSTALL_TEMPLATEDIR}
        FILES_MATCHING PATTERN "*.mustache")
install(EXPORT mechgenTargets NAMESPACE mechgen:: FILE mechgenTargets.cmake
        DESTINATION ${MECHGEN_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mechgenConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/mechgenConfig.cmake
                              INSTALL_DESTINATION ${MECHGEN_INSTALL_CMAKEDIR}
                              PATH_VARS MECHGEN_INSTALL_TEMPLATEDIR)
# 0.x: a minor version may break the kernel interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/mechgenConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/mechgenConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/mechgenConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/mechgen_add_model.cmake
        DESTINATION ${MECHGEN_INSTALL_CMAKEDIR})
