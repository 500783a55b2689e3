# pyramid/: the latent levels (encoder, prior, decoder), the pyramid checkpoint, closed-loop
# distillation from the tracking teacher, and the levels as tracking controllers.
file(GLOB MPYR_PYRAMID_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mpyr_pyramid STATIC ${MPYR_PYRAMID_SOURCES})
target_link_libraries(mpyr_pyramid PUBLIC mpyr_options mpyr_rl mpyr_nn mpyr_engine mpyr_humanoid)
