# Test suite: GoogleTest cases registered with ctest, labelled by tier:
# unit, exhaustive, equivalence, golden, real-data, hdl, long (plus release-only, below).
find_package(GTest REQUIRED)
include(GoogleTest)

# magfx_add_test(<name> LABELS <tier>... SOURCES <files>... DEPENDS <targets>...)
# Test sources include shared helpers as "support/seed.hpp" (tests/ is on the include path).
function(magfx_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS;SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  magfx_set_warnings(${name})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MAGFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MAGFX_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

# What the tests of each folder link: their own component, plus what they honestly need (so an
# include in the wrong direction fails to link). The shipped specs are read with
# analysis::load_spec, which is why rtl-model and hdl tests name magfx::analysis.
set(magfx_test_depends_fixed magfx::fixed)
set(magfx_test_depends_ref magfx::ref)
set(magfx_test_depends_analysis magfx::analysis)
set(magfx_test_depends_rtl_model magfx::rtl_model magfx::analysis)
set(magfx_test_depends_vectors magfx::vectors)
set(magfx_test_depends_hdl magfx::hdl magfx::rtl_model magfx::analysis)
set(magfx_test_depends_dpi magfx::dpi magfx::vectors)  # the C API against the models
set(magfx_test_depends_support "")  # tests of tests/support: GoogleTest only
# Single test files that need more than their folder: <dir>_<stem> -> targets.
set(magfx_test_depends_fixed_unit_heading_pipeline_batch magfx::analysis)  # shipped specs
set(magfx_test_depends_fixed_unit_sincos_table magfx::analysis)  # shipped specs
set(magfx_test_depends_fixed_unit_elaborated_spec magfx::analysis)  # shipped specs, docs table
set(magfx_test_depends_fixed_unit_simd_paths magfx::analysis)  # shipped specs
set(magfx_test_depends_fixed_unit_status_word magfx::analysis)  # shipped specs
set(magfx_test_depends_fixed_unit_simd_paths_broken magfx::analysis)  # shipped specs
# The accuracy sweeps and the generated rounding table use analysis/'s verification tooling
# (cordic_accuracy.hpp with Boost.Multiprecision, the marked-section rewriter).
set(magfx_test_depends_fixed_exhaustive_cordic_atan2 magfx::analysis)
set(magfx_test_depends_fixed_exhaustive_cordic_atan2_16 magfx::analysis)
set(magfx_test_depends_fixed_golden_rounding_table magfx::analysis)

# Extra labels of single test files: <dir>_<stem> -> labels. release-only: too slow under
# ASan/UBSan (the debug preset leaves the 16-bit sweep out by name, CordicAtan2Exhaustive16, as
# gtest_discover_tests keeps only the first label of a list; it runs the smaller widths instead).
set(magfx_test_labels_fixed_exhaustive_cordic_atan2_16 release-only)  # 2^32 pairs, folded

# Every tests/<dir>/<tier>_<what>.cpp is one test executable <dir>_<tier>_<what>, labelled with
# its tier (the file-name prefix) and its folder; realdata_ gives the label real-data. A folder
# whose components are not built (optional components) is skipped.
set(magfx_test_tiers unit exhaustive equivalence golden realdata hdl long)
# Test files are found by name on purpose (unlike the libraries' listed sources): the name is the
# registration, so a test file can never be left out of the suite.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
foreach(source ${test_sources})
  get_filename_component(stem ${source} NAME_WE)
  get_filename_component(dir ${source} DIRECTORY)
  get_filename_component(dir ${dir} NAME)
  if(dir STREQUAL "fuzz")
    continue()  # libFuzzer harnesses: the top-level CMakeLists.txt builds them under MAGFX_FUZZ
  endif()
  string(REGEX MATCH "^[a-z]+" tier ${stem})
  if(NOT tier IN_LIST magfx_test_tiers)
    message(FATAL_ERROR "tests/${dir}/${stem}.cpp: file name must start with a tier: ${magfx_test_tiers}")
  endif()
  if(tier STREQUAL "realdata")
    set(tier real-data)
  endif()
  string(REPLACE "-" "_" dir_id ${dir})
  if(NOT DEFINED magfx_test_depends_${dir_id})
    message(FATAL_ERROR "tests/${dir}/: no magfx_test_depends_${dir_id} in tests/CMakeLists.txt")
  endif()
  set(depends ${magfx_test_depends_${dir_id}} ${magfx_test_depends_${dir_id}_${stem}})
  set(missing FALSE)
  foreach(target ${depends})
    if(NOT TARGET ${target})
      set(missing TRUE)
    endif()
  endforeach()
  if(NOT missing)
    magfx_add_test(${dir_id}_${stem} LABELS ${tier} ${dir} ${magfx_test_labels_${dir_id}_${stem}}
                   SOURCES ${source} DEPENDS ${depends})
  endif()
endforeach()

# Directories with extra test targets (compile-fail checks, HDL runs, install) add them here.
foreach(dir fixed hdl vectors dpi python install cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The command-line tests run the magfx command itself (tests/analysis/unit_cli_*.cpp).
foreach(cli_test analysis_unit_cli_swing)
  if(TARGET ${cli_test} AND TARGET magfx)
    target_compile_definitions(${cli_test} PRIVATE MAGFX_CLI="$<TARGET_FILE:magfx>")
    add_dependencies(${cli_test} magfx)
  endif()
endforeach()
