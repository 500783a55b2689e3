# pytest suites of the motionpyramid module (python/, docs/python.md), one CTest test per file, each
# run from its own directory under the build tree with its own pytest temporary directory, so that
# parallel tests share no files. They import the module from the build tree, as docs/python.md
# does, and find `mpyr` (for the replay-hash comparison) through MPYR_BINARY.
if(NOT TARGET motionpyramid)
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest"
                RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
if(missing)
  message(STATUS "tests/python: ${Python3_EXECUTABLE} cannot import numpy and pytest (Debian: "
                 "python3-numpy python3-pytest); the module's tests not added")
  return()
endif()
file(GLOB MPYR_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${MPYR_PYTHON_TESTS})
  get_filename_component(name ${test_file} NAME_WE)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${name})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${work}/tmp
                   ${test_file}
           WORKING_DIRECTORY ${work})
  set_tests_properties(python_${name} PROPERTIES LABELS unit TIMEOUT 300
                       ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:motionpyramid>;PYTHONDONTWRITEBYTECODE=1;MPYR_BINARY=$<TARGET_FILE:mpyr>")
endforeach()
