# Build options shared by every magfx target (never exported to users).

# magfx_add_library(<name> [INTERFACE] [SOURCES ...] [DEPENDS ...])
# Creates target magfx_<name> with alias magfx::<name>, headers under
# <dir>/include, installed and exported.
function(magfx_add_library name)
  cmake_parse_arguments(ARG "INTERFACE" "" "SOURCES;DEPENDS" ${ARGN})
  set(target magfx_${name})
  if(ARG_INTERFACE)
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  else()
    add_library(${target} STATIC ${ARG_SOURCES})
    set(scope PUBLIC)
    magfx_set_warnings(${target})
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  add_library(magfx::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} ${scope}
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} ${scope} cxx_std_20)
  if(ARG_DEPENDS)
    target_link_libraries(${target} ${scope} ${ARG_DEPENDS})
  endif()
  install(TARGETS ${target} EXPORT magfxTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

option(MAGFX_WERROR "Turn warnings into errors on every magfx target (on in the presets)" OFF)

# High warnings on our own code; Eigen and Boost come in as system headers. -Wsign-conversion is
# named on its own: in C++, -Wconversion does not imply it. GCC 12 gives false -Wrestrict
# warnings inside libstdc++'s string insert at -O2 and above (GCC bugs 105329 and 105651, fixed
# in GCC 13) on plain `"literal" + std::string`: silenced for that compiler only.
function(magfx_set_warnings target)
  set(gcc12 $<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wsign-conversion $<${gcc12}:-Wno-restrict>
                         $<$<BOOL:${MAGFX_WERROR}>:-Werror>)
endfunction()
