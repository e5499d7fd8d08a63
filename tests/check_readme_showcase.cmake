# The README's showcase `mechsim simulate` command, read from the README and run as printed, from
# a folder where `build/` is the build folder (as a reader runs it from the source tree) and
# `out/` exists (the README's mechgen example before it makes it; mechsim does not): exit 0,
# a summary naming the plot, the SVG written whole, and the tracking error within the boundary
# layer's bound, phi / lambda (5 mm with --phi 0.05 and the default lambda 10), despite the plant's
# 0.5 kg payload that the model (mP=0) does not know. Without gnuplot on PATH: the documented
# one line and exit 1 instead.
#   cmake -DREADME=<README.md> -DBUILD_DIR=<build folder> -DWORK=<scratch folder> -P check_readme_showcase.cmake
cmake_minimum_required(VERSION 3.25)
file(STRINGS ${README} commands REGEX "^build/tools/mechsim simulate ")
list(LENGTH commands count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "expected one `build/tools/mechsim simulate` line in ${README}, found ${count}")
endif()
string(REGEX REPLACE " *#.*$" "" command "${commands}")  # a trailing comment
string(REGEX MATCH "--plot ([^ ]+)" plot_option "${command}")
set(plot ${CMAKE_MATCH_1})
if(plot STREQUAL "")
  message(FATAL_ERROR "the showcase command has no --plot: ${command}")
endif()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(CREATE_LINK ${BUILD_DIR} ${WORK}/build SYMBOLIC)
get_filename_component(plot_folder ${plot} DIRECTORY)
if(NOT plot_folder STREQUAL "")
  file(MAKE_DIRECTORY ${WORK}/${plot_folder})
endif()
execute_process(COMMAND /bin/sh -c "${command}" WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE summary ERROR_VARIABLE err)
find_program(GNUPLOT gnuplot)
if(NOT GNUPLOT)
  if(NOT rc EQUAL 1 OR NOT err STREQUAL "mechsim: error: --plot: gnuplot is not installed (Debian: apt-get install gnuplot-nox)\n")
    message(FATAL_ERROR "`${command}` without gnuplot: exit ${rc}, stderr: ${err}")
  endif()
  message(STATUS "no gnuplot: `${command}` refused in one line, as documented")
  return()
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "`${command}`: exit ${rc}, stderr: ${err}")
endif()
string(JSON shown_plot GET "${summary}" plot)
if(NOT shown_plot STREQUAL plot)
  message(FATAL_ERROR "the summary names the plot '${shown_plot}', not '${plot}'")
endif()
file(READ ${WORK}/${plot} svg)
if(NOT svg MATCHES "<svg" OR NOT svg MATCHES "</svg>")
  message(FATAL_ERROR "${WORK}/${plot} is not a whole SVG")
endif()
string(JSON final_error GET "${summary}" final_error)
string(JSON unit GET "${summary}" error_unit)
if(NOT unit STREQUAL "m" OR final_error GREATER 0.005)
  message(FATAL_ERROR "final_error ${final_error} ${unit}: beyond phi / lambda = 0.005 m")
endif()
message(STATUS "`${command}`: exit 0, ${plot} written, final_error ${final_error} m")
