# Test suite: GoogleTest cases registered with ctest, labelled by tier:
# unit, exhaustive, equivalence, golden, real-data, hdl, long.
find_package(GTest REQUIRED)
include(GoogleTest)

# magfx_add_test(<name> LABELS <tier>... SOURCES <files>... DEPENDS <targets>...)
function(magfx_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS;SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  magfx_set_warnings(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MAGFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MAGFX_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

# Every tests/<dir>/<tier>_<what>.cpp is one test executable <dir>_<tier>_<what>,
# labelled with its tier (the file-name prefix) and its folder, and linked with
# every magfx library; realdata_ gives the label real-data.
set(magfx_test_tiers unit exhaustive equivalence golden realdata hdl long)
set(magfx_test_libs magfx::fixed magfx::ref)
foreach(optional analysis rtl_model vectors)
  if(TARGET magfx::${optional})
    list(APPEND magfx_test_libs magfx::${optional})
  endif()
endforeach()
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
foreach(source ${test_sources})
  get_filename_component(stem ${source} NAME_WE)
  get_filename_component(dir ${source} DIRECTORY)
  get_filename_component(dir ${dir} NAME)
  string(REGEX MATCH "^[a-z]+" tier ${stem})
  if(NOT tier IN_LIST magfx_test_tiers)
    message(FATAL_ERROR "tests/${dir}/${stem}.cpp: file name must start with a tier: ${magfx_test_tiers}")
  endif()
  if(tier STREQUAL "realdata")
    set(tier real-data)
  endif()
  string(REPLACE "-" "_" dir_id ${dir})
  magfx_add_test(${dir_id}_${stem} LABELS ${tier} ${dir} SOURCES ${source} DEPENDS ${magfx_test_libs})
endforeach()

# Directories with extra test targets (compile-fail checks, HDL runs) add them here.
foreach(dir fixed hdl vectors)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
