# A downstream project of magfx, built by tests/install/install_test.sh in both ways a user
# would: against an installed prefix (find_package) or with magfx's sources as a subfolder.
cmake_minimum_required(VERSION 3.25)
project(magfx_downstream LANGUAGES CXX)

set(MAGFX_SOURCE "" CACHE PATH "magfx source tree for add_subdirectory use; empty: find_package")
option(FIXED_ONLY "only magfx::fixed (configured with Eigen, Boost and OpenSSL disabled)" OFF)
if(FIXED_ONLY)
  find_package(magfx 0.1 REQUIRED COMPONENTS fixed)
  add_executable(fixed_only fixed_only.cpp)
  target_link_libraries(fixed_only PRIVATE magfx::fixed)
  return()
endif()
if(MAGFX_SOURCE)
  add_subdirectory(${MAGFX_SOURCE} magfx)
else()
  find_package(magfx 0.1 REQUIRED)
endif()

add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE magfx::fixed magfx::ref magfx::analysis magfx::rtl_model
                      magfx::vectors magfx::hdl)
