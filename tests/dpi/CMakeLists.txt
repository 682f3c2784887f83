# DPI tests (label dpi): the scoreboard testbench tb_magfx_scoreboard.sv in Verilator, with the
# magfx DPI-C model as reference, on generated designs of the shipped specs; and a mutant design
# (one inverted output bit) that it must fail. Label dpi-sim as well: the Verilator model cannot
# load an ASan-built libmagfx_dpi.so, so the debug preset leaves these out.
find_program(MAGFX_VERILATOR verilator)
find_program(MAGFX_PYTHON3 python3)
if(NOT MAGFX_VERILATOR OR NOT MAGFX_PYTHON3 OR NOT TARGET magfx OR NOT TARGET magfx::dpi)
  message(WARNING "verilator, python3 or the magfx command missing: the DPI scoreboard tests are not registered")
  return()
endif()
# name, spec, architecture, samples, mutant (PORT:BIT, or "" for the real design)
set(dpi_runs
  "default-16_pipelined default-16 pipelined 3000 -"
  "default-16_serial default-16 serial 300 -"
  "low-power-12_pipelined low-power-12 pipelined 2000 -"
  "mutant_heading_bit0 default-16 pipelined 500 heading:0"
  "mutant_serial_lvl_y_bit7 default-16 serial 50 lvl_y:7")
foreach(run ${dpi_runs})
  string(REPLACE " " ";" run ${run})
  list(GET run 0 name)
  list(GET run 1 spec)
  list(GET run 2 arch)
  list(GET run 3 count)
  list(GET run 4 mutant)
  if(mutant STREQUAL "-")
    set(mutant "")
  endif()
  add_test(NAME dpi_scoreboard_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_scoreboard.sh $<TARGET_FILE:magfx>
                   $<TARGET_FILE:magfx_dpi> ${PROJECT_SOURCE_DIR}/dpi/sv/magfx_dpi_pkg.sv
                   ${spec} ${arch} ${CMAKE_CURRENT_BINARY_DIR}/work/${name} ${count} 1 ${mutant})
  set_tests_properties(dpi_scoreboard_${name} PROPERTIES LABELS "dpi;dpi-sim" TIMEOUT 600)
endforeach()
