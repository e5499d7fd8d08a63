# Text a user controls reaches the emitted C++: the summary (in the header's comment) and the
# description's file name (in both files' first comment). Built to inject code — a file name
# with line breaks and an #error line, summaries ending in a backslash or the trigraph ??/ (a
# line splice) — the emitted files must hold no line that starts with the injected #error and
# no comment line ending in a splice, and must compile with -Wall -Wextra -Werror -trigraphs
# (GCC warns of a multi-line comment and of a converted trigraph).
#   cmake -DMECHGEN=... -DCXX=... -DSOURCE=<project root> -DWORK=folder -P check_emitted_text.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${SOURCE}/mechanisms/rr.yaml rr)

set(summaries "'ends in a backslash \\'" "'ends in a trigraph ??/'")
set(case 0)
foreach(summary IN LISTS summaries)
  math(EXPR case "${case} + 1")
  string(REGEX MATCH "\nsummary:[^\n]*\n" line "${rr}")
  string(REPLACE "${line}" "\nsummary: ${summary}\n" text "${rr}")
  set(out ${WORK}/out${case})
  file(MAKE_DIRECTORY ${out})
  set(description "${WORK}/rr\n#error injected through the file name\n\\.yaml")
  file(WRITE "${description}" "${text}")
  execute_process(COMMAND ${MECHGEN} "${description}" -o ${out}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mechgen failed on summary ${summary} (exit ${rc}):\n${err}")
  endif()
  foreach(f rr.hpp rr.cpp)
    file(STRINGS ${out}/${f} lines)
    foreach(line IN LISTS lines)
      if(line MATCHES "^#error" OR line MATCHES "^[ \t]*//.*(\\\\|\\?\\?/)[ \t]*$")
        message(FATAL_ERROR "${f} (summary ${summary}): a line reads as injected code:\n  ${line}")
      endif()
    endforeach()
  endforeach()
  execute_process(COMMAND ${CXX} -std=c++17 -trigraphs -Wall -Wextra -Werror -fsyntax-only
                          -I${out} ${out}/rr.cpp
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the emitted rr.cpp (summary ${summary}) does not compile:\n${err}")
  endif()
endforeach()
message(STATUS "no injection: two summaries and one file name, emitted and compiled")
