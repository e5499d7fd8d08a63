# The whole pipeline on one bad description: `mechgen FILE -o DIR` must exit 1, print as the
# first line of stderr exactly what the file's first line `# expect: LINE:COL: error: ...` says
# (prefixed with FILE as passed, and with `FILE: ` for `error: ...`, an error without a position;
# an expectation starting with a path names a file relative to FILE's folder; progress lines are
# skipped), and leave DIR as it was: no new file, the files already there byte-identical,
# no temporary (*.tmp.*) left.
#   cmake -DMECHGEN=... -DFILE=path/as/passed.yaml [-DEXPECT="LINE:COL: error: ..."] [-DREPORT=ON]
#         [-DNAME=...] -DWORK=folder -P check_bad_description.cmake
#   (run from the folder FILE is relative to; NAME, even empty, is passed as --name NAME)
# Without EXPECT the expectation is read from FILE's first line. With REPORT, mechgen is also
# asked for `--report DIR/report.md`, which must not appear either. A FILE given with EXPECT is
# never read here: it may be a FIFO (reading would wait for a writer) or /dev/zero (no end).
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/out)

set(readable ON)
if(DEFINED EXPECT)
  set(readable OFF)
endif()
if(NOT DEFINED EXPECT)
  # file(READ), not file(STRINGS): the latter would split the message at ';'.
  file(READ ${FILE} head LIMIT 4096)
  string(FIND "${head}" "\n" eol)
  string(SUBSTRING "${head}" 0 ${eol} first)
  if(NOT "${first}" MATCHES "^# expect: (.*)$")
    message(FATAL_ERROR "${FILE}: no '# expect: LINE:COL: error: ...' first line")
  endif()
  set(EXPECT "${CMAKE_MATCH_1}")
endif()
if(EXPECT MATCHES "^[0-9]")
  set(expected "${FILE}:${EXPECT}")
elseif(EXPECT MATCHES "^error: ")  # no position: the error concerns the whole file
  set(expected "${FILE}: ${EXPECT}")
else()
  get_filename_component(folder ${FILE} DIRECTORY)
  set(expected "${folder}/${EXPECT}")
endif()

# Known content in the output folder: a sentinel and the files a successful run would replace
# (named after the file and after its `mechanism:`, when it has one).
get_filename_component(stem ${FILE} NAME_WE)
set(names keep.txt ${stem}.hpp ${stem}.cpp)
if(readable AND EXISTS ${FILE} AND NOT IS_DIRECTORY ${FILE})
  file(STRINGS ${FILE} mechanism_lines REGEX "^mechanism: *[A-Za-z_][A-Za-z0-9_]*")
  foreach(line IN LISTS mechanism_lines)
    if(line MATCHES "^mechanism: *([A-Za-z_][A-Za-z0-9_]*)")
      list(APPEND names ${CMAKE_MATCH_1}.hpp ${CMAKE_MATCH_1}.cpp)
    endif()
  endforeach()
endif()
list(REMOVE_DUPLICATES names)
foreach(n IN LISTS names)
  file(WRITE ${WORK}/out/${n} "// ${n}: written by the test before mechgen ran; must survive\n")
  file(WRITE ${WORK}/before/${n} "// ${n}: written by the test before mechgen ran; must survive\n")
endforeach()
file(GLOB before RELATIVE ${WORK}/out ${WORK}/out/* ${WORK}/out/.*)
list(REMOVE_DUPLICATES before)
list(SORT before)

set(report_option)
if(REPORT)
  set(report_option --report ${WORK}/out/report.md)
endif()
if(DEFINED NAME)  # quoted: an empty NAME stays an argument
  execute_process(COMMAND ${MECHGEN} ${FILE} -o ${WORK}/out ${report_option} --name "${NAME}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
else()
  execute_process(COMMAND ${MECHGEN} ${FILE} -o ${WORK}/out ${report_option}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
endif()
set(problems "")
if(NOT rc STREQUAL "1")
  string(APPEND problems "\n  exit code ${rc}, expected 1")
endif()
# Under scripts/test_sanitized.sh a sanitizer report also exits 1: look for one.
if(err MATCHES "(Sanitizer|runtime error:)")
  string(APPEND problems "\n  sanitizer report:\n${err}")
endif()
# A slow run (under the sanitizers) may first print progress lines (generator/progress.hpp).
string(REGEX REPLACE "^(mechgen: [^\n]*: still deriving \\([^\n]*\n)+" "" err "${err}")
string(FIND "${err}" "\n" eol)
if(eol EQUAL -1)
  set(first_line "${err}")
else()
  string(SUBSTRING "${err}" 0 ${eol} first_line)
endif()
if(NOT first_line STREQUAL expected)
  string(APPEND problems "\n  first line of stderr:\n    ${first_line}\n  expected:\n    ${expected}")
endif()
file(GLOB after RELATIVE ${WORK}/out ${WORK}/out/* ${WORK}/out/.*)
list(REMOVE_DUPLICATES after)
list(SORT after)
if(NOT after STREQUAL before)
  string(APPEND problems "\n  output folder holds [${after}], expected [${before}]")
endif()
foreach(n IN LISTS names)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/out/${n} ${WORK}/before/${n}
                  RESULT_VARIABLE differs OUTPUT_QUIET ERROR_QUIET)
  if(NOT differs EQUAL 0)
    string(APPEND problems "\n  ${n} changed or vanished")
  endif()
endforeach()
file(GLOB_RECURSE temporaries ${WORK}/out/*.tmp.* ${WORK}/out/.*.tmp.*)
if(temporaries)
  string(APPEND problems "\n  temporaries left: ${temporaries}")
endif()
if(problems)
  message(FATAL_ERROR "mechgen ${FILE}:${problems}")
endif()
message(STATUS "${first_line}")
