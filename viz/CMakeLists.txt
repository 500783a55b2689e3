# viz/: software rendering of trajectories (filmstrip PNGs). Uses engine only; no GPU, no browser.
find_package(PNG REQUIRED)
file(GLOB VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mpyr_viz STATIC ${VIZ_SOURCES})
target_link_libraries(mpyr_viz PUBLIC mpyr_engine PRIVATE PNG::PNG)
