# The magfx command: a thin layer of subcommands over the libraries. The option parsing shared by
# the commands (options.cpp) and the `magfx vectors` parser are an object library of their own,
# magfx_cli, so that the golden vector tests parse the recorded command lines exactly as the
# command does; Boost.Program_options stays out of the magfx:: libraries.
set(magfx_cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/magfx/options.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/magfx/site_options.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/magfx/vectors_options.cpp)
add_library(magfx_cli OBJECT ${magfx_cli_sources})
magfx_set_warnings(magfx_cli)
target_include_directories(magfx_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/magfx)
target_link_libraries(magfx_cli PUBLIC Boost::program_options magfx::vectors)

set(magfx_app_sources
  magfx/budget_search.cpp
  magfx/cmd_budget.cpp
  magfx/cmd_calibrate.cpp
  magfx/cmd_cordic.cpp
  magfx/cmd_hdl.cpp
  magfx/cmd_heading.cpp
  magfx/cmd_replay.cpp
  magfx/cmd_rtl.cpp
  magfx/cmd_swing.cpp
  magfx/cmd_vectors.cpp
  magfx/cmd_version.cpp
  magfx/cmd_wmm.cpp
  magfx/main.cpp
  magfx/progress.cpp
  magfx/region_options.cpp)
add_executable(magfx ${magfx_app_sources})
magfx_set_warnings(magfx)
target_link_libraries(magfx PRIVATE magfx_cli magfx::ref magfx::fixed Boost::json)
foreach(optional analysis rtl_model vectors hdl)
  if(TARGET magfx::${optional})
    target_link_libraries(magfx PRIVATE magfx::${optional})
  endif()
endforeach()
target_compile_definitions(magfx PRIVATE MAGFX_VERSION="${PROJECT_VERSION}")
install(TARGETS magfx)
