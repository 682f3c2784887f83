# Python tests (label python): the pytest suite of the module magfx, run with the interpreter the
# module was built for, from the build tree (PYTHONPATH), against the golden sets and the magfx
# command. The debug preset leaves them out: a Python extension built with ASan needs the ASan
# runtime preloaded into the interpreter.
if(NOT TARGET magfx_python OR NOT TARGET magfx)
  return()
endif()
set(python_env PYTHONPATH=${MAGFX_PYTHON_BUILD_DIR} MAGFX_CLI=$<TARGET_FILE:magfx>
    MAGFX_GOLDEN_DIR=${PROJECT_SOURCE_DIR}/vectors/golden PYTHONDONTWRITEBYTECODE=1)
add_test(NAME python_import COMMAND ${MAGFX_PYTHON_EXECUTABLE} -c "import magfx; print(magfx.__file__)")
add_test(NAME python_pytest
         COMMAND ${MAGFX_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_import python_pytest PROPERTIES LABELS python TIMEOUT 600
                     ENVIRONMENT "${python_env}")
