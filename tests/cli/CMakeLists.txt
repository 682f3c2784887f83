# The table-driven command-line suite (issue 15): one ctest per tests/cli/cases/*.cases file, run by
# run_cases.py against this build's magfx (under ASan+UBSan in the debug preset), label cli.
find_package(Python3 COMPONENTS Interpreter)
if(NOT TARGET magfx OR NOT Python3_Interpreter_FOUND)
  message(WARNING "magfx or python3 missing: the tests/cli case files are not registered")
  return()
endif()

# The whole table must hold at least this many cases (the issue's bar); cases of other helpers'
# files count too, so the check passes once they are all merged.
set(MAGFX_CLI_MIN_CASES 150 CACHE STRING "Fewest cases the tests/cli table may hold")

set(runner ${CMAKE_CURRENT_SOURCE_DIR}/run_cases.py)
file(GLOB case_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.cases)
foreach(case_file ${case_files})
  get_filename_component(stem ${case_file} NAME_WE)
  add_test(NAME cli_cases_${stem}
           COMMAND ${Python3_EXECUTABLE} ${runner} --magfx $<TARGET_FILE:magfx>
                   --src ${PROJECT_SOURCE_DIR} ${case_file})
  set_tests_properties(cli_cases_${stem} PROPERTIES LABELS cli TIMEOUT 1800)
endforeach()

add_test(NAME cli_case_count
         COMMAND ${Python3_EXECUTABLE} ${runner} --list --min ${MAGFX_CLI_MIN_CASES} ${case_files})
set_tests_properties(cli_case_count PROPERTIES LABELS cli TIMEOUT 60)

# The runner itself: wrong expectations, hangs, sanitizer reports and malformed files must fail.
add_test(NAME cli_runner_selftest
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_run_cases.py ${runner}
                 $<TARGET_FILE:magfx> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_runner_selftest PROPERTIES LABELS cli TIMEOUT 120)
