# magfx::rtl_model: cycle-accurate models of the heading datapath (pipelined and word-serial).
file(GLOB magfx_rtl_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
magfx_add_library(rtl_model SOURCES ${magfx_rtl_sources} DEPENDS magfx::fixed)
