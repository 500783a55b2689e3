# Data-parallel training end to end (docs/distributed.md), for one training command (KIND: teacher, task or
# pyramid): `mpirun -np 2 mpyr train ...` over E envs ends with the networks and observation
# statistics of the one-process run over the same E envs to 1e-6 relative (1e-5 for the teacher;
# ||a - b|| / ||a|| per tensor; same seed, same minibatches) after `split` iterations (18 optimiser
# steps for the teacher, 4 for the task, 4 for the pyramid level, whose closed loop lets the summation order's
# rounding grow fastest: docs/distributed.md), its Adam moments to 1e-4; two 4-iteration runs over 2 ranks
# are bit-identical (checkpoint and log); a 2-rank run stopped after `split` iterations and
# resumed over 2 ranks logs and saves exactly what the uninterrupted one did; resuming it in one
# process is refused, naming both rank counts. run_mpi_train_check.sh runs it, after checking that
# the build has MPI and mpirun starts 2 ranks here (it skips the test otherwise).
# cmake -DMPYR=<mpyr> -DMPIRUN=<mpirun> -DCOMPARE=<checkpoint_compare> -DCONFIG=<cfg> -DKIND=<kind>
#       -DWORK=<scratch dir> [-DPYRAMID3=<pyramid with 3 levels>] -P mpi_train_check.cmake
# (with PYRAMID3 the task check also compares Mixture of Interfaces over 2 ranks with one process)
if(NOT MPIRUN OR NOT EXISTS "${MPIRUN}")
  message(FATAL_ERROR "no mpirun (MPIRUN='${MPIRUN}'): run this through run_mpi_train_check.sh, which skips then")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/resume_check_common.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
# mpirun as root (CI containers) needs both; --oversubscribe lets 2 ranks share fewer free cores
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
set(mpirun ${MPIRUN} -np 2 --oversubscribe --bind-to none)

set(iterations 4)
set(split 3)
# the networks' and statistics' tolerance: 1e-5 for the teacher, one of whose first-layer weights
# moves by about the learning rate in one summation order and not the other (4.1e-6 from the first
# iteration on, docs/distributed.md), 1e-6 elsewhere
set(net_rtol 1e-6)
if(KIND STREQUAL "teacher")
  set(net_rtol 1e-5)
  set(common train teacher --checkpoint-every 2 --seed 5 --eval-every 0 --threads 1)
  set(new_run --config ${CONFIG} --envs 48)
elseif(KIND STREQUAL "task")
  set(common train task --checkpoint-every 2 --seed 3 --eval-every 0 --threads 1)
  set(new_run --task reach --interface raw --config ${CONFIG} --envs 32 --eval-envs 8)
  # after 1 iteration (4 optimiser steps): from the second rollout on, lanes near a fall amplify the
  # first update's summation-order rounding (1e-7 in the weights) to 3e-4 in the observation mean
  # (engine at the recursive Coriolis derivative; before it the third rollout did, docs/distributed.md)
  set(split 1)
elseif(KIND STREQUAL "pyramid")
  set(common train pyramid --level 1 --checkpoint-every 2 --seed 5 --eval-every 0 --threads 1)
  set(new_run --config ${CONFIG} --envs 48)
  set(split 1)
else()
  message(FATAL_ERROR "KIND ${KIND}: teacher, task or pyramid")
endif()
# what one process and two ranks share: everything but the envs' state (split differently) and
# the decisions running across a rollout boundary (per rank); the Adam moments are averaged
# gradients, which carry the summation order's rounding undamped
set(per_rank --skip env. --skip ppo.carried. --skip run.totals)
set(moments --prefix ppo.actor_adam --prefix ppo.critic_adam --prefix ppo.selector_adam --prefix distill.)

# mpirun -np 2 mpyr ARGS...
function(run_two)
  execute_process(COMMAND ${mpirun} ${MPYR} ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "mpirun -np 2 mpyr ${ARGN}: exit ${status}\n${out}\n${err}")
  endif()
endfunction()

# checkpoint_compare ARGS... must pass
function(compare)
  execute_process(COMMAND ${COMPARE} ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "checkpoint_compare ${ARGN}: exit ${status}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

run(${common} ${new_run} --out ${WORK}/one --iterations ${split})
run_two(${common} ${new_run} --out ${WORK}/halves --iterations ${split})
# 2 ranks x E/2 envs == 1 process x E envs, up to float summation order
compare(${WORK}/one/checkpoint.ckpt ${WORK}/halves/checkpoint.ckpt --rtol ${net_rtol} ${per_rank}
        --skip ppo.actor_adam --skip ppo.critic_adam --skip ppo.selector_adam --skip distill.)
compare(${WORK}/one/checkpoint.ckpt ${WORK}/halves/checkpoint.ckpt --rtol 1e-4 ${moments})

# Mixture of Interfaces (with the committed pyramid's three levels): the selector's gradients and
# the choices' stream over ranks, options running across the rollout boundary on each rank; 2
# iterations (8 optimiser steps), whose worst tensor differs by 2e-7
if(KIND STREQUAL "task" AND PYRAMID3)
  set(moi_run --task strike --interface moi --pyramid ${PYRAMID3} --config ${CONFIG} --envs 32 --eval-envs 8)
  run(${common} ${moi_run} --out ${WORK}/moi_one --iterations 2)
  run_two(${common} ${moi_run} --out ${WORK}/moi_halves --iterations 2)
  compare(${WORK}/moi_one/checkpoint.ckpt ${WORK}/moi_halves/checkpoint.ckpt --rtol 1e-6 ${per_rank}
          --skip ppo.actor_adam --skip ppo.critic_adam --skip ppo.selector_adam)
  compare(${WORK}/moi_one/checkpoint.ckpt ${WORK}/moi_halves/checkpoint.ckpt --rtol 1e-4 ${moments})
endif()

# a temporal level (blocks, children and AR(1) pairs counted over ranks) over the level 1 of the
# one-process run: 2 iterations, whose worst tensor differs by 3e-7
if(KIND STREQUAL "pyramid")
  run(export pyramid --run ${WORK}/one --out ${WORK}/level1 --threads 1)
  get_filename_component(level2_config ${CONFIG} DIRECTORY)
  set(level2 train pyramid --level 2 --pyramid ${WORK}/level1 --config ${level2_config}/small_pyramid_level2.toml
             --envs 48 --seed 5 --eval-every 0 --threads 1 --iterations 2)
  run(${level2} --out ${WORK}/level2_one)
  run_two(${level2} --out ${WORK}/level2_halves)
  compare(${WORK}/level2_one/checkpoint.ckpt ${WORK}/level2_halves/checkpoint.ckpt --rtol 1e-6 ${per_rank}
          --skip distill.)
  compare(${WORK}/level2_one/checkpoint.ckpt ${WORK}/level2_halves/checkpoint.ckpt --rtol 1e-4 --prefix distill.)
endif()

run_two(${common} --resume ${WORK}/halves --iterations ${iterations})
run_two(${common} ${new_run} --out ${WORK}/two --iterations ${iterations})
run_two(${common} ${new_run} --out ${WORK}/two_again --iterations ${iterations})
# reruns and resumes over 2 ranks: the same bits
compare(${WORK}/two/checkpoint.ckpt ${WORK}/two_again/checkpoint.ckpt --skip run.totals)
# (a resumed normaliser's variance may differ in its last bits, in one process too: checkpoints
# keep the variance, not the sum of squares, so loading rounds once; its float scale is the same)
compare(${WORK}/two/checkpoint.ckpt ${WORK}/halves/checkpoint.ckpt --skip run.totals
        --skip ppo.obs_norm.var --skip pyramid.l1.obs_norm.var)
compare(${WORK}/two/checkpoint.ckpt ${WORK}/halves/checkpoint.ckpt --skip run.totals --rtol 1e-12)
check_resumed_equals_whole(${WORK}/two ${WORK}/two_again ${iterations})
check_resumed_equals_whole(${WORK}/two ${WORK}/halves ${iterations})
# the log counts the whole run's env steps
file(STRINGS ${WORK}/two/log.jsonl lines)
list(GET lines 0 first)
string(JSON two_steps GET "${first}" env_steps)
file(STRINGS ${WORK}/one/log.jsonl lines)
list(GET lines 0 first)
string(JSON one_steps GET "${first}" env_steps)
if(NOT two_steps EQUAL one_steps)
  message(FATAL_ERROR "2 ranks logged ${two_steps} env steps per iteration, one process ${one_steps}")
endif()

# the comparison sees training: the 2-rank run of `iterations` differs from the one-process run of
# `split` by far more than 1e-6
execute_process(COMMAND ${COMPARE} ${WORK}/one/checkpoint.ckpt ${WORK}/two/checkpoint.ckpt --rtol 1e-6
                        ${per_rank} --skip ppo.actor_adam --skip ppo.critic_adam --skip ppo.selector_adam
                        --skip distill. RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
if(NOT status EQUAL 1)
  message(FATAL_ERROR "checkpoint_compare did not tell ${split} iterations from ${iterations} (exit ${status})")
endif()

# a 2-rank run resumes with 2 ranks only
execute_process(COMMAND ${MPYR} ${common} --resume ${WORK}/halves --iterations 6
                RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET)
if(status EQUAL 0 OR NOT err MATCHES "was trained by 2 rank\\(s\\); resume it with mpirun -np 2, not 1")
  message(FATAL_ERROR "resuming a 2-rank run in one process was not refused as expected (exit ${status}): ${err}")
endif()
message(STATUS "train ${KIND}: 2 ranks == 1 process to 1e-6, reruns and resumes over 2 ranks bit-identical")
