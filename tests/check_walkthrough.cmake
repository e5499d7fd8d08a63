# A walk-through of a docs page, run as written: its commands, its files and its shown output are
# read from the page, so that the two cannot drift apart. Used for docs/runtime.md ("Add your own
# mechanism") and docs/closed_chain.md.
#
#   cmake -DPAGE=<docs/page.md> -DBUILD_DIR=<mechgen build> -DWORK=<scratch folder>
#         [-DCXX_COMPILER=...] [-DCXX_FLAGS=...] [-DLINKER_FLAGS=...] -P check_walkthrough.cmake
#
# Between `<!-- walkthrough:begin -->` and `<!-- walkthrough:end -->`, each marker applies to the
# fenced block that follows it:
#   <!-- walkthrough: sh -->           commands, run in order by one bash (set -euo pipefail), so
#                                      that `cd` and `export` carry over to the next block;
#   <!-- walkthrough: file PATH -->    a file the reader writes (PATH relative to the folder the
#                                      commands are in at that point);
#   <!-- walkthrough: output -->       what the sh block before it prints on stdout, exactly
#                                      (leading and trailing blank space aside).
# The walk-through starts where the page's install command leaves a reader: mechgen installed in
# ~/opt/mechgen. Here HOME is a fresh folder under WORK and mechgen is installed from BUILD_DIR
# into $HOME/opt/mechgen. CXX, CXXFLAGS and LDFLAGS carry the build's compiler and flags to the
# reader's own `cmake` (the sanitized suite needs its flags there too).
cmake_minimum_required(VERSION 3.25)
foreach(var PAGE BUILD_DIR WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_walkthrough: -D${var}=... is required")
  endif()
endforeach()

file(READ ${PAGE} text)
string(FIND "${text}" "<!-- walkthrough:begin -->" begin)
string(FIND "${text}" "<!-- walkthrough:end -->" end)
if(begin EQUAL -1 OR end EQUAL -1 OR end LESS begin)
  message(FATAL_ERROR "check_walkthrough: ${PAGE} has no <!-- walkthrough:begin --> ... <!-- walkthrough:end --> section")
endif()
math(EXPR length "${end} - ${begin}")
string(SUBSTRING "${text}" ${begin} ${length} section)

# The fenced block after position `from` in `section`: its content, and where it ends.
function(next_block from content_var end_var)
  string(SUBSTRING "${section}" ${from} -1 rest)
  string(FIND "${rest}" "```" open)
  if(open EQUAL -1)
    message(FATAL_ERROR "check_walkthrough: a walkthrough marker without a fenced block after it")
  endif()
  string(SUBSTRING "${rest}" ${open} -1 rest)
  string(FIND "${rest}" "\n" eol)  # the end of the ```lang line
  math(EXPR eol "${eol} + 1")
  string(SUBSTRING "${rest}" ${eol} -1 rest)
  string(FIND "${rest}" "\n```" close)
  if(close EQUAL -1)
    message(FATAL_ERROR "check_walkthrough: a fenced block that is never closed")
  endif()
  math(EXPR close_plus "${close} + 1")
  string(SUBSTRING "${rest}" 0 ${close_plus} content)
  string(LENGTH "${section}" total)
  string(LENGTH "${rest}" rest_length)
  math(EXPR after "${total} - ${rest_length} + ${close} + 4")
  set(${content_var} "${content}" PARENT_SCOPE)
  set(${end_var} ${after} PARENT_SCOPE)
endfunction()

set(out_dir ${WORK}/outputs)
set(script "#!/usr/bin/env bash\n# Generated from ${PAGE} by check_walkthrough.cmake.\nset -euxo pipefail\n")
set(expected_blocks)
set(position 0)
set(block 0)
set(last_sh -1)
while(TRUE)
  string(SUBSTRING "${section}" ${position} -1 rest)
  string(FIND "${rest}" "<!-- walkthrough: " at)
  if(at EQUAL -1)
    break()
  endif()
  math(EXPR at "${position} + ${at} + 18")
  string(SUBSTRING "${section}" ${at} -1 rest)
  string(FIND "${rest}" " -->" stop)
  string(SUBSTRING "${rest}" 0 ${stop} marker)
  math(EXPR at "${at} + ${stop}")
  next_block(${at} content position)
  if(marker STREQUAL "sh")
    math(EXPR block "${block} + 1")
    set(last_sh ${block})
    string(APPEND script "\n# ---- block ${block}\n{\n${content}} > \"${out_dir}/${block}.txt\"\n")
  elseif(marker MATCHES "^file (.+)$")
    set(path "${CMAKE_MATCH_1}")
    string(APPEND script "\n# ---- file ${path}\nmkdir -p \"$(dirname '${path}')\"\n"
                         "cat > '${path}' <<'MECHGEN_WALKTHROUGH_EOF'\n${content}MECHGEN_WALKTHROUGH_EOF\n")
  elseif(marker STREQUAL "output")
    if(last_sh EQUAL -1)
      message(FATAL_ERROR "check_walkthrough: an output block before any sh block")
    endif()
    set(expected_${last_sh} "${content}")
    list(APPEND expected_blocks ${last_sh})
  else()
    message(FATAL_ERROR "check_walkthrough: unknown marker '<!-- walkthrough: ${marker} -->'")
  endif()
endwhile()
if(block EQUAL 0 OR NOT expected_blocks)
  message(FATAL_ERROR "check_walkthrough: the walk-through has no commands or no shown output to check")
endif()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/home ${out_dir})
file(WRITE ${WORK}/walkthrough.sh "${script}")
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/home/opt/mechgen
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_walkthrough: cmake --install failed (${rc}):\n${out}\n${err}")
endif()

set(env HOME=${WORK}/home)
if(DEFINED CXX_COMPILER)
  list(APPEND env CXX=${CXX_COMPILER})
endif()
list(APPEND env "CXXFLAGS=${CXX_FLAGS}" "LDFLAGS=${LINKER_FLAGS}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env ${env} bash ${WORK}/walkthrough.sh
                WORKING_DIRECTORY ${WORK}/home RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  set(outputs "")
  foreach(i RANGE 1 ${block})
    if(EXISTS ${out_dir}/${i}.txt)
      file(READ ${out_dir}/${i}.txt o)
      string(APPEND outputs "-- stdout of block ${i}:\n${o}\n")
    endif()
  endforeach()
  message(FATAL_ERROR "check_walkthrough: the walk-through's commands failed (${rc}); "
                      "script ${WORK}/walkthrough.sh\n${outputs}-- stderr:\n${err}")
endif()
foreach(i IN LISTS expected_blocks)
  file(READ ${out_dir}/${i}.txt actual)
  string(STRIP "${actual}" actual)
  string(STRIP "${expected_${i}}" expected)
  if(NOT actual STREQUAL expected)
    message(FATAL_ERROR "check_walkthrough: block ${i} printed something else than the page shows "
                        "(update ${PAGE} or fix the regression).\n-- the page:\n${expected}\n-- printed:\n${actual}")
  endif()
endforeach()
list(LENGTH expected_blocks n)
message(STATUS "check_walkthrough: ${block} command blocks ran; ${n} outputs as the page shows")
