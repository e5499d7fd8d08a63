# Two generations of one description in separate processes give byte-identical files (the
# kernels and the derivation report).
# cmake -DMECHGEN=... -DDESCRIPTION=... [-DOPTIONS=...] -DWORK=... -P check_determinism.cmake
foreach(run a b)
  file(REMOVE_RECURSE ${WORK}/${run})
  execute_process(COMMAND ${MECHGEN} ${DESCRIPTION} -o ${WORK}/${run} --report ${WORK}/${run}/report.md ${OPTIONS}
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mechgen failed on ${DESCRIPTION}")
  endif()
endforeach()
file(GLOB files RELATIVE ${WORK}/a ${WORK}/a/*)
list(LENGTH files count)
if(count EQUAL 0)
  message(FATAL_ERROR "mechgen wrote nothing")
endif()
foreach(f IN LISTS files)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/a/${f} ${WORK}/b/${f} RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${f} differs between two runs")
  endif()
endforeach()
message(STATUS "${count} files identical across two processes")
