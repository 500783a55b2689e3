# Viewer tests: the committed bundle is fresh, and the page written by `mpyr view` works in
# headless Chromium (run_browser_test.sh; skipped, and saying so, only when Chromium is missing).
add_executable(viewer_make_sample ${CMAKE_CURRENT_SOURCE_DIR}/make_sample.cpp)
target_link_libraries(viewer_make_sample PRIVATE mpyr_options mpyr_engine)
if(TARGET mpyr)
  add_test(NAME viewer_browser
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_browser_test.sh $<TARGET_FILE:mpyr>
                   $<TARGET_FILE:viewer_make_sample> ${PROJECT_SOURCE_DIR}/viewer ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(viewer_browser PROPERTIES LABELS "unit;browser" SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
# `cmake --build <dir> --target viewer_bundle` rebuilds viewer/dist/viewer.js from the sources.
add_custom_target(viewer_bundle COMMAND bash ${PROJECT_SOURCE_DIR}/viewer/build.sh
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/viewer USES_TERMINAL)
