# The runtime, in two libraries:
#   mechgen_runtime  the model-independent numerics (dynamics, assembly, singularity, simulation,
#                    control, trajectories, tracking statistics) written against runtime/model.hpp:
#                    installed and exported as mechgen::runtime (cmake/install.cmake), so a project
#                    of its own wraps its kernels in GeneratedModel<mechgen::NAME::Kernels> and
#                    links it. No files, processes or text formats: those are in tools/;
#   mechgen_builtin  the mechanisms built in, by name (registry: the generated kernels of
#                    mechanisms/, target mechgen_models); used by the tools (tools/), the tests
#                    and the benchmarks, never installed.
# Needs from the including project: mechgen_models, MECHGEN_REGISTERED (the names of the kernel
# sets the registry knows), Eigen3::Eigen, Boost::headers and mechgen_warnings.
#
# Headers are included as "runtime/<file>.hpp" (the include root is the project's top folder;
# installed: <prefix>/include/mechgen) so that they can never collide with a generated
# "<mechanism>.hpp".
get_filename_component(MECHGEN_RUNTIME_INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)

file(GLOB MECHGEN_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(MECHGEN_BUILTIN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/registry.cpp)
set(MECHGEN_CORE_SOURCES ${MECHGEN_RUNTIME_SOURCES})
list(REMOVE_ITEM MECHGEN_CORE_SOURCES ${MECHGEN_BUILTIN_SOURCES})
# The headers of the installed library (registry.hpp belongs to mechgen_builtin).
file(GLOB MECHGEN_RUNTIME_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
list(REMOVE_ITEM MECHGEN_RUNTIME_HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/registry.hpp)
# The identity of the Model interface (model_abi.hpp.in): the version and a hash of the headers a
# loadable model module shares with its loader (model_module.hpp). Configured, so an edit of either
# header reconfigures.
set(abi_text "")
foreach(header IN ITEMS model.hpp model_module.hpp)
  file(SHA256 ${CMAKE_CURRENT_SOURCE_DIR}/${header} header_hash)
  string(APPEND abi_text "${header_hash}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${header})
endforeach()
string(SHA256 abi_hash "${abi_text}")
string(SUBSTRING "${abi_hash}" 0 16 abi_hash)
set(MECHGEN_MODEL_ABI "mechgen ${PROJECT_VERSION} ${abi_hash}")
set(MECHGEN_ABI_INCLUDE_ROOT ${CMAKE_CURRENT_BINARY_DIR}/abi_include)
configure_file(model_abi.hpp.in ${MECHGEN_ABI_INCLUDE_ROOT}/runtime/model_abi.hpp @ONLY)
list(APPEND MECHGEN_RUNTIME_HEADERS ${MECHGEN_ABI_INCLUDE_ROOT}/runtime/model_abi.hpp)
set(MECHGEN_RUNTIME_HEADERS ${MECHGEN_RUNTIME_HEADERS} PARENT_SCOPE)
# For mechsim's compiled descriptions in this tree (tools/): the include folders of a module.
set(MECHGEN_MODULE_INCLUDE_DIRS ${MECHGEN_RUNTIME_INCLUDE_ROOT} ${MECHGEN_ABI_INCLUDE_ROOT} PARENT_SCOPE)

add_library(mechgen_runtime STATIC ${MECHGEN_CORE_SOURCES})
target_include_directories(mechgen_runtime PUBLIC $<BUILD_INTERFACE:${MECHGEN_RUNTIME_INCLUDE_ROOT}>
                                                  $<BUILD_INTERFACE:${MECHGEN_ABI_INCLUDE_ROOT}>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mechgen>)
target_link_libraries(mechgen_runtime PUBLIC Eigen3::Eigen PRIVATE Boost::headers)
target_compile_features(mechgen_runtime PUBLIC cxx_std_20)
# BUILD_INTERFACE: the installed mechgen::runtime must not carry the warnings target along (a
# static library's private links are part of its exported link interface).
target_link_libraries(mechgen_runtime PRIVATE $<BUILD_INTERFACE:mechgen_warnings>)
set_target_properties(mechgen_runtime PROPERTIES EXPORT_NAME runtime)
# The installed package's name, for mechgen_add_model() in this tree (top CMakeLists.txt).
add_library(mechgen::runtime ALIAS mechgen_runtime)

# registry.cpp's list of mechanisms, from MECHGEN_REGISTERED: their headers and their kernel sets
# (runtime/registered_mechanisms.hpp.in), so that a mechanism is added in one place.
set(MECHGEN_REGISTERED_INCLUDES)
set(MECHGEN_REGISTERED_KERNELS)
foreach(name IN LISTS MECHGEN_REGISTERED)
  if(NOT name IN_LIST MECHGEN_KERNELS)
    message(FATAL_ERROR "MECHGEN_REGISTERED names '${name}', which is not a kernel set (MECHGEN_KERNELS)")
  endif()
  string(APPEND MECHGEN_REGISTERED_INCLUDES "#include \"${name}.hpp\"\n")
  list(APPEND MECHGEN_REGISTERED_KERNELS "mechgen::${name}::Kernels")
endforeach()
string(STRIP "${MECHGEN_REGISTERED_INCLUDES}" MECHGEN_REGISTERED_INCLUDES)
# One a line, aligned after "KernelList<".
list(JOIN MECHGEN_REGISTERED_KERNELS ",\n                                     " MECHGEN_REGISTERED_KERNELS)
set(MECHGEN_REGISTRY_INCLUDE_ROOT ${CMAKE_CURRENT_BINARY_DIR}/include)
configure_file(registered_mechanisms.hpp.in ${MECHGEN_REGISTRY_INCLUDE_ROOT}/runtime/registered_mechanisms.hpp @ONLY)

add_library(mechgen_builtin STATIC ${MECHGEN_BUILTIN_SOURCES})
target_include_directories(mechgen_builtin PRIVATE ${MECHGEN_REGISTRY_INCLUDE_ROOT})
target_link_libraries(mechgen_builtin PUBLIC mechgen_runtime mechgen_models PRIVATE mechgen_warnings)

# The same library with Eigen's allocation guard armed, for the tests that prove the hot paths
# never allocate: EIGEN_RUNTIME_NO_MALLOC makes Eigen check every heap allocation, but the check
# is an eigen_assert, which NDEBUG (Release) compiles out, hence -UNDEBUG. Both are PUBLIC: every
# translation unit that shares Eigen's inline functions must see the same definitions. Built only
# when a test links it; it holds the built-in mechanisms too. (Their libraries link mechgen_runtime,
# as mechgen_add_model's do, so it comes last on a test's link line; every symbol it defines is
# found in this library first, so none of its members is linked.)
add_library(mechgen_runtime_checked STATIC EXCLUDE_FROM_ALL ${MECHGEN_RUNTIME_SOURCES})
target_include_directories(mechgen_runtime_checked PUBLIC ${MECHGEN_RUNTIME_INCLUDE_ROOT} ${MECHGEN_ABI_INCLUDE_ROOT}
                           PRIVATE ${MECHGEN_REGISTRY_INCLUDE_ROOT})
target_link_libraries(mechgen_runtime_checked PUBLIC Eigen3::Eigen mechgen_models PRIVATE Boost::headers mechgen_warnings)
target_compile_features(mechgen_runtime_checked PUBLIC cxx_std_20)
target_compile_definitions(mechgen_runtime_checked PUBLIC EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(mechgen_runtime_checked PUBLIC -UNDEBUG)
