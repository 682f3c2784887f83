# magfx: fixed-point co-design library for magnetometer heading hardware.
cmake_minimum_required(VERSION 3.25)
project(magfx VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Bit-exact fixed-point models of a magnetometer heading pipeline")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Release by default, but only as the top-level project: under add_subdirectory the parent's
# build type (even none) is the parent's choice.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/magfx_options.cmake)

option(MAGFX_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(MAGFX_BUILD_BENCH "Build magfx_bench (Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
option(MAGFX_BUILD_APPS "Build the magfx command" ${PROJECT_IS_TOP_LEVEL})
# The libFuzzer harnesses of tests/fuzz instead of the test suite (clang++; preset fuzz).
option(MAGFX_FUZZ "Build the libFuzzer harnesses (tests/fuzz) instead of the tests" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.81 REQUIRED COMPONENTS json program_options)

# Libraries, in dependency order: fixed needs nothing, ref needs Eigen,
# rtl-model builds on fixed, vectors on all of them; dpi (libmagfx_dpi.so) and python (the
# module magfx) on vectors.
add_subdirectory(fixed)
add_subdirectory(ref)
foreach(component analysis rtl-model vectors hdl dpi python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()

if(MAGFX_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(MAGFX_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
elseif(MAGFX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MAGFX_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The shipped specs and recordings, found at run time from the binaries' location
# (ref/include/magfx/ref/share_dir.hpp): installed under <prefix>/share/magfx, and linked into
# <top build dir>/share/magfx so that build-tree binaries (and a parent project's, under
# add_subdirectory) find the source tree's copies the same way.
set(magfx_share_subdir ${CMAKE_INSTALL_DATADIR}/magfx)
install(DIRECTORY specs data DESTINATION ${magfx_share_subdir})
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/magfx)
foreach(folder specs data)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder} ${CMAKE_BINARY_DIR}/share/magfx/${folder}
       SYMBOLIC)
endforeach()

# find_package(magfx) support.
install(EXPORT magfxTargets NAMESPACE magfx:: FILE magfxTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/magfx)
configure_package_config_file(cmake/magfxConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/magfxConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/magfx)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/magfxConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/magfxConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/magfxConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/magfx)

# pkg-config: magfx.pc (every library) and magfx-fixed.pc (the header-only fixed/), relocatable
# (prefix relative to the .pc file's own folder).
include(cmake/magfx_pkgconfig.cmake)
