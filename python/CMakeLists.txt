# python/: the Python module magfx (pybind11): magfx/__init__.py over the extension
# magfx._magfx. Built into <build>/python/magfx, so PYTHONPATH=<build>/python makes
# `import magfx` work from the build tree; installed under
# <prefix>/lib/python3.X/site-packages/magfx (MAGFX_PYTHON_INSTALL_DIR). docs/python.md.
#
# The interpreter is Debian's /usr/bin/python3 unless Python_EXECUTABLE is given: its
# python3-numpy is what the module is tested with, and a pyenv or venv python3 earlier on PATH
# may have no numpy (and an ABI the Debian pybind11 was not built for).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(WARNING "python3-dev or pybind11-dev missing: the Python module magfx is not built (scripts/deps.sh)")
  return()
endif()

# NO_EXTRAS: no LTO (the magfx libraries are not LTO objects, and clang-tidy reads these flags)
pybind11_add_module(magfx_python MODULE NO_EXTRAS
  src/bind_analysis.cpp
  src/bind_blocks.cpp
  src/bind_quantise.cpp
  src/bind_spec.cpp
  src/bind_vectors.cpp
  src/module.cpp)
magfx_set_warnings(magfx_python)
target_link_libraries(magfx_python PRIVATE magfx::vectors magfx::analysis)
# Exact double-to-integer quantisation only, as vectors/: no FMA contraction.
target_compile_options(magfx_python PRIVATE -ffp-contract=off)
set(magfx_python_dir ${CMAKE_CURRENT_BINARY_DIR}/magfx)
set_target_properties(magfx_python PROPERTIES OUTPUT_NAME _magfx
                      LIBRARY_OUTPUT_DIRECTORY ${magfx_python_dir}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# The pure-Python part next to the extension, refreshed on every build.
add_custom_command(TARGET magfx_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/magfx/__init__.py
          ${magfx_python_dir}/__init__.py)
# For tests/python: the PYTHONPATH of the build tree and the interpreter the module is built for.
set(MAGFX_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "")
set(MAGFX_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "")

set(MAGFX_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages
    CACHE STRING "Where the magfx Python package is installed, relative to the prefix")
install(TARGETS magfx_python LIBRARY DESTINATION ${MAGFX_PYTHON_INSTALL_DIR}/magfx)
install(FILES magfx/__init__.py DESTINATION ${MAGFX_PYTHON_INSTALL_DIR}/magfx)
