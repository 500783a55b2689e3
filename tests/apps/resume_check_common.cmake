# What the resume checks of the training commands share (train_resume_check.cmake,
# pyramid_resume_check.cmake, task_resume_check.cmake): running mpyr, a run's log without the
# fields that measure time, the check that a resumed run logged what an uninterrupted one did, and
# the files and evaluation lines an evaluating run keeps.

# mpyr ARGS...: fails the test with both outputs on a non-zero exit; stdout in last_output.
function(run)
  execute_process(COMMAND ${MPYR} ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "mpyr ${ARGN}: exit ${status}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

# <dir>/log.jsonl without the timing fields.
function(deterministic_log dir out_var)
  file(READ ${dir}/log.jsonl text)
  string(REGEX REPLACE
         "\"(wall_s|samples_per_s|simulation_s|task_s|inference_s|update_s|teacher_s|targets_s|student_s)\": [-+0-9.eE]+"
         "" text "${text}")
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

# The uninterrupted run in `whole` logged `iterations` iterations, and the run in `halves`
# (stopped and resumed) logged exactly the same, timing aside.
function(check_resumed_equals_whole whole halves iterations)
  deterministic_log(${whole} whole_log)
  deterministic_log(${halves} halves_log)
  string(REGEX MATCHALL "\"iteration\": [0-9]+" logged_lines "${whole_log}")
  list(LENGTH logged_lines logged)
  if(NOT logged EQUAL iterations)
    message(FATAL_ERROR "the uninterrupted run logged ${logged} iterations, not ${iterations}:\n${whole_log}")
  endif()
  if(NOT whole_log STREQUAL halves_log)
    message(FATAL_ERROR "resumed run differs from the uninterrupted one\nwhole:\n${whole_log}\nhalves:\n${halves_log}")
  endif()
endfunction()

# The evaluating run in `dir` kept its files (eval.jsonl, best.ckpt, best.json and any given
# further) and logged `count` evaluations; their lines in `out_var`.
function(check_evaluations dir count out_var)
  foreach(file eval.jsonl best.ckpt best.json ${ARGN})
    if(NOT EXISTS ${dir}/${file})
      message(FATAL_ERROR "the evaluating run wrote no ${file}")
    endif()
  endforeach()
  file(STRINGS ${dir}/eval.jsonl lines)
  list(LENGTH lines logged)
  if(NOT logged EQUAL count)
    message(FATAL_ERROR "expected ${count} evaluations, ${dir}/eval.jsonl has ${logged}")
  endif()
  set(${out_var} "${lines}" PARENT_SCOPE)
endfunction()
