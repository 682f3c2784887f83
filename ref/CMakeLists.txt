# magfx::ref: double-precision reference model of the heading pipeline (Eigen).
magfx_add_library(ref
  SOURCES
    src/placeholder.cpp
  DEPENDS Eigen3::Eigen Boost::json)
