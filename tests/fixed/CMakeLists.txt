# Compile-fail checks for magfx::fixed: each tests/fixed/compile_fail/<name>.cpp is compiled twice,
# with MAGFX_COMPILE_FAIL defined (must fail: WILL_FAIL) and without it (the "ok" twin, must
# compile), so a failure proves the rejected line, not a broken snippet.
file(GLOB compile_fail_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp)
foreach(source ${compile_fail_sources})
  get_filename_component(stem ${source} NAME_WE)
  set(cmd ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
      -I${PROJECT_SOURCE_DIR}/fixed/include ${source})
  add_test(NAME fixed_compile_fail_${stem} COMMAND ${cmd} -DMAGFX_COMPILE_FAIL)
  set_tests_properties(fixed_compile_fail_${stem} PROPERTIES WILL_FAIL TRUE LABELS "unit;fixed")
  add_test(NAME fixed_compile_ok_${stem} COMMAND ${cmd})
  set_tests_properties(fixed_compile_ok_${stem} PROPERTIES LABELS "unit;fixed")
endforeach()
