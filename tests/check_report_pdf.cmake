# A derivation report converted as a reader converts it: pandoc to LaTeX and pdflatex on A4 with
# 2 cm margins (the narrowest of A4 and letter), and pandoc to HTML with MathJax. Fails on a
# LaTeX error, on any overfull line (text past the margin), and on LaTeX commands left outside
# the math in the HTML (math pandoc did not recognise, printed raw).
# cmake -DPANDOC=... -DPDFLATEX=... -DREPORT=generated/X.md -DWORK=dir -P check_report_pdf.cmake
foreach(tool PANDOC PDFLATEX)
  if(NOT ${tool} OR NOT EXISTS ${${tool}})
    message(FATAL_ERROR "${tool} not found: scripts/bootstrap.sh installs pandoc and TeX Live")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
get_filename_component(stem ${REPORT} NAME_WE)

execute_process(COMMAND ${PANDOC} ${REPORT} -s -t latex -V geometry:margin=2cm -V papersize=a4 -o ${WORK}/${stem}.tex
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pandoc to LaTeX failed on ${REPORT}: ${err}")
endif()
execute_process(COMMAND ${PDFLATEX} -interaction=nonstopmode -halt-on-error ${stem}.tex
                WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
file(READ ${WORK}/${stem}.log log)
if(NOT rc EQUAL 0)
  string(REGEX MATCH "\n![^\n]*\n[^\n]*\n[^\n]*" first_error "${log}")
  message(FATAL_ERROR "pdflatex failed on ${REPORT} (${WORK}/${stem}.log):${first_error}")
endif()
string(REGEX MATCHALL "Overfull \\\\hbox \\([0-9.]+pt too wide\\)[^\n]*" overfull "${log}")
if(overfull)
  list(LENGTH overfull count)
  list(JOIN overfull "\n  " lines)
  message(FATAL_ERROR "${count} lines of ${REPORT} run past the margin (${WORK}/${stem}.log):\n  ${lines}")
endif()

execute_process(COMMAND ${PANDOC} ${REPORT} -s --mathjax -o ${WORK}/${stem}.html RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pandoc to HTML failed on ${REPORT}: ${err}")
endif()
file(READ ${WORK}/${stem}.html html)
# The body without pandoc's math spans and code: what is left must hold no LaTeX command.
string(FIND "${html}" "<body>" body)
string(SUBSTRING "${html}" ${body} -1 html)
string(REGEX REPLACE "<span class=\"math (inline|display)\">[^<]*</span>" "" text "${html}")
string(REGEX REPLACE "<code>[^<]*</code>" "" text "${text}")
string(REGEX MATCH "[^\n]{0,40}(\\\\[A-Za-z]+|\\$)[^\n]{0,40}" raw "${text}")
if(raw)
  message(FATAL_ERROR "raw LaTeX in the HTML of ${REPORT} (${WORK}/${stem}.html): ${raw}")
endif()
message(STATUS "${REPORT}: PDF and HTML clean")
