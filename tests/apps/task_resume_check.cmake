# `mpyr train task` end to end: a reach run through the raw interface stopped after 2 iterations
# and resumed to 4 (1 thread, no evaluation) logs exactly what an uninterrupted 4-iteration run
# (2 threads, evaluating every 2 iterations) logs, timing fields aside; the evaluating run writes
# one eval.jsonl line per evaluation and keeps best.ckpt; a resume refuses another task; the same
# resume check for strike (the target's state resumes with the env). With
# PYRAMID given, the same for speed through the z1 interface of that pyramid (decisions, held
# latents and the runtime's blocks in the checkpoint).
# With PYRAMID3 (a pyramid of three levels), the same for reach through the Residual Interfaces,
# speed through z2 (decisions carried across rollouts) and strike through Mixture of Interfaces
# (whose log and evaluations report the selected levels).
# cmake -DMPYR=<mpyr> -DCONFIG=<small_task.toml> -DWORK=<scratch dir> [-DPYRAMID=<dir>] [-DPYRAMID3=<dir>] -P task_resume_check.cmake
include(${CMAKE_CURRENT_LIST_DIR}/resume_check_common.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(common train task --checkpoint-every 2 --seed 3)

# A run of ARGN in <WORK>/<name>_whole (4 iterations, 2 threads, evaluating every `eval_every`)
# and the same stopped after 2 and resumed to 4 (1 thread, no evaluation) in <name>_halves log the
# same.
function(resume_check name eval_every)
  run(${common} ${ARGN} --out ${WORK}/${name}_whole --iterations 4 --threads 2 --eval-every ${eval_every})
  run(${common} ${ARGN} --out ${WORK}/${name}_halves --iterations 2 --threads 1 --eval-every 0)
  run(${common} --resume ${WORK}/${name}_halves --iterations 4 --threads 1 --eval-every 0)
  check_resumed_equals_whole(${WORK}/${name}_whole ${WORK}/${name}_halves 4)
endfunction()

# eval task on the run's best checkpoint reproduces the evaluation that chose it.
function(check_eval_reproduces_best run_dir)
  file(READ ${run_dir}/best.json best)
  string(JSON best_return GET "${best}" task mean_return)
  run(eval task --run ${run_dir} --envs 8 --json --threads 1)
  string(JSON eval_return GET "${last_output}" mean_return)
  if(NOT eval_return STREQUAL best_return)
    message(FATAL_ERROR "eval task on ${run_dir} gave mean return ${eval_return}, the run's best evaluation ${best_return}")
  endif()
endfunction()
set(new_run --task reach --interface raw --config ${CONFIG} --envs 32 --eval-envs 8)

run(${common} ${new_run} --out ${WORK}/whole --iterations 4 --threads 2 --eval-every 2)
run(${common} ${new_run} --out ${WORK}/halves --iterations 2 --threads 1 --eval-every 0)
execute_process(COMMAND ${MPYR} ${common} --resume ${WORK}/halves --task speed --iterations 4
                RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET)
if(status EQUAL 0 OR NOT err MATCHES "trains reach through raw")
  message(FATAL_ERROR "resuming a reach run as speed was not refused as expected (exit ${status}): ${err}")
endif()
run(${common} --resume ${WORK}/halves --iterations 4 --threads 1 --eval-every 0)
check_resumed_equals_whole(${WORK}/whole ${WORK}/halves 4)

check_evaluations(${WORK}/whole 2 evals task.txt)
foreach(line IN LISTS evals)
  string(JSON episodes GET "${line}" task episodes)
  string(JSON step_reward GET "${line}" task mean_step_reward)
  if(NOT episodes EQUAL 8 OR step_reward LESS 0 OR step_reward GREATER 1)
    message(FATAL_ERROR "eval.jsonl: ${episodes} episodes, mean step reward ${step_reward}: ${line}")
  endif()
endforeach()
# strike: the target is a body of the scene, its state part of the env's
resume_check(strike 0 --task strike --interface raw --config ${CONFIG} --envs 32)

check_eval_reproduces_best(${WORK}/whole)

# export task: the model directory holds the policy alone, evaluates as the run's best did, and
# its manifest's bar is 0.85 x that; eval task --min-return fails above the policy's return.
function(check_export run_dir)
  run(export task --run ${run_dir} --out ${run_dir}_export --envs 8 --threads 1)
  foreach(file policy.ckpt task.txt config.txt eval.json manifest.json log.jsonl)
    if(NOT EXISTS ${run_dir}_export/${file})
      message(FATAL_ERROR "export task wrote no ${file} to ${run_dir}_export")
    endif()
  endforeach()
  file(READ ${run_dir}/best.json best)
  string(JSON best_return GET "${best}" task mean_return)
  run(eval task --run ${run_dir}_export --envs 8 --json --threads 1)
  string(JSON export_return GET "${last_output}" mean_return)
  if(NOT export_return STREQUAL best_return)
    message(FATAL_ERROR "the export of ${run_dir} gave mean return ${export_return}, the run's best ${best_return}")
  endif()
  file(READ ${run_dir}_export/manifest.json manifest)
  string(JSON bar GET "${manifest}" regression min_return)
  execute_process(COMMAND ${MPYR} eval task --run ${run_dir}_export --envs 8 --threads 1 --min-return 1000
                  RESULT_VARIABLE status OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT status EQUAL 1 OR NOT err MATCHES "is below the required 1000.00")
    message(FATAL_ERROR "eval task --min-return 1000 did not fail as expected (exit ${status}): ${err}")
  endif()
  run(eval task --run ${run_dir}_export --envs 8 --threads 1 --min-return ${bar})
endfunction()
check_export(${WORK}/whole)

if(PYRAMID)
  resume_check(z1 2 --task speed --interface z1 --pyramid ${PYRAMID} --config ${CONFIG} --envs 32 --eval-envs 8)
  file(READ ${WORK}/z1_whole/task.txt choice)
  if(NOT choice MATCHES "interface = \"z1\"\npyramid = \"${PYRAMID}\"")  # TOML (docs/configs.md)
    message(FATAL_ERROR "task.txt does not record the z1 interface and its pyramid: ${choice}")
  endif()
endif()
if(PYRAMID3)  # the Residual Interfaces cascade: held residuals and blocks resume with the env
  resume_check(residual 0 --task reach --interface residual --pyramid ${PYRAMID3} --config ${CONFIG} --envs 32)
  # decisions of 5 steps run across the 32-step rollout boundary: carried in the learner
  # checkpoint (ppo.carried.*)
  resume_check(z2 0 --task speed --interface z2 --pyramid ${PYRAMID3} --config ${CONFIG} --envs 32)
  # Mixture of Interfaces on strike: options of 1, 5 or 10 steps, the selector's state, the
  # options' levels; the log has the selected levels' shares and eval.jsonl the choices
  resume_check(moi 2 --task strike --interface moi --pyramid ${PYRAMID3} --config ${CONFIG} --envs 32 --eval-envs 8)
  file(STRINGS ${WORK}/moi_whole/log.jsonl moi_log)
  list(GET moi_log -1 moi_last)
  foreach(level 1 2 3)  # a missing key stops the test
    string(JSON share GET "${moi_last}" selected_level${level})
  endforeach()
  file(STRINGS ${WORK}/moi_whole/eval.jsonl moi_evals)
  list(GET moi_evals -1 moi_eval)
  string(JSON choices GET "${moi_eval}" task choices)
  string(JSON decisions GET "${moi_eval}" task decisions)
  string(JSON c0 GET "${choices}" 0)
  string(JSON c1 GET "${choices}" 1)
  string(JSON c2 GET "${choices}" 2)
  math(EXPR chosen "${c0} + ${c1} + ${c2}")
  if(NOT chosen EQUAL decisions)
    message(FATAL_ERROR "eval.jsonl: choices ${choices} do not add up to the ${decisions} decisions: ${moi_eval}")
  endif()
  check_eval_reproduces_best(${WORK}/moi_whole)
  check_export(${WORK}/moi_whole)  # the selector travels with the policy
endif()
message(STATUS "4 iterations whole == 2 + resumed 2; evaluations: ${evals}")
