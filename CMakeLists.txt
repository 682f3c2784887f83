# magfx: fixed-point co-design library for magnetometer heading hardware.
cmake_minimum_required(VERSION 3.25)
project(magfx VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Bit-exact fixed-point models of a magnetometer heading pipeline")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/magfx_options.cmake)

option(MAGFX_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(MAGFX_BUILD_BENCH "Build magfx_bench (Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
option(MAGFX_BUILD_APPS "Build the magfx command" ${PROJECT_IS_TOP_LEVEL})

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
if(MAGFX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MAGFX_BUILD_BENCH)
  add_subdirectory(bench)
endif()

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
