# magfx::rtl_model: cycle-accurate models of the heading datapath (pipelined and word-serial).
set(magfx_rtl_sources
  src/activity.cpp
  src/pipelined.cpp
  src/pipelined_resources.cpp
  src/pipelined_structure.cpp
  src/random_check.cpp
  src/resources.cpp
  src/serial.cpp
  src/serial_structure.cpp
  src/vcd_writer.cpp)
magfx_add_library(rtl_model SOURCES ${magfx_rtl_sources} DEPENDS magfx::fixed)
