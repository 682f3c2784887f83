# HDL tests (label hdl): generated Verilog of every shipped spec and architecture, run in Icarus
# Verilog and Verilator against vector folders, plus one-flipped-bit checks that must fail.
# (Its record families are in tools/selfcheck/, one file each.)
add_executable(hdl_selfcheck_vectors tools/hdl_selfcheck_vectors.cpp
               tools/selfcheck/atan2_x_update_records.cpp tools/selfcheck/differing_outputs.cpp
               tools/selfcheck/directed_records.cpp tools/selfcheck/mode_sites.cpp
               tools/selfcheck/octant_records.cpp tools/selfcheck/random_constants.cpp
               tools/selfcheck/random_records.cpp tools/selfcheck/rotation_gain_records.cpp
               tools/selfcheck/saturating_records.cpp tools/selfcheck/site_records.cpp
               tools/selfcheck/start_value_records.cpp tools/selfcheck/vector_folder.cpp
               tools/selfcheck/weak_field_records.cpp)
magfx_set_warnings(hdl_selfcheck_vectors)
target_link_libraries(hdl_selfcheck_vectors PRIVATE magfx::fixed magfx::analysis magfx::vectors)
add_executable(hdl_requant_exhaustive tools/hdl_requant_exhaustive.cpp)
magfx_set_warnings(hdl_requant_exhaustive)
target_link_libraries(hdl_requant_exhaustive PRIVATE magfx::fixed)
add_executable(hdl_handshake_trace tools/hdl_handshake_trace.cpp)
magfx_set_warnings(hdl_handshake_trace)
target_link_libraries(hdl_handshake_trace PRIVATE magfx::rtl_model magfx::analysis)
add_executable(hdl_generate tools/hdl_generate.cpp)
magfx_set_warnings(hdl_generate)
target_link_libraries(hdl_generate PRIVATE magfx::hdl magfx::analysis)

# One test per simulator, spec and architecture (each builds its model once and runs every
# applicable vector set plus two one-flipped-bit copies that must fail): every shipped spec,
# and the mode-matrix family specs/modes/m*.json (docs/hdl.md), whose self-check sets are kept
# short (their golden sets already hold a few hundred records each).
set(hdl_specs default-16 low-power-12 precise-24 dual-16 accel-16 rounded-16
    modes/m0 modes/m1 modes/m2 modes/m3 modes/m4 modes/m5)
find_program(MAGFX_IVERILOG iverilog)
find_program(MAGFX_VVP vvp)
find_program(MAGFX_VERILATOR verilator)
set(hdl_sims "")
if(MAGFX_IVERILOG AND MAGFX_VVP)
  list(APPEND hdl_sims iverilog)
else()
  message(WARNING "iverilog/vvp not found: the Icarus HDL tests are not registered (scripts/deps.sh)")
endif()
if(MAGFX_VERILATOR)
  list(APPEND hdl_sims verilator)
else()
  message(WARNING "verilator not found: the Verilator HDL tests are not registered (scripts/deps.sh)")
endif()
foreach(sim ${hdl_sims})
  foreach(spec ${hdl_specs})
    foreach(arch pipelined serial)
      string(REPLACE "/" "-" tag ${spec})
      set(name hdl_${sim}_${tag}_${arch})
      # Self-check records: the serial design needs ~100-190 clocks per record.
      if(arch STREQUAL "pipelined")
        set(records 2000)
      elseif(spec MATCHES "^modes/")
        set(records 400)  # the 343 corner records, then random ones
      else()
        set(records 500)
      endif()
      add_test(NAME ${name}
               COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_hdl_sim.sh ${sim}
                       $<TARGET_FILE:hdl_generate> $<TARGET_FILE:hdl_selfcheck_vectors>
                       ${spec} ${arch} ${CMAKE_CURRENT_BINARY_DIR}/work/${sim}-${tag}-${arch}
                       ${PROJECT_SOURCE_DIR}/vectors/golden ${records}
                       $<TARGET_FILE:hdl_handshake_trace>)
      # The mode matrix in Verilator (12 runs, ~35 s each) is left to the long run: Icarus runs
      # it in every CI run, and Verilator runs every shipped spec.
      if(sim STREQUAL "verilator" AND spec MATCHES "^modes/")
        set_tests_properties(${name} PROPERTIES LABELS "hdl;long" TIMEOUT 600)
      else()
        set_tests_properties(${name} PROPERTIES LABELS "hdl" TIMEOUT 600)
      endif()
    endforeach()
  endforeach()
endforeach()

# magfx_requant.v exhaustively against fixed::requantize (small widths, every mode): ~15 s in
# Icarus; Verilator compiles one C++ module per parameter set (3840, ~80 s of CPU), so its run is
# left to the long label.
foreach(sim ${hdl_sims})
  add_test(NAME hdl_requant_exhaustive_${sim}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_hdl_requant.sh ${sim}
                   $<TARGET_FILE:hdl_requant_exhaustive> ${PROJECT_SOURCE_DIR}/hdl/rtl/magfx_requant.v
                   ${CMAKE_CURRENT_BINARY_DIR}/work/requant-exhaustive-${sim})
  if(sim STREQUAL "verilator")
    set_tests_properties(hdl_requant_exhaustive_${sim} PROPERTIES LABELS "hdl;long" TIMEOUT 900)
  else()
    set_tests_properties(hdl_requant_exhaustive_${sim} PROPERTIES LABELS "hdl" TIMEOUT 300)
  endif()
endforeach()

# Lint: verilator --lint-only -Wall without a warning and yosys check -assert on every spec
# above and architecture (a few seconds each).
find_program(MAGFX_YOSYS yosys)
if(MAGFX_VERILATOR AND MAGFX_YOSYS)
  foreach(spec ${hdl_specs})
    foreach(arch pipelined serial)
      string(REPLACE "/" "-" tag ${spec})
      add_test(NAME hdl_lint_${tag}_${arch}
               COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_hdl_lint.sh $<TARGET_FILE:hdl_generate>
                       ${spec} ${arch} ${CMAKE_CURRENT_BINARY_DIR}/work/lint-${tag}-${arch})
      set_tests_properties(hdl_lint_${tag}_${arch} PROPERTIES LABELS "hdl" TIMEOUT 300)
    endforeach()
  endforeach()
else()
  message(WARNING "verilator or yosys not found: the HDL lint tests are not registered (scripts/deps.sh)")
endif()

# unit_generator.cpp (picked up by the tests/ glob) also needs the generator library.
target_link_libraries(hdl_unit_generator PRIVATE magfx::hdl)

# Mutation testing (scripts/mutate-hdl.sh, docs/hdl.md): a cheap subset under the label
# `mutation` (and `hdl`: out of the sanitizer run), in the default run (Icarus, default-16, the first mutant of each kind per
# architecture, 16 mutants, about 2 min on 2 busy cores), the whole catalogue (default-16 and
# low-power-12, both architectures, both simulators) under `long`.
find_package(Python3 COMPONENTS Interpreter)
if(MAGFX_IVERILOG AND MAGFX_VVP AND Python3_Interpreter_FOUND)
  add_test(NAME hdl_mutation_quick
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/mutate_hdl.py --quick
                   --build ${PROJECT_BINARY_DIR} --specs default-16 --sims iverilog
                   --work ${CMAKE_CURRENT_BINARY_DIR}/work/mutation-quick)
  set_tests_properties(hdl_mutation_quick PROPERTIES LABELS "hdl;mutation" TIMEOUT 900)
  if(MAGFX_VERILATOR)
    add_test(NAME hdl_mutation_full
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/mutate_hdl.py
                     --build ${PROJECT_BINARY_DIR}
                     --work ${CMAKE_CURRENT_BINARY_DIR}/work/mutation-full
                     --table ${CMAKE_CURRENT_BINARY_DIR}/work/mutation-table.md)
    set_tests_properties(hdl_mutation_full PROPERTIES LABELS "hdl;long" TIMEOUT 36000)
  endif()
endif()
