# magfx::dpi: libmagfx_dpi.so, the bit-exact models behind a C API for SystemVerilog DPI-C
# (include/magfx/dpi/magfx_dpi.h, sv/magfx_dpi_pkg.sv; docs/dpi.md). The magfx libraries are
# linked in statically and hidden: the library exports only the magfx_dpi_* functions, so it
# loads into any simulator next to any other C++ code.
add_library(magfx_dpi SHARED src/dpi_objects.cpp src/magfx_dpi.cpp)
add_library(magfx::dpi ALIAS magfx_dpi)
magfx_set_warnings(magfx_dpi)
set_target_properties(magfx_dpi PROPERTIES EXPORT_NAME dpi OUTPUT_NAME magfx_dpi
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(magfx_dpi PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(magfx_dpi PRIVATE magfx::vectors magfx::analysis)
target_link_options(magfx_dpi PRIVATE -Wl,--exclude-libs,ALL)
target_compile_definitions(magfx_dpi PRIVATE MAGFX_DPI_VERSION="${PROJECT_VERSION}")
# Exact double-to-integer quantisation only, as vectors/: no FMA contraction.
target_compile_options(magfx_dpi PRIVATE -ffp-contract=off)

install(TARGETS magfx_dpi EXPORT magfxTargets)
install(FILES include/magfx/dpi/magfx_dpi.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/magfx/dpi)
install(FILES sv/magfx_dpi_pkg.sv sv/tb_magfx_scoreboard.sv DESTINATION ${CMAKE_INSTALL_DATADIR}/magfx/dpi)
