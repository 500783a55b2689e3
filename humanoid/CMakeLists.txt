# humanoid/: SMPL humanoid, motion import (BVH, AMASS .npz), motion library, observations, rewards.
# Knows the engine, never nn/.
# libzip (found in the top-level CMakeLists.txt) reads the .npz zip container (zip_reader.cpp).
file(GLOB HUMANOID_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mpyr_humanoid STATIC ${HUMANOID_SOURCES})
target_link_libraries(mpyr_humanoid PUBLIC mpyr_options mpyr_engine PRIVATE PkgConfig::LIBZIP)
