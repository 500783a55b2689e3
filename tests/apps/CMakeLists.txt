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
