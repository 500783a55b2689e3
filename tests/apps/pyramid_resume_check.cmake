# `mpyr train pyramid` end to end, for level 1 and then level 2 over the exported level 1: a run
# stopped after 2 iterations and resumed to 4 (1 thread, no evaluation) logs exactly what an
# uninterrupted 4-iteration run (2 threads, evaluating every 2 iterations) logs, timing fields
# aside; the evaluating run keeps eval.jsonl and best.ckpt, and `export pyramid` writes a model
# directory that `eval tracking --pyramid` reads (and that a level-2 resume no longer needs).
# cmake -DMPYR=<mpyr> -DCONFIG=<small_pyramid.toml> -DWORK=<scratch dir> -P pyramid_resume_check.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(common train pyramid --level 1 --checkpoint-every 2 --seed 5)
set(new_run --config ${CONFIG} --envs 48)

include(${CMAKE_CURRENT_LIST_DIR}/resume_check_common.cmake)

run(${common} ${new_run} --out ${WORK}/whole --iterations 4 --threads 2 --eval-every 2)
run(${common} ${new_run} --out ${WORK}/halves --iterations 2 --threads 1 --eval-every 0)
execute_process(COMMAND ${MPYR} ${common} --resume ${WORK}/halves --iterations 4 --envs 64 --eval-every 0
                RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET)
if(status EQUAL 0 OR NOT err MATCHES "steps 48 envs; resume it without --envs or with --envs 48")
  message(FATAL_ERROR "resuming with --envs 64 was not refused as expected (exit ${status}): ${err}")
endif()
run(${common} --resume ${WORK}/halves --iterations 4 --threads 1 --eval-every 0)

check_resumed_equals_whole(${WORK}/whole ${WORK}/halves 4)
check_evaluations(${WORK}/whole 2 evals)

run(export pyramid --run ${WORK}/whole --out ${WORK}/export --threads 1)
file(READ ${WORK}/export/level1.manifest.json manifest)
string(JSON exported_iterations GET "${manifest}" iterations)
string(JSON min_success GET "${manifest}" regression min_success_rate)
if(NOT exported_iterations EQUAL 4)
  message(FATAL_ERROR "export of the 4-iteration run says iteration ${exported_iterations}")
endif()
run(eval tracking --pyramid ${WORK}/export --level 1 --json --threads 1)
string(JSON rate GET "${last_output}" overall success_rate)
string(JSON exported_rate GET "${manifest}" eval overall success_rate)
if(NOT rate EQUAL exported_rate)
  message(FATAL_ERROR "eval tracking of the export gives success ${rate}, its manifest ${exported_rate}")
endif()

# level 2 over the exported level 1
set(level2 train pyramid --level 2 --pyramid ${WORK}/export --checkpoint-every 2 --seed 5 --config ${CONFIG2} --envs 48)
run(${level2} --out ${WORK}/l2_whole --iterations 4 --threads 2 --eval-every 2)
run(${level2} --out ${WORK}/l2_halves --iterations 2 --threads 1 --eval-every 0)
file(RENAME ${WORK}/export ${WORK}/export_moved)  # a resume reads its frozen levels from the run itself
run(train pyramid --resume ${WORK}/l2_halves --iterations 4 --threads 1 --eval-every 0)
check_resumed_equals_whole(${WORK}/l2_whole ${WORK}/l2_halves 4)
run(export pyramid --run ${WORK}/l2_whole --out ${WORK}/export2 --threads 1)
run(eval tracking --pyramid ${WORK}/export2 --level 2 --json --threads 1)
string(JSON rate2 GET "${last_output}" overall success_rate)
file(READ ${WORK}/export2/level2.manifest.json manifest2)
string(JSON exported_rate2 GET "${manifest2}" eval overall success_rate)
if(NOT rate2 EQUAL exported_rate2)
  message(FATAL_ERROR "eval tracking --level 2 of the export gives success ${rate2}, its manifest ${exported_rate2}")
endif()
# a pyramid with more levels than the run needs gives its lowest ones: level 2 over export2's
# level 1 (export2 holds levels 1 and 2) trains as over the level-1 export; too few levels are refused
run(train pyramid --level 2 --pyramid ${WORK}/export_moved --checkpoint-every 2 --seed 5 --config ${CONFIG2} --envs 48
    --out ${WORK}/l2_over_one --iterations 2 --threads 1 --eval-every 0)
run(train pyramid --level 2 --pyramid ${WORK}/export2 --checkpoint-every 2 --seed 5 --config ${CONFIG2} --envs 48
    --out ${WORK}/l2_over_two --iterations 2 --threads 1 --eval-every 0)
check_resumed_equals_whole(${WORK}/l2_over_one ${WORK}/l2_over_two 2)
execute_process(COMMAND ${MPYR} train pyramid --level 3 --pyramid ${WORK}/export_moved --out ${WORK}/l3_refused
                        --envs 48 --iterations 1
                RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET)
if(status EQUAL 0 OR NOT err MATCHES "is distilled over the frozen levels 1..2; .* has 1 level")
  message(FATAL_ERROR "level 3 over a one-level pyramid was not refused as expected (exit ${status}): ${err}")
endif()
message(STATUS "pyramid levels 1 and 2: 4 iterations whole == 2 + resumed 2; exports and their evaluations agree; a larger pyramid gives its lower levels")
