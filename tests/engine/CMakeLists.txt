# Engine tests: MuJoCo and FCL as independent references, physics sanity, stability, determinism.
file(GLOB ENGINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${ENGINE_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  mpyr_add_test(engine_${name} SOURCES ${src} LIBS mpyr_engine mujoco fcl)
endforeach()
