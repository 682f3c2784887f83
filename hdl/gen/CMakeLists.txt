# magfx::hdl: generates the synthesizable Verilog of a pipeline spec (docs/hdl.md).
# hdl/rtl/magfx_requant.v is embedded into the library at build time, so generated folders are
# self-contained and the primitives have one source.
set(prims ${CMAKE_CURRENT_SOURCE_DIR}/../rtl/magfx_requant.v)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${prims})
file(READ ${prims} MAGFX_PRIMS_TEXT)
configure_file(prims_embed.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/prims_embed.cpp @ONLY)
set(hdl_sources
  src/blocks_pipelined.cpp
  src/generator.cpp
  src/output_buffer.cpp
  src/pnr_wrapper.cpp
  src/serial.cpp
  src/serial_program.cpp
  src/testbench.cpp
  src/testbench_blocks.cpp)
magfx_add_library(hdl SOURCES ${hdl_sources} ${CMAKE_CURRENT_BINARY_DIR}/prims_embed.cpp
                  DEPENDS magfx::fixed magfx::ref)  # ref: output_file
