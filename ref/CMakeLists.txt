# magfx::ref: double-precision reference model of the heading pipeline (Eigen).
set(ref_sources
  src/attitude.cpp
  src/attitude_io.cpp
  src/calibration.cpp
  src/calibration_json.cpp
  src/datasets.cpp
  src/deviation.cpp
  src/deviation_json.cpp
  src/dual_sensor.cpp
  src/fit.cpp
  src/fit_ellipsoid.cpp
  src/fit_error.cpp
  src/fit_geometric.cpp
  src/fit_quality.cpp
  src/fit_six_parameter.cpp
  src/fit_stream.cpp
  src/heading.cpp
  src/heading_pipeline.cpp
  src/input_file.cpp
  src/json_reader.cpp
  src/json_text.cpp
  src/number_text.cpp
  src/output_file.cpp
  src/output_folder.cpp
  src/recording.cpp
  src/samples_io.cpp
  src/share_dir.cpp
  src/simulator.cpp
  src/swing_io.cpp
  src/tilt.cpp
  src/wmm.cpp
  src/wmm_date.cpp
  src/wmm_model.cpp
  src/wmm_site.cpp)
magfx_add_library(ref SOURCES ${ref_sources} DEPENDS Eigen3::Eigen Boost::json)
target_link_libraries(magfx_ref PRIVATE ${CMAKE_DL_LIBS})  # dladdr in share_dir.cpp
# A program built against the installed package (anywhere) is told where its share/magfx is:
# the exported target carries the prefix relative to the package's own location.
target_compile_definitions(magfx_ref INTERFACE
  $<INSTALL_INTERFACE:MAGFX_SHARE_DIR_HINT="$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/magfx">)
