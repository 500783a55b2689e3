# Humanoid tests: motion import (BVH reader/writer, fuzzing, bundled CMU clips, AMASS .npz).
find_package(ZLIB REQUIRED)
file(GLOB HUMANOID_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${HUMANOID_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  mpyr_add_test(humanoid_${name} SOURCES ${src} LIBS mpyr_humanoid ZLIB::ZLIB)
endforeach()
