# Extra vectors tests: byte-identical vectors from g++ -O0 and clang++ -O3 builds (label golden).
find_program(MAGFX_CLANGXX clang++)
find_program(MAGFX_GXX g++)
if(MAGFX_CLANGXX AND MAGFX_GXX AND TARGET magfx::vectors)
  add_test(NAME vectors_golden_determinism_gcc_O0_clang_O3
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/determinism)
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
