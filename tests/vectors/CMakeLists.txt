# Extra vectors tests: byte-identical vectors from g++ -O0 and clang++ -O3 builds (label golden).
# The script compiles with both compilers exactly the sources the minimal generator needs, and
# takes them from CMake, never from a list of its own: CMake links vectors_determinism_gen (the
# same tool, with this build's compiler) with a link map, which names every library member the
# linker took, and writes determinism_sources.txt, every library's sources ("target path" lines).
find_program(MAGFX_CLANGXX clang++)
find_program(MAGFX_GXX g++)
if(MAGFX_CLANGXX AND MAGFX_GXX AND TARGET magfx::vectors AND TARGET magfx_cli)
  add_executable(vectors_determinism_gen ${CMAKE_CURRENT_SOURCE_DIR}/tool/vectors_gen.cpp)
  target_link_libraries(vectors_determinism_gen PRIVATE magfx_cli magfx::vectors)
  set(determinism_map ${CMAKE_CURRENT_BINARY_DIR}/vectors_determinism_gen.map)
  target_link_options(vectors_determinism_gen PRIVATE "LINKER:-Map=${determinism_map}")
  set(determinism_sources "")
  foreach(lib magfx_cli magfx_vectors magfx_ref magfx_analysis magfx_fixed magfx_rtl_model)
    if(NOT TARGET ${lib})
      continue()
    endif()
    get_target_property(type ${lib} TYPE)
    if(type STREQUAL "INTERFACE_LIBRARY")
      continue()
    endif()
    get_target_property(srcs ${lib} SOURCES)
    get_target_property(dir ${lib} SOURCE_DIR)
    foreach(s ${srcs})
      if(NOT IS_ABSOLUTE ${s})
        set(s ${dir}/${s})
      endif()
      string(APPEND determinism_sources "${lib} ${s}\n")
    endforeach()
  endforeach()
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/determinism_sources.txt
       CONTENT "${determinism_sources}")
  add_test(NAME vectors_golden_determinism_gcc_O0_clang_O3
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/determinism
                   ${CMAKE_CURRENT_BINARY_DIR}/determinism_sources.txt ${determinism_map})
  set_tests_properties(vectors_golden_determinism_gcc_O0_clang_O3 PROPERTIES
                       LABELS "golden;vectors" TIMEOUT 400)
endif()

# The tests that regenerate vector sets from command lines parse them with the magfx command's own
# parser (apps/magfx/vectors_options.hpp).
if(TARGET magfx_cli)
  foreach(t vectors_golden_vectors vectors_unit_generate_replay)
    target_link_libraries(${t} PRIVATE magfx_cli)
  endforeach()
endif()

# replay --junit/--json on a corrupted set: valid JUnit XML that names the flipped bit.
if(TARGET magfx)
  add_test(NAME vectors_unit_replay_junit
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/replay_junit.sh $<TARGET_FILE:magfx>
                   ${CMAKE_CURRENT_BINARY_DIR}/replay-junit)
  set_tests_properties(vectors_unit_replay_junit PROPERTIES LABELS "unit;vectors" TIMEOUT 120)
endif()
