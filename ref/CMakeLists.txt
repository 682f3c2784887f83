# magfx::ref: double-precision reference model of the heading pipeline (Eigen).
file(GLOB ref_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
magfx_add_library(ref SOURCES ${ref_sources} DEPENDS Eigen3::Eigen Boost::json)
