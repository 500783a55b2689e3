# The portable build's promise (docs/physics.md, "Portable builds"): the same hashes on every
# machine kind this project runs on. Runs each scenario of portable_golden.txt ("name hash
# mpyr-arguments...") and compares its hash with the recorded one: replay-hash scenarios print
# the hash; "train" scenarios train into WORK/<name> and hash the last checkpoint's tensors
# (run.totals, which holds wall time, left out) with checkpoint_hash.
# cmake -DMPYR=<mpyr> -DHASH=<checkpoint_hash> -DGOLDEN=<portable_golden.txt> -DWORK=<dir>
#       [-DRECORD=1 (print the lines with this machine's hashes instead of checking)] -P ...
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(STRINGS ${GOLDEN} lines REGEX "^[a-z]")
set(failures "")
set(recorded "")
foreach(line IN LISTS lines)
  string(REGEX REPLACE " +" ";" words "${line}")
  list(POP_FRONT words name expected)
  list(GET words 0 command)
  if(command STREQUAL "train")
    execute_process(COMMAND ${MPYR} ${words} --out ${WORK}/${name} RESULT_VARIABLE status
                    OUTPUT_QUIET ERROR_VARIABLE err)
    if(status EQUAL 0)
      execute_process(COMMAND ${HASH} ${WORK}/${name}/checkpoint.ckpt --skip run. RESULT_VARIABLE status
                      OUTPUT_VARIABLE hash ERROR_VARIABLE err)
    endif()
  else()
    execute_process(COMMAND ${MPYR} ${words} RESULT_VARIABLE status OUTPUT_VARIABLE hash ERROR_VARIABLE err)
  endif()
  string(STRIP "${hash}" hash)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${name}: mpyr ${words} failed (exit ${status}): ${err}")
  endif()
  list(JOIN words " " words_text)
  list(APPEND recorded "${name} ${hash} ${words_text}")
  if(NOT hash STREQUAL expected)
    list(APPEND failures "${name}: ${hash}, recorded ${expected}")
  endif()
  message(STATUS "${name}: ${hash}")
endforeach()
if(RECORD)
  list(JOIN recorded "\n" text)
  message(STATUS "this machine's lines:\n${text}")
elseif(failures)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "portable hashes differ from the recorded ones:\n  ${text}")
endif()
