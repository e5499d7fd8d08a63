# The installed package as a project of its own uses it: `cmake --install` into a fresh prefix
# (its files there; the installed mechgen, moved elsewhere, reading the templates beside it),
# then examples/three_link_balanced (copied, so that its description can be edited) configured
# with that prefix as its only source of mechgen, built and run; then a rebuild that must not
# run the generator, and one after an edit of the description that must.
#
#   cmake -DBUILD_DIR=<mechgen build> -DSOURCE_DIR=<mechgen source> -DWORK=<scratch folder>
#         -DGENERATOR=... -DCXX_COMPILER=... -DBUILD_TYPE=... [-DCXX_FLAGS=...] [-DLINKER_FLAGS=...]
#         -P check_install_example.cmake
#
# The example (controller.cpp) tracks a sine on every joint by sliding mode with a boundary layer
# Phi = 0.05 rad/s and lambda = 10 1/s; once the sliding variables are inside the layer each joint
# error obeys |e_i| <= Phi / lambda, so |e#| <= sqrt(3) * 0.005 = 8.66e-3 rad. The run starts 0.05
# rad off; by t = 1 s the reaching phase (< 0.1 s) and the decay of e# (time constant 1/lambda =
# 0.1 s) are over. Checked: max |e#| >= 0.05 (the initial error is seen), |e#| <= 8.66e-3 rad
# from 1 s on and at the end, and the balanced model's g# = 0 at the start.
cmake_minimum_required(VERSION 3.25)
foreach(var BUILD_DIR SOURCE_DIR WORK GENERATOR CXX_COMPILER BUILD_TYPE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_install_example: -D${var}=... is required")
  endif()
endforeach()

set(bound 8.66e-3)  # sqrt(3) * Phi / lambda, rad

function(run what)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "OUTPUT" "COMMAND")
  execute_process(COMMAND ${arg_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check_install_example: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  if(arg_OUTPUT)
    set(${arg_OUTPUT} "${out}${err}" PARENT_SCOPE)
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(prefix ${WORK}/prefix)
run("cmake --install" COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/mechgen bin/mechsim include/mechgen/runtime/model.hpp include/mechgen/runtime/simulation.hpp
          share/mechgen/templates/kernel.hpp.mustache)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "check_install_example: the install has no ${f}")
  endif()
endforeach()
if(EXISTS ${prefix}/include/mechgen/runtime/registry.hpp)
  message(FATAL_ERROR "check_install_example: registry.hpp is installed, but its library (the built-in mechanisms) is not")
endif()
# The installed library is the numerics only: no header of the tools (files, gnuplot, CSV, text,
# the study), under either folder, and no installed header that includes one.
foreach(f atomic_file child_process sample_csv message_text study tracking_csv tracking_plot)
  if(EXISTS ${prefix}/include/mechgen/runtime/${f}.hpp OR EXISTS ${prefix}/include/mechgen/tools/${f}.hpp)
    message(FATAL_ERROR "check_install_example: ${f}.hpp (tools/, not the runtime) is installed")
  endif()
endforeach()
file(GLOB installed_headers ${prefix}/include/mechgen/runtime/*.hpp)
foreach(header IN LISTS installed_headers)
  file(STRINGS ${header} tools_includes REGEX "#include \"tools/")
  if(tools_includes)
    message(FATAL_ERROR "check_install_example: the installed ${header} includes the tools: ${tools_includes}")
  endif()
endforeach()

# The installed mechsim runs a description by its path with the prefix's own mechgen and headers:
# generated and compiled on the first call into a cache folder of this test's, found there by the
# second (docs/cli.md, "A description by its path").
foreach(f model_module.hpp model_abi.hpp)
  if(NOT EXISTS ${prefix}/include/mechgen/runtime/${f})
    message(FATAL_ERROR "check_install_example: the install has no include/mechgen/runtime/${f}")
  endif()
endforeach()
set(description ${SOURCE_DIR}/examples/three_link_balanced/three_link_balanced.yaml)
foreach(call first second)
  run("the installed mechsim on ${description} (${call} call)"
      COMMAND ${CMAKE_COMMAND} -E env MECHGEN_CACHE_DIR=${WORK}/module_cache ${prefix}/bin/mechsim --verbose
              eval ${description} --q th1=0.3,th2=0.2,th3=-0.4 OUTPUT out)
  if(call STREQUAL "first")
    set(expected "generating \\(${prefix}/bin/mechgen\\) and compiling")
  else()
    set(expected "compiled kernels from the cache")
  endif()
  if(NOT out MATCHES "${expected}" OR NOT out MATCHES "\"mechanism\": \"three_link_balanced\"")
    message(FATAL_ERROR "check_install_example: the ${call} call of the installed mechsim on a description's "
                        "path did not say '${expected}' or give its model:\n${out}")
  endif()
endforeach()

# mechgen finds the templates beside it by default, wherever the prefix is moved: a copy of the
# prefix's bin/mechgen and templates, one template marked, must emit the mark.
set(moved ${WORK}/moved)
file(COPY ${prefix}/bin/mechgen DESTINATION ${moved}/bin)
file(COPY ${prefix}/share/mechgen/templates DESTINATION ${moved}/share/mechgen)
file(READ ${moved}/share/mechgen/templates/kernel.hpp.mustache header_template)
file(WRITE ${moved}/share/mechgen/templates/kernel.hpp.mustache "// moved templates\n${header_template}")
file(MAKE_DIRECTORY ${WORK}/moved_out)
run("the moved mechgen" COMMAND ${moved}/bin/mechgen ${SOURCE_DIR}/examples/three_link_balanced/three_link_balanced.yaml
    -o ${WORK}/moved_out)
file(STRINGS ${WORK}/moved_out/three_link_balanced.hpp first LIMIT_COUNT 1)
if(NOT first STREQUAL "// moved templates")
  message(FATAL_ERROR "check_install_example: mechgen moved to ${moved}/bin did not use the templates in "
                      "${moved}/share/mechgen/templates (its header starts '${first}')")
endif()

file(COPY ${SOURCE_DIR}/examples/three_link_balanced DESTINATION ${WORK})
set(src ${WORK}/three_link_balanced)
set(bin ${WORK}/build)
run("configuring the example" COMMAND ${CMAKE_COMMAND} -S ${src} -B ${bin} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
file(STRINGS ${bin}/CMakeCache.txt found REGEX "^mechgen_DIR:")
if(NOT found MATCHES "^mechgen_DIR:PATH=${prefix}/")
  message(FATAL_ERROR "check_install_example: the example found mechgen outside the prefix ${prefix}: '${found}'")
endif()
run("building the example" COMMAND ${CMAKE_COMMAND} --build ${bin} --parallel 2)

run("running three_link_controller" COMMAND ${bin}/three_link_controller OUTPUT out)
message(STATUS "three_link_controller:\n${out}")
set(num "([0-9.eE+-]+)")
if(NOT out MATCHES "tracking_error unit=rad final=${num} max=${num} settled_max=${num} settled_from=1 ")
  message(FATAL_ERROR "check_install_example: no 'tracking_error unit=rad final=... max=... settled_max=... settled_from=1' line")
endif()
set(final ${CMAKE_MATCH_1})
set(max ${CMAKE_MATCH_2})
set(settled ${CMAKE_MATCH_3})
if(NOT final LESS_EQUAL bound OR NOT settled LESS_EQUAL bound)
  message(FATAL_ERROR "check_install_example: tracking error above sqrt(3) Phi/lambda = ${bound} rad: "
                      "final ${final}, max from 1 s on ${settled}")
endif()
if(max LESS 0.05)
  message(FATAL_ERROR "check_install_example: max error ${max} is below the initial error 0.05 rad: not measured")
endif()
if(NOT out MATCHES "balanced \\|g#\\| at t=0: ${num} N m" OR CMAKE_MATCH_1 GREATER 1e-12)
  message(FATAL_ERROR "check_install_example: the balanced model's g# is not 0 at t=0")
endif()

# Nothing changed: the generator must not run again.
run("rebuilding the example" COMMAND ${CMAKE_COMMAND} --build ${bin} OUTPUT out)
if(out MATCHES "mechgen three_link")
  message(FATAL_ERROR "check_install_example: a rebuild with nothing changed ran the generator:\n${out}")
endif()
# The description changed: both kernel sets are generated again, with the new value.
file(READ ${src}/three_link_balanced.yaml text)
string(REPLACE "  m3: 0.6\n" "  m3: 0.65\n" edited "${text}")
if(edited STREQUAL text)
  message(FATAL_ERROR "check_install_example: the description has no line '  m3: 0.6' to edit")
endif()
file(WRITE ${src}/three_link_balanced.yaml "${edited}")
run("rebuilding after the edit" COMMAND ${CMAKE_COMMAND} --build ${bin} OUTPUT out)
foreach(name three_link_balanced three_link_plant)
  if(NOT out MATCHES "mechgen ${name} ")
    message(FATAL_ERROR "check_install_example: editing the description did not rerun mechgen for ${name}:\n${out}")
  endif()
  file(STRINGS ${bin}/mechgen/${name}_kernels/${name}.hpp m3 REGEX "double m3 = ")
  if(NOT m3 MATCHES "double m3 = 0\\.65[^0-9]")
    message(FATAL_ERROR "check_install_example: ${name}.hpp does not have the edited m3: '${m3}'")
  endif()
endforeach()
message(STATUS "check_install_example: final ${final} rad, max ${max} rad, from 1 s on ${settled} rad <= ${bound} rad")
