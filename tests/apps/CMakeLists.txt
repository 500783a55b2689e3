# Command-line tests of the mpyr program.

# The committed teacher (assets/models/teacher/) must still track: the full tracking evaluation of
# every bundled clip (about ten seconds) against the thresholds its manifest derives from the
# evaluation at export time, so an engine or task change that breaks the teacher fails CI.
set(TEACHER_DIR ${PROJECT_SOURCE_DIR}/assets/models/teacher)
if(EXISTS ${TEACHER_DIR}/manifest.json)
  file(READ ${TEACHER_DIR}/manifest.json TEACHER_MANIFEST)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TEACHER_DIR}/manifest.json)
  string(JSON TEACHER_MIN_SUCCESS GET "${TEACHER_MANIFEST}" regression min_success_rate)
  string(JSON TEACHER_MAX_G_MPJPE GET "${TEACHER_MANIFEST}" regression max_g_mpjpe_mm)
  add_test(NAME teacher_still_tracks
           COMMAND $<TARGET_FILE:mpyr> eval tracking --checkpoint ${TEACHER_DIR}/policy.ckpt --threads 1
                   --min-success ${TEACHER_MIN_SUCCESS} --max-g-mpjpe ${TEACHER_MAX_G_MPJPE})
  set_tests_properties(teacher_still_tracks PROPERTIES LABELS unit TIMEOUT 300)
  # The same policy with f32 GEMMs, as a CPU without a native bf16 matmul runs it (the fallback of
  # eval tracking): rounding differs, the thresholds still hold.
  add_test(NAME teacher_still_tracks_in_f32
           COMMAND $<TARGET_FILE:mpyr> eval tracking --checkpoint ${TEACHER_DIR}/policy.ckpt --threads 1 --matmul f32
                   --min-success ${TEACHER_MIN_SUCCESS} --max-g-mpjpe ${TEACHER_MAX_G_MPJPE})
  set_tests_properties(teacher_still_tracks_in_f32 PROPERTIES LABELS unit TIMEOUT 300)
else()
  message(STATUS "tests/apps: no committed teacher (assets/models/teacher/manifest.json); teacher_still_tracks not added")
endif()

# The thresholds are enforced: the same evaluation with a bar no policy can pass must fail.
if(EXISTS ${TEACHER_DIR}/manifest.json)
  add_test(NAME teacher_check_can_fail
           COMMAND $<TARGET_FILE:mpyr> eval tracking --checkpoint ${TEACHER_DIR}/policy.ckpt --threads 1
                   --max-g-mpjpe 0.001)
  set_tests_properties(teacher_check_can_fail PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "E_g-mpjpe [0-9.]+ mm is above the allowed 0.00 mm")
endif()

# Training end to end: resume is bit-exact and periodic evaluation leaves training untouched, at
# one thread against two (train_resume_check.cmake).
add_test(NAME train_teacher_resume_and_eval
         COMMAND ${CMAKE_COMMAND} -DMPYR=$<TARGET_FILE:mpyr> -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/small_teacher.cfg
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/train_resume_check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/train_resume_check.cmake)
set_tests_properties(train_teacher_resume_and_eval PROPERTIES LABELS unit TIMEOUT 600)

# Pyramid distillation end to end: resume is bit-exact, evaluation leaves training untouched, and
# an export is read back by eval tracking --pyramid (pyramid_resume_check.cmake).
add_test(NAME train_pyramid_resume_and_export
         COMMAND ${CMAKE_COMMAND} -DMPYR=$<TARGET_FILE:mpyr> -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/small_pyramid.cfg
                 -DCONFIG2=${CMAKE_CURRENT_SOURCE_DIR}/small_pyramid_level2.cfg
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pyramid_resume_check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/pyramid_resume_check.cmake)
set_tests_properties(train_pyramid_resume_and_export PROPERTIES LABELS unit TIMEOUT 600)

# The committed pyramid (assets/models/pyramid/) must still track at level 1: the tracking
# evaluation of every bundled clip with the level-1 encoder mean, against the thresholds its
# manifest derives from the evaluation at export time; and the bar is enforced (a bar no level can
# pass fails). The level is f32, so CPUs without a native bf16 matmul run it as exported.
set(PYRAMID_DIR ${PROJECT_SOURCE_DIR}/assets/models/pyramid)
if(EXISTS ${PYRAMID_DIR}/level1.manifest.json)
  file(READ ${PYRAMID_DIR}/level1.manifest.json PYRAMID1_MANIFEST)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PYRAMID_DIR}/level1.manifest.json)
  string(JSON PYRAMID1_MIN_SUCCESS GET "${PYRAMID1_MANIFEST}" regression min_success_rate)
  string(JSON PYRAMID1_MAX_G_MPJPE GET "${PYRAMID1_MANIFEST}" regression max_g_mpjpe_mm)
  add_test(NAME pyramid_level1_still_tracks
           COMMAND $<TARGET_FILE:mpyr> eval tracking --pyramid ${PYRAMID_DIR} --level 1 --threads 1
                   --min-success ${PYRAMID1_MIN_SUCCESS} --max-g-mpjpe ${PYRAMID1_MAX_G_MPJPE})
  set_tests_properties(pyramid_level1_still_tracks PROPERTIES LABELS unit TIMEOUT 300)
  add_test(NAME pyramid_level1_check_can_fail
           COMMAND $<TARGET_FILE:mpyr> eval tracking --pyramid ${PYRAMID_DIR} --level 1 --threads 1 --max-g-mpjpe 0.001)
  set_tests_properties(pyramid_level1_check_can_fail PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "E_g-mpjpe [0-9.]+ mm is above the allowed 0.00 mm")
  # the prior sanity check runs on the committed level (its figures are in the manifest's docs)
  add_test(NAME pyramid_level1_prior_rollouts
           COMMAND $<TARGET_FILE:mpyr> probe sample --pyramid ${PYRAMID_DIR} --level 1 --rollouts 8 --seconds 2 --json --threads 1)
  set_tests_properties(pyramid_level1_prior_rollouts PROPERTIES LABELS unit TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "\"falls\": [0-9]+")
else()
  message(STATUS "tests/apps: no committed pyramid (assets/models/pyramid/level1.manifest.json); pyramid_level1_still_tracks not added")
endif()
