# mechgen_add_model(<target> <description.yaml> [NAME <name>] [DEBUG_KERNELS]
#                   [OPTIONS <mechgen option>...])
#
# A static library <target> holding the kernels mechgen emits from the description (a path
# relative to the current source folder, or absolute). The generator runs at build time, into
# ${CMAKE_CURRENT_BINARY_DIR}/mechgen/<target>/, and again whenever the description, a part file it
# includes (`{include: FILE}`), a template or mechgen itself changes. The target's users include
# "<name>.hpp" (namespace mechgen::<name>) and get mechgen::runtime, so that
#   mechgen::runtime::GeneratedModel<mechgen::<name>::Kernels> model;
# is a runtime Model of the mechanism.
#
#   NAME     the mechanism's name (mechgen --name: namespace and file names); default: the
#            description's `mechanism:` key.
#   DEBUG_KERNELS  compile the kernels with the consumer's own flags only (see below), e.g. to
#            step into them in a debugger.
#   OPTIONS  further mechgen options, e.g. --no-balance or --regressor (not -o, --check or --name). With
#            --templates DIR, the templates in DIR instead of mechgen_TEMPLATE_DIR's.
#
# The kernels are compiled optimised (-O2, GCC and Clang) whatever the consumer's build type:
# they are long straight-line functions, 2.8 times slower unoptimised, and a consumer debugging
# its own code (Debug, or no CMAKE_BUILD_TYPE) rarely means to debug them. DEBUG_KERNELS opts out.
#
# The target's properties MECHGEN_MECHANISM and MECHGEN_HEADER give the name and the header's path.
#
# The description is read at configure time for its name and its includes, and is a configure
# dependency: editing it reconfigures (quickly), so a renamed mechanism or a new include is seen.
include_guard(GLOBAL)

function(mechgen_add_model target description)
  cmake_parse_arguments(PARSE_ARGV 2 arg "DEBUG_KERNELS" "NAME" "OPTIONS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "mechgen_add_model(${target}): unexpected arguments '${arg_UNPARSED_ARGUMENTS}' "
                        "(usage: mechgen_add_model(<target> <description.yaml> [NAME name] [DEBUG_KERNELS] [OPTIONS ...]))")
  endif()
  if(NOT TARGET mechgen::mechgen OR NOT TARGET mechgen::runtime)
    message(FATAL_ERROR "mechgen_add_model(${target}): call find_package(mechgen CONFIG REQUIRED) first")
  endif()
  foreach(option IN ITEMS -o --output --check --name)
    if(option IN_LIST arg_OPTIONS)
      message(FATAL_ERROR "mechgen_add_model(${target}): OPTIONS cannot hold ${option} "
                          "(the output folder is the function's; the name is given by NAME)")
    endif()
  endforeach()

  get_filename_component(desc "${description}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${desc}" OR IS_DIRECTORY "${desc}")
    message(FATAL_ERROR "mechgen_add_model(${target}): no description file '${desc}'")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${desc}")

  # The mechanism's name, hence the file names.
  set(name_option)
  if(DEFINED arg_NAME)
    set(name "${arg_NAME}")
    set(name_option --name "${name}")
  else()
    file(STRINGS "${desc}" lines REGEX "^mechanism:")
    list(LENGTH lines n)
    if(n EQUAL 1 AND lines MATCHES "^mechanism:[ \t]*[\"']?([A-Za-z_][A-Za-z0-9_]*)[\"']?[ \t]*(#.*)?$")
      set(name "${CMAKE_MATCH_1}")
    else()
      message(FATAL_ERROR "mechgen_add_model(${target}): cannot read the name from a line "
                          "'mechanism: NAME' in ${desc}; give it with NAME")
    endif()
  endif()
  if(NOT name MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    message(FATAL_ERROR "mechgen_add_model(${target}): NAME '${name}' is not an identifier")
  endif()

  # Part files included by the description ({include: FILE}, relative to its folder).
  get_filename_component(desc_dir "${desc}" DIRECTORY)
  file(READ "${desc}" text)
  string(REGEX MATCHALL "include:[ \t]*[\"']?[^ \t\r\n,}#;\"']+" includes "${text}")
  set(depends "${desc}")
  foreach(inc IN LISTS includes)
    string(REGEX REPLACE "^include:[ \t]*[\"']?" "" inc "${inc}")
    get_filename_component(inc "${inc}" ABSOLUTE BASE_DIR "${desc_dir}")
    if(EXISTS "${inc}")
      list(APPEND depends "${inc}")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${inc}")
    endif()  # a missing one: mechgen reports it, with its line
  endforeach()

  # The templates: the package's, or those of a `--templates DIR` in OPTIONS (resolved as mechgen
  # resolves it, from the folder the command runs in); either way a template edit reruns mechgen.
  set(template_option)
  list(FIND arg_OPTIONS --templates i)
  if(i EQUAL -1)
    if(NOT IS_DIRECTORY "${mechgen_TEMPLATE_DIR}")
      message(FATAL_ERROR "mechgen_add_model(${target}): mechgen_TEMPLATE_DIR ('${mechgen_TEMPLATE_DIR}') "
                          "is not a folder; find_package(mechgen) sets it")
    endif()
    set(template_dir "${mechgen_TEMPLATE_DIR}")
    set(template_option --templates "${template_dir}")
  else()
    math(EXPR i "${i} + 1")
    list(LENGTH arg_OPTIONS n)
    if(i EQUAL n)
      message(FATAL_ERROR "mechgen_add_model(${target}): OPTIONS ends with --templates, without its folder")
    endif()
    list(GET arg_OPTIONS ${i} template_dir)
    get_filename_component(template_dir "${template_dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  file(GLOB templates "${template_dir}/*.mustache")
  list(APPEND depends ${templates})

  set(out "${CMAKE_CURRENT_BINARY_DIR}/mechgen/${target}")
  set(header "${out}/${name}.hpp")
  set(source "${out}/${name}.cpp")
  # mechgen leaves a file whose content would not change untouched; the touch keeps the outputs
  # newer than their dependencies, so that the command does not rerun on every build.
  add_custom_command(
    OUTPUT "${header}" "${source}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${out}"
    COMMAND mechgen::mechgen "${desc}" -o "${out}" ${template_option} ${name_option} ${arg_OPTIONS}
    COMMAND ${CMAKE_COMMAND} -E touch "${header}" "${source}"
    DEPENDS ${depends} "$<TARGET_FILE:mechgen::mechgen>"
    COMMENT "mechgen ${name} (${description})"
    VERBATIM)

  add_library(${target} STATIC "${source}" "${header}")
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${out}>")
  target_link_libraries(${target} PUBLIC mechgen::runtime)
  if(NOT arg_DEBUG_KERNELS)
    # -O2 only where the consumer's configuration does not optimise already: Release (-O3),
    # RelWithDebInfo (-O2) and MinSizeRel (-Os) keep their own choice; Debug, no build type or a
    # custom one get -O2, after their own flags (target options come last, and the last -O wins),
    # so that -g, sanitizers and the rest still apply. Other compilers keep their flags.
    target_compile_options(${target} PRIVATE
      "$<$<AND:$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>,$<NOT:$<CONFIG:Release,RelWithDebInfo,MinSizeRel>>>:-O2>")
  endif()
  set_target_properties(${target} PROPERTIES MECHGEN_MECHANISM "${name}" MECHGEN_HEADER "${header}")
endfunction()
