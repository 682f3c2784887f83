# magfx::analysis: the analysis of the heading pipeline around fixed/ and ref/: spec JSON, quantisation of a
# reference calibration, the cross-check of fixed against ref, and the error budget.
set(analysis_sources
  src/budget_plots.cpp
  src/budget_report.cpp
  src/cordic_command.cpp
  src/cordic_report.cpp
  src/cross_check.cpp
  src/cross_check_envelope.cpp
  src/cross_check_evaluate.cpp
  src/cross_check_json.cpp
  src/cross_check_merge.cpp
  src/cross_check_recording.cpp
  src/cross_check_table.cpp
  src/error_budget.cpp
  src/error_stats.cpp
  src/heading_run.cpp
  src/heeling_plot.cpp
  src/marked_section.cpp
  src/quantise.cpp
  src/region_field.cpp
  src/search_report.cpp
  src/spec_json.cpp
  src/spec_search.cpp
  src/swing_report.cpp
  src/text_file.cpp
  src/world_map.cpp)
magfx_add_library(analysis SOURCES ${analysis_sources}
                  DEPENDS magfx::fixed magfx::ref Boost::json)
# GCC 12 reports false -Wrestrict positives on operator+(const char*, std::string&&) (GCC PR105329),
# here in error_budget.cpp's term labels; as in vectors/.
target_compile_options(magfx_analysis PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
