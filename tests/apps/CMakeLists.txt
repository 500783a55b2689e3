# Command-line tests of the mpyr program.

mpyr_add_test(apps_json_text_test SOURCES json_text_test.cpp LIBS mpyr_app)
# The command-line plumbing (apps/cli.hpp on CLI11): values, defaults, the error messages, --help.
mpyr_add_test(apps_cli_test SOURCES cli_test.cpp LIBS mpyr_app CLI11::CLI11)
# tracking_env_config: substeps follow --dt so that control stays at 30 Hz.
mpyr_add_test(apps_env_config_test SOURCES env_config_test.cpp LIBS mpyr_app)

# Every registered command's generated help (`mpyr <command> --help`, listed by `mpyr --help`)
# exits 0 and names its options; usage errors exit 2 with the message and the usage line.
add_test(NAME mpyr_command_help
         COMMAND ${CMAKE_COMMAND} -DMPYR=$<TARGET_FILE:mpyr> -P ${CMAKE_CURRENT_SOURCE_DIR}/command_help_check.cmake)
set_tests_properties(mpyr_command_help PROPERTIES LABELS unit TIMEOUT 120)

# The committed teachers must still track: the full tracking evaluation against the thresholds each
# manifest derives from its evaluation at export time (about ten seconds), so an engine or task
# change that breaks a teacher fails CI. The default teacher (assets/models/teacher/, the second)
# is checked on its training clips and on the held-out split, each row with its own thresholds;
# the first (assets/models/teacher_v1/) on the ten clips it was trained and exported on. The
# f32 variants run the bf16-trained policies with f32 GEMMs, as a CPU without a native bf16 matmul
# does (the fallback of eval tracking): rounding differs, the thresholds still hold.
set(FIRST_TEN_CLIPS "07_01,10_06,115_02,115_06,13_32,16_07,16_27,35_17,80_10,83_66")
set(TEACHER_DIR ${PROJECT_SOURCE_DIR}/assets/models/teacher)
set(TEACHER_V1_DIR ${PROJECT_SOURCE_DIR}/assets/models/teacher_v1)
# teacher_check(NAME DIR CLIPS [ROW]): NAME and NAME_in_f32 evaluate DIR/policy.ckpt on CLIPS against the
# manifest's regression thresholds (those of regression.ROW when ROW is given)
function(teacher_check name dir clips)
  file(READ ${dir}/manifest.json manifest)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${dir}/manifest.json)
  string(JSON min_success GET "${manifest}" regression ${ARGN} min_success_rate)
  string(JSON max_g_mpjpe GET "${manifest}" regression ${ARGN} max_g_mpjpe_mm)
  foreach(precision run f32)
    set(test_name ${name})
    if(precision STREQUAL "f32")
      set(test_name ${name}_in_f32)
    endif()
    add_test(NAME ${test_name}
             COMMAND $<TARGET_FILE:mpyr> eval tracking --checkpoint ${dir}/policy.ckpt --threads 1 --clips ${clips}
                     --matmul ${precision} --min-success ${min_success} --max-g-mpjpe ${max_g_mpjpe})
    set_tests_properties(${test_name} PROPERTIES LABELS unit TIMEOUT 300)
  endforeach()
endfunction()
if(EXISTS ${TEACHER_DIR}/manifest.json)
  teacher_check(teacher_still_tracks ${TEACHER_DIR} training training)
  teacher_check(teacher_still_tracks_held_out ${TEACHER_DIR} held-out held_out)
else()
  message(STATUS "tests/apps: no committed teacher (assets/models/teacher/manifest.json); teacher_still_tracks not added")
endif()
if(EXISTS ${TEACHER_V1_DIR}/manifest.json)
  teacher_check(teacher_v1_still_tracks ${TEACHER_V1_DIR} ${FIRST_TEN_CLIPS})
endif()

# The thresholds are enforced: the same evaluation with a bar no policy can pass must fail.
if(EXISTS ${TEACHER_DIR}/manifest.json)
  add_test(NAME teacher_check_can_fail
           COMMAND $<TARGET_FILE:mpyr> eval tracking --checkpoint ${TEACHER_DIR}/policy.ckpt --threads 1 --clips training
                   --max-g-mpjpe 0.001)
  set_tests_properties(teacher_check_can_fail PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "E_g-mpjpe [0-9.]+ mm is above the allowed 0.00 mm")
endif()

# The bundled set's held-out split gives the table its training and held-out rows; --clips picks
# clips by name and refuses one the set does not have, naming it.
if(EXISTS ${TEACHER_DIR}/manifest.json)
  add_test(NAME eval_tracking_reports_split_rows
           COMMAND $<TARGET_FILE:mpyr> eval tracking --checkpoint ${TEACHER_DIR}/policy.ckpt --threads 1)
  set_tests_properties(eval_tracking_reports_split_rows PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "training +[0-9.]+% .*\\(13 clips\\).*held_out +[0-9.]+% .*\\(4 clips\\)")
  add_test(NAME eval_tracking_refuses_an_unknown_clip
           COMMAND $<TARGET_FILE:mpyr> eval tracking --checkpoint ${TEACHER_DIR}/policy.ckpt --threads 1 --clips 07_01,99_99)
  set_tests_properties(eval_tracking_refuses_an_unknown_clip PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "no clip '99_99' in the motion set")
endif()

# Training end to end: resume is bit-exact and periodic evaluation leaves training untouched, at
# one thread against two (train_resume_check.cmake).
add_test(NAME train_teacher_resume_and_eval
         COMMAND ${CMAKE_COMMAND} -DMPYR=$<TARGET_FILE:mpyr> -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/small_teacher.toml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/train_resume_check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/train_resume_check.cmake)
set_tests_properties(train_teacher_resume_and_eval PROPERTIES LABELS unit TIMEOUT 600)

# Configs are TOML (docs/configs.md): an old key = value .cfg passed to --config is refused before
# anything is written, with the command that converts it; the conversion script's output of that
# file is read back as the same settings.
add_test(NAME train_refuses_an_old_cfg_config
         COMMAND $<TARGET_FILE:mpyr> train teacher --out ${CMAKE_CURRENT_BINARY_DIR}/old_cfg_run
                 --config ${CMAKE_CURRENT_SOURCE_DIR}/old_format.cfg --iterations 1)
set_tests_properties(train_refuses_an_old_cfg_config PROPERTIES LABELS unit TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "old_format.cfg: an old key = value config \\(.cfg\\); configs are TOML files now: convert it with `python3 scripts/cfg_to_toml.py [^`]*old_format.cfg > [^`]*old_format.toml`")
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME cfg_to_toml_converts_an_old_config
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/cfg_to_toml.py
                   -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/old_format.cfg
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cfg_to_toml_check.cmake)
  set_tests_properties(cfg_to_toml_converts_an_old_config PROPERTIES LABELS unit TIMEOUT 60)
endif()

# Pyramid distillation end to end: resume is bit-exact, evaluation leaves training untouched, and
# an export is read back by eval tracking --pyramid (pyramid_resume_check.cmake).
add_test(NAME train_pyramid_resume_and_export
         COMMAND ${CMAKE_COMMAND} -DMPYR=$<TARGET_FILE:mpyr> -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/small_pyramid.toml
                 -DCONFIG2=${CMAKE_CURRENT_SOURCE_DIR}/small_pyramid_level2.toml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pyramid_resume_check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/pyramid_resume_check.cmake)
set_tests_properties(train_pyramid_resume_and_export PROPERTIES LABELS unit TIMEOUT 600)

# Downstream task training end to end: resume is bit-exact at one thread against two and the
# periodic evaluation leaves training untouched (task_resume_check.cmake), raw and through the
# committed pyramid's z1 when there is one.
set(TASK_PYRAMID "")
set(TASK_PYRAMID3 "")
if(EXISTS ${PROJECT_SOURCE_DIR}/assets/models/pyramid/level1.manifest.json)
  set(TASK_PYRAMID ${PROJECT_SOURCE_DIR}/assets/models/pyramid)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/assets/models/pyramid/level3.manifest.json)
  set(TASK_PYRAMID3 ${PROJECT_SOURCE_DIR}/assets/models/pyramid)
endif()
add_test(NAME train_task_resume_and_eval
         COMMAND ${CMAKE_COMMAND} -DMPYR=$<TARGET_FILE:mpyr> -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/small_task.toml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/task_resume_check -DPYRAMID=${TASK_PYRAMID}
                 -DPYRAMID3=${TASK_PYRAMID3}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/task_resume_check.cmake)
set_tests_properties(train_task_resume_and_eval PROPERTIES LABELS unit TIMEOUT 600)

# The committed pyramid (assets/models/pyramid/: distilled from the second teacher with clip
# switches, docs/pyramid.md) must still track at each level it holds: the tracking evaluation with
# the level's encoder mean of the training and of the held-out clips, against each row's thresholds
# its manifest derives from the evaluation at export time (docs/teacher.md: the margins); the bar is
# enforced (a bar no level can pass fails); above level 1 the table's orderings against the level
# below found at export (over the training clips) still hold (and the inverted orderings fail). The levels are f32, so CPUs
# without a native bf16 matmul run them as exported.
set(PYRAMID_DIR ${PROJECT_SOURCE_DIR}/assets/models/pyramid)
foreach(level 1 2 3)
  set(manifest_path ${PYRAMID_DIR}/level${level}.manifest.json)
  if(NOT EXISTS ${manifest_path})
    message(STATUS "tests/apps: the committed pyramid has no level ${level} (${manifest_path}); its checks not added")
    continue()
  endif()
  file(READ ${manifest_path} manifest)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${manifest_path})
  foreach(row training held_out)
    string(JSON min_success GET "${manifest}" regression ${row} min_success_rate)
    string(JSON max_g_mpjpe GET "${manifest}" regression ${row} max_g_mpjpe_mm)
    string(REPLACE "_" "-" row_clips ${row})
    add_test(NAME pyramid_level${level}_still_tracks_${row}
             COMMAND $<TARGET_FILE:mpyr> eval tracking --pyramid ${PYRAMID_DIR} --level ${level} --threads 1
                     --clips ${row_clips} --min-success ${min_success} --max-g-mpjpe ${max_g_mpjpe})
    set_tests_properties(pyramid_level${level}_still_tracks_${row} PROPERTIES LABELS unit TIMEOUT 300)
  endforeach()
  add_test(NAME pyramid_level${level}_check_can_fail
           COMMAND $<TARGET_FILE:mpyr> eval tracking --pyramid ${PYRAMID_DIR} --level ${level} --threads 1 --clips training --max-g-mpjpe 0.001)
  set_tests_properties(pyramid_level${level}_check_can_fail PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "E_g-mpjpe [0-9.]+ mm is above the allowed 0.00 mm")
  # the random-rollout statistics run on the committed level (their figures: docs/pyramid.md)
  add_test(NAME pyramid_level${level}_prior_rollouts
           COMMAND $<TARGET_FILE:mpyr> probe sample --pyramid ${PYRAMID_DIR} --level ${level} --rollouts 8 --seconds 2 --json --threads 1)
  set_tests_properties(pyramid_level${level}_prior_rollouts PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "\"falls\": [0-9]+")
  # the interpolation and transition probes run on the committed level (their figures: docs/probes.md)
  add_test(NAME pyramid_level${level}_interpolation
           COMMAND $<TARGET_FILE:mpyr> probe interpolate --pyramid ${PYRAMID_DIR} --level ${level} --clips 35_17,80_10 --steps 10 --json --threads 1)
  set_tests_properties(pyramid_level${level}_interpolation PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "\"trend_alphas\": [0-9]+")
  if(level GREATER 1)
    add_test(NAME pyramid_level${level}_composition
             COMMAND $<TARGET_FILE:mpyr> probe compose --pyramid ${PYRAMID_DIR} --context-level ${level} --edit-level 1 --clips 35_17,80_10 --steps 10 --json --threads 1)
    set_tests_properties(pyramid_level${level}_composition PROPERTIES LABELS unit TIMEOUT 300
                         PASS_REGULAR_EXPRESSION "\"source\": {\"weight\": 1.0000")
  endif()
  add_test(NAME pyramid_level${level}_transition
           COMMAND $<TARGET_FILE:mpyr> probe transition --pyramid ${PYRAMID_DIR} --level ${level} --segment-steps 20 --json --threads 1)
  set_tests_properties(pyramid_level${level}_transition PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "\"stable\": (true|false)")
  if(level GREATER 1)
    foreach(invert 0 1)
      if(invert)
        set(name pyramid_level${level}_orderings_check_can_fail)
      else()
        set(name pyramid_level${level}_orderings_hold)
      endif()
      add_test(NAME ${name}
               COMMAND ${CMAKE_COMMAND} -DMPYR=$<TARGET_FILE:mpyr> -DPYRAMID=${PYRAMID_DIR} -DLEVEL=${level}
                       -DINVERT=${invert} -DCLIPS=training -P ${CMAKE_CURRENT_SOURCE_DIR}/pyramid_orderings_check.cmake)
      set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT 300)
      if(invert)
        set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "orderings of level ${level} against level [0-9] no longer hold")
      endif()
    endforeach()
  endif()
endforeach()
# The run -> boxing -> run -> jump -> run sequence of docs/probes.md, which the first pyramid's z1
# diverges on, held upright through every segment by the committed z1.
if(EXISTS ${PYRAMID_DIR}/level1.manifest.json)
  add_test(NAME pyramid_level1_transition_stays_up
           COMMAND $<TARGET_FILE:mpyr> probe transition --pyramid ${PYRAMID_DIR} --level 1
                   --clips 35_17,80_10,35_17,16_07,35_17 --json --threads 1)
  set_tests_properties(pyramid_level1_transition_stays_up PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "\"stable\": true" FAIL_REGULAR_EXPRESSION "\"stable\": false")
endif()
# The first pyramid (assets/models/pyramid_v1/: the first teacher's ten clips; the downstream
# results of docs/downstream.md ran on it) must still track those ten clips at each level.
set(PYRAMID_V1_DIR ${PROJECT_SOURCE_DIR}/assets/models/pyramid_v1)
foreach(level 1 2 3)
  set(manifest_path ${PYRAMID_V1_DIR}/level${level}.manifest.json)
  if(NOT EXISTS ${manifest_path})
    continue()
  endif()
  file(READ ${manifest_path} manifest)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${manifest_path})
  string(JSON min_success GET "${manifest}" regression min_success_rate)
  string(JSON max_g_mpjpe GET "${manifest}" regression max_g_mpjpe_mm)
  add_test(NAME pyramid_v1_level${level}_still_tracks
           COMMAND $<TARGET_FILE:mpyr> eval tracking --pyramid ${PYRAMID_V1_DIR} --level ${level} --threads 1 --clips ${FIRST_TEN_CLIPS}
                   --min-success ${min_success} --max-g-mpjpe ${max_g_mpjpe})
  set_tests_properties(pyramid_v1_level${level}_still_tracks PROPERTIES LABELS unit TIMEOUT 300)
endforeach()

# The densest reproducer of the engine's flagged lanes (docs/physics.md, "Flagged lanes"): 256
# rollouts of the first pyramid's z1 prior pass through the arms' hinge-triple singular poses.
# With the adaptive substeps none diverges; without them (--substeps 1, and the old 300 rad/s
# bound) 31 of 256 do.
if(EXISTS ${PYRAMID_V1_DIR}/level1.manifest.json)
  add_test(NAME engine_singular_poses_stay_finite
           COMMAND $<TARGET_FILE:mpyr> probe sample --pyramid ${PYRAMID_V1_DIR} --level 1 --rollouts 256
                   --seconds 10 --json --threads 1)
  set_tests_properties(engine_singular_poses_stay_finite PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "\"diverged\": 0[,}]")
  add_test(NAME engine_singular_poses_check_can_fail
           COMMAND $<TARGET_FILE:mpyr> probe sample --pyramid ${PYRAMID_V1_DIR} --level 1 --rollouts 256
                   --seconds 10 --json --threads 1 --substeps 1 --max-angular-speed 300)
  set_tests_properties(engine_singular_poses_check_can_fail PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "\"diverged\": [1-9][0-9]*[,}]")
endif()

# --filmstrip: a probe draws its recording, one row per env (here three alphas, four frames each),
# and writes the trajectory beside it when --record is not given.
if(EXISTS ${PYRAMID_DIR}/pyramid.ckpt)
  add_test(NAME pyramid_probe_filmstrip
           COMMAND $<TARGET_FILE:mpyr> probe interpolate --pyramid ${PYRAMID_DIR} --level 2 --clips 35_17,80_10
                   --alphas 0,0.5,1 --steps 10 --threads 1 --filmstrip-frames 4
                   --filmstrip ${CMAKE_CURRENT_BINARY_DIR}/pyramid_probe_filmstrip.png)
  set_tests_properties(pyramid_probe_filmstrip PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "trajectory .*pyramid_probe_filmstrip.traj.*filmstrip .*pyramid_probe_filmstrip.png \\(3 rows of 4 frames\\)")
endif()

# the editing benchmark on the committed pyramid, briefly (its table: docs/probes.md): every level
# reported; an empty edit leaves the motion as it was (locality 0, no distance at any step)
add_test(NAME pyramid_editing_bench
         COMMAND $<TARGET_FILE:mpyr> probe bench --pyramid ${PYRAMID_DIR} --quick --json --threads 1)
set_tests_properties(pyramid_editing_bench PROPERTIES LABELS unit TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "\"level\": 3, \"horizon\": 10, \"interpolation\": {\"pairs\": 1")
add_test(NAME pyramid_editing_bench_empty_edit
         COMMAND $<TARGET_FILE:mpyr> probe bench --pyramid ${PYRAMID_DIR} --quick --json --threads 1 --edit-size 0)
set_tests_properties(pyramid_editing_bench_empty_edit PROPERTIES LABELS unit TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "\"level\": 3.*\"edit\": {\"edits\": 4, \"settled\": 4, \"diverged\": 0, \"mean_locality_steps\": 0.000, \"peak_m\": 0.00000"
                     FAIL_REGULAR_EXPRESSION "\"mean_locality_steps\": (0\\.0*[1-9]|[1-9])|\"peak_m\": 0\\.0*[1-9]|\"decay_m\": \\[[^]]*[1-9]")

# `mpyr motion import DIR --recursive` on a generated AMASS-like folder: names, skipped-file list,
# betas/gender note, one thread against two (motion_import_folder.cmake).
add_test(NAME motion_import_folder
         COMMAND ${CMAKE_COMMAND} -DMPYR=$<TARGET_FILE:mpyr> -DWRITER=$<TARGET_FILE:humanoid_amass_folder_writer>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/motion_import_folder
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/motion_import_folder.cmake)
set_tests_properties(motion_import_folder PROPERTIES LABELS unit TIMEOUT 120)

# The export formats (docs/export.md): `mpyr export pyramid --format torch,onnx` of a seeded pyramid
# with every activation, phases and a multi-frame goal, and of the committed pyramid, read back by
# PyTorch (the export's own pyramid_torch.py) and by ONNX's checker and a NumPy interpreter of the
# ONNX ops (onnx_numpy.py), every output within 1e-5 relative of the C++ reference batch
# (export_formats_check.py). The system Python (Debian's python3-torch, python3-onnx); skipped,
# saying so, when it lacks them.
find_program(MPYR_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(MPYR_SYSTEM_PYTHON)
  set(EXPORT_CHECK ${MPYR_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/export_formats_check.py --mpyr $<TARGET_FILE:mpyr>)
  add_test(NAME pyramid_export_formats_seeded
           COMMAND ${EXPORT_CHECK} --work ${CMAKE_CURRENT_BINARY_DIR}/export_formats_seeded
                   --make-pyramid $<TARGET_FILE:pyramid_export_sample_writer>)
  set_tests_properties(pyramid_export_formats_seeded PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300)
  if(EXISTS ${PYRAMID_DIR}/pyramid.ckpt)
    add_test(NAME pyramid_export_formats_committed
             COMMAND ${EXPORT_CHECK} --work ${CMAKE_CURRENT_BINARY_DIR}/export_formats_committed --pyramid ${PYRAMID_DIR})
    set_tests_properties(pyramid_export_formats_committed PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300)
  endif()
else()
  message(STATUS "tests/apps: no /usr/bin/python3; pyramid_export_formats_* not added")
endif()
# The format export's options: one format alone, chosen levels, no reference batch; an unknown
# format and --format beside --run are refused, saying what was expected.
if(EXISTS ${PYRAMID_DIR}/pyramid.ckpt)
  add_test(NAME export_pyramid_onnx_levels
           COMMAND $<TARGET_FILE:mpyr> export pyramid --pyramid ${PYRAMID_DIR} --format onnx --levels 2
                   --reference-rows 0 --out ${CMAKE_CURRENT_BINARY_DIR}/export_pyramid_onnx_levels)
  set_tests_properties(export_pyramid_onnx_levels PROPERTIES LABELS unit TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "level2_decoder .*exported 3 networks of .* as onnx to")
endif()
add_test(NAME export_pyramid_refuses_unknown_format
         COMMAND $<TARGET_FILE:mpyr> export pyramid --format tf --out ${CMAKE_CURRENT_BINARY_DIR}/export_pyramid_refused)
set_tests_properties(export_pyramid_refuses_unknown_format PROPERTIES LABELS unit TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "--format expects torch, onnx or torch,onnx, got 'tf'")
add_test(NAME export_pyramid_refuses_format_with_run
         COMMAND $<TARGET_FILE:mpyr> export pyramid --format onnx --run ${CMAKE_CURRENT_BINARY_DIR}/no_run
                 --out ${CMAKE_CURRENT_BINARY_DIR}/export_pyramid_refused)
set_tests_properties(export_pyramid_refuses_format_with_run PROPERTIES LABELS unit TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "--format exports a pyramid \\(--pyramid DIR\\|FILE\\); --run")

# Data-parallel training over MPI (docs/distributed.md): 2 ranks against one process, reruns and resume
# over 2 ranks, for each training command (mpi_train_check.cmake, through run_mpi_train_check.sh,
# which skips with 77 when the build has no MPI or mpirun cannot start 2 ranks here).
# checkpoint_compare compares the checkpoints' tensors.
add_executable(checkpoint_compare checkpoint_compare.cpp)
target_link_libraries(checkpoint_compare PRIVATE mpyr_options mpyr_nn)
if(MPYR_MPI)
  set(mpi_built ON)
else()
  set(mpi_built OFF)
endif()
foreach(kind teacher task pyramid)
  add_test(NAME train_${kind}_over_two_ranks
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi_train_check.sh ${mpi_built} "${MPIEXEC_EXECUTABLE}"
                   ${CMAKE_COMMAND} -DMPYR=$<TARGET_FILE:mpyr> -DMPIRUN=${MPIEXEC_EXECUTABLE}
                   -DCOMPARE=$<TARGET_FILE:checkpoint_compare> -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/small_${kind}.toml
                   -DKIND=${kind} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_train_check_${kind} -DPYRAMID3=${TASK_PYRAMID3}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_train_check.cmake)
  set_tests_properties(train_${kind}_over_two_ranks PROPERTIES LABELS unit TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()

# The portable build's golden hashes (docs/physics.md, "Portable builds"): only in that build
# (cmake --preset portable), where they must be the same on every machine kind.
add_executable(checkpoint_hash checkpoint_hash.cpp)
target_link_libraries(checkpoint_hash PRIVATE mpyr_options mpyr_nn)
if(MPYR_PORTABLE)
  add_test(NAME portable_golden_hashes
           COMMAND ${CMAKE_COMMAND} -DMPYR=$<TARGET_FILE:mpyr> -DHASH=$<TARGET_FILE:checkpoint_hash>
                   -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/portable_golden.txt
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/portable_golden -P ${CMAKE_CURRENT_SOURCE_DIR}/portable_golden_check.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(portable_golden_hashes PROPERTIES LABELS unit)
endif()

# The humanoid environment steps the float engine: --precision double, accepted by the engine
# options every command shares, is refused where it would have no effect.
add_test(NAME humanoid_env_refuses_double
         COMMAND $<TARGET_FILE:mpyr> probe sample --precision double --rollouts 2 --seconds 0.1)
set_tests_properties(humanoid_env_refuses_double PROPERTIES LABELS unit TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "--precision double: the humanoid environment runs the float engine")

# The committed task policies (assets/models/tasks/<task>_<interface>/, `mpyr export task`) must still
# earn their return on the run's fixed evaluation episodes: at least the manifest's bar (0.85 x the
# return measured at export), through the committed pyramid.
file(GLOB TASK_MODEL_MANIFESTS ${PROJECT_SOURCE_DIR}/assets/models/tasks/*/manifest.json)
foreach(manifest_path ${TASK_MODEL_MANIFESTS})
  get_filename_component(task_dir ${manifest_path} DIRECTORY)
  get_filename_component(task_name ${task_dir} NAME)
  file(READ ${manifest_path} manifest)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${manifest_path})
  string(JSON min_return GET "${manifest}" regression min_return)
  add_test(NAME task_${task_name}_still_performs
           COMMAND $<TARGET_FILE:mpyr> eval task --run ${task_dir} --pyramid ${PROJECT_SOURCE_DIR}/assets/models/pyramid
                   --threads 1 --min-return ${min_return})
  set_tests_properties(task_${task_name}_still_performs PROPERTIES LABELS unit TIMEOUT 300)
endforeach()
