# `mpyr train teacher` end to end: a run stopped after 2 iterations and resumed to 4 (1 thread, no
# evaluation) logs exactly what an uninterrupted 4-iteration run (2 threads, evaluating every 2
# iterations) logs, timing fields aside; the evaluating run writes one eval.jsonl line per
# evaluation with both failure rules and keeps best.ckpt, which export teacher takes. The same for runs that focus on failed clips.
# cmake -DMPYR=<mpyr> -DCONFIG=<small_teacher.toml> -DWORK=<scratch dir> -P train_resume_check.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(common train teacher --checkpoint-every 2 --seed 5)
set(new_run --config ${CONFIG} --envs 48)  # a resume takes the env count from the run

include(${CMAKE_CURRENT_LIST_DIR}/resume_check_common.cmake)

run(${common} ${new_run} --out ${WORK}/whole --iterations 4 --threads 2 --eval-every 2)
run(${common} ${new_run} --out ${WORK}/halves --iterations 2 --threads 1 --eval-every 0)
# another env count than the run's is refused with both numbers
execute_process(COMMAND ${MPYR} ${common} --resume ${WORK}/halves --iterations 4 --envs 64 --eval-every 0
                RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET)
if(status EQUAL 0 OR NOT err MATCHES "steps 48 envs; resume it without --envs or with --envs 48")
  message(FATAL_ERROR "resuming with --envs 64 was not refused as expected (exit ${status}): ${err}")
endif()
run(${common} --resume ${WORK}/halves --iterations 4 --threads 1 --eval-every 0)

check_resumed_equals_whole(${WORK}/whole ${WORK}/halves 4)

if(EXISTS ${WORK}/halves/eval.jsonl OR EXISTS ${WORK}/halves/best.ckpt)
  message(FATAL_ERROR "--eval-every 0 still wrote eval.jsonl or best.ckpt")
endif()
# the evaluating run kept its best checkpoint, and export takes it
check_evaluations(${WORK}/whole 2 evals)
file(READ ${WORK}/whole/best.json best)
string(JSON best_iteration GET "${best}" iteration)
string(JSON best_score GET "${best}" score)
run(export teacher --run ${WORK}/whole --checkpoint ${WORK}/whole/best.ckpt --out ${WORK}/export --threads 1)
file(READ ${WORK}/export/manifest.json manifest)
string(JSON exported_iterations GET "${manifest}" iterations)
string(JSON source GET "${manifest}" source_checkpoint)
if(NOT exported_iterations EQUAL best_iteration OR NOT source STREQUAL "${WORK}/whole/best.ckpt")
  message(FATAL_ERROR "export of best.ckpt (iteration ${best_iteration}) gave iteration ${exported_iterations} from ${source}")
endif()
foreach(line IN LISTS evals)
  foreach(rule phc strict)
    string(JSON rate GET "${line}" ${rule} success_rate)
    string(JSON error GET "${line}" ${rule} g_mpjpe_mm)
    if(rate LESS 0 OR rate GREATER 1 OR error LESS_EQUAL 0)
      message(FATAL_ERROR "eval.jsonl: ${rule} success_rate ${rate}, g_mpjpe_mm ${error} out of range: ${line}")
    endif()
  endforeach()
endforeach()

# Focusing on failed clips changes training, but deterministically: an uninterrupted run and one
# resumed at iteration 2 (without repeating the flag: the checkpoint's weights keep it focusing)
# log the same, and every evaluation line carries the weights it set.
run(${common} ${new_run} --out ${WORK}/focus_whole --iterations 4 --threads 2 --eval-every 2 --focus-failures)
run(${common} ${new_run} --out ${WORK}/focus_halves --iterations 2 --threads 1 --eval-every 2 --focus-failures)
run(${common} --resume ${WORK}/focus_halves --iterations 4 --threads 1 --eval-every 2)
check_resumed_equals_whole(${WORK}/focus_whole ${WORK}/focus_halves 4)
foreach(dir focus_whole focus_halves)
  file(STRINGS ${WORK}/${dir}/eval.jsonl focus_evals)
  foreach(line IN LISTS focus_evals)
    string(JSON weights ERROR_VARIABLE missing GET "${line}" clip_weights)
    if(missing)
      message(FATAL_ERROR "${dir}/eval.jsonl: no clip_weights in ${line}")
    endif()
  endforeach()
endforeach()
message(STATUS "4 iterations whole == 2 + resumed 2, plain and focused on failures; evaluations: ${evals}")
