# magfx::hdl: the Verilog generator (hdl/gen) and the hand-written primitives (hdl/rtl).
add_subdirectory(gen)

# The rtl-model half of scripts/bench-verilator.sh (the Verilator half is built by the script).
if(TARGET magfx::rtl_model AND TARGET magfx::analysis)
  add_executable(hdl_rtl_speed bench/hdl_rtl_speed.cpp)
  magfx_set_warnings(hdl_rtl_speed)
  target_link_libraries(hdl_rtl_speed PRIVATE magfx::rtl_model magfx::analysis)
endif()
