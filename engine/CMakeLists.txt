# engine/: the batched articulated-body simulator. Depends on nothing else in the project.
find_package(fcl REQUIRED)
find_package(tinyxml2 REQUIRED)
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mpyr_engine STATIC ${ENGINE_SOURCES})
target_link_libraries(mpyr_engine PUBLIC mpyr_options Eigen3::Eigen OpenMP::OpenMP_CXX
                      PRIVATE fcl tinyxml2::tinyxml2)
