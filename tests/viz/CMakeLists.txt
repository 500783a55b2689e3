# viz tests: filmstrip geometry (projection vs drawn pixels), labels, frame selection, determinism.
mpyr_add_test(viz_filmstrip_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/filmstrip_test.cpp LIBS mpyr_viz)
