# Engine tests: MuJoCo and FCL as independent references, physics sanity, stability, determinism.
# Files named *_long_test.cpp (minutes each: the full stability and determinism specs) are
# labelled `long`, which the default test command skips; run them with `ctest -L long`.
file(GLOB ENGINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${ENGINE_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "_long_test$")
    mpyr_add_test(engine_${name} SOURCES ${src} LIBS mpyr_engine mujoco fcl LABELS long)
  else()
    mpyr_add_test(engine_${name} SOURCES ${src} LIBS mpyr_engine mujoco fcl)
  endif()
endforeach()
