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

foreach(dir ref fixed pipeline rtl-model vectors apps hdl)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
