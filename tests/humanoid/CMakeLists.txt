# Humanoid tests: motion import (BVH reader/writer, fuzzing, bundled CMU clips, AMASS .npz), motion
# library, tracking. Files named *_long_test.cpp are slow or known-failing checks: label long.
find_package(ZLIB REQUIRED)
file(GLOB HUMANOID_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${HUMANOID_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "_long_test$")
    mpyr_add_test(humanoid_${name} SOURCES ${src} LIBS mpyr_humanoid ZLIB::ZLIB LABELS long)
  else()
    mpyr_add_test(humanoid_${name} SOURCES ${src} LIBS mpyr_humanoid ZLIB::ZLIB)
  endif()
endforeach()

# Writes the AMASS-like test folder (amass_folder_fixture.hpp) for the command-line test
# tests/apps/motion_import_folder.cmake.
add_executable(humanoid_amass_folder_writer amass_folder_writer.cpp)
target_link_libraries(humanoid_amass_folder_writer PRIVATE mpyr_options ZLIB::ZLIB)
