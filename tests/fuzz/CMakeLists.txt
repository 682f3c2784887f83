# libFuzzer harnesses of the readers of hostile input (issue 15), built only with MAGFX_FUZZ=ON
# (preset fuzz: clang++, every library compiled with -fsanitize=fuzzer-no-link,address,undefined).
# One ctest per harness, label fuzz, runs it for MAGFX_FUZZ_SECONDS on a corpus seeded at run time
# from the shipped files (run_fuzz.sh); docs/fuzzing.md has the long run.
set(MAGFX_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz ctest runs its harness")

# The readers under test, compiled here from their own sources with the sanitizer flags: only the
# translation units they need (their link closure), not the whole of ref, analysis and vectors
# (with rtl-model, which vectors links): a third of the sanitizer build. The ref part keeps the
# flags of magfx_ref, so ccache shares its objects with a full fuzz build.
set(fuzz_ref_sources calibration calibration_json fit fit_ellipsoid fit_error fit_geometric
    fit_quality fit_six_parameter input_file json_reader json_text number_text output_file
    output_folder samples_io share_dir)
list(TRANSFORM fuzz_ref_sources PREPEND ${PROJECT_SOURCE_DIR}/ref/src/)
list(TRANSFORM fuzz_ref_sources APPEND .cpp)
add_library(magfx_fuzz_ref STATIC ${fuzz_ref_sources})
magfx_set_warnings(magfx_fuzz_ref)
set_target_properties(magfx_fuzz_ref PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(magfx_fuzz_ref PUBLIC ${PROJECT_SOURCE_DIR}/ref/include)
target_compile_features(magfx_fuzz_ref PUBLIC cxx_std_20)
target_link_libraries(magfx_fuzz_ref PUBLIC Eigen3::Eigen Boost::json PRIVATE ${CMAKE_DL_LIBS})

find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(magfx_fuzz_formats STATIC
  ${PROJECT_SOURCE_DIR}/analysis/src/spec_json.cpp ${PROJECT_SOURCE_DIR}/vectors/src/manifest.cpp
  ${PROJECT_SOURCE_DIR}/vectors/src/provenance.cpp ${PROJECT_SOURCE_DIR}/vectors/src/hex_io.cpp
  ${PROJECT_SOURCE_DIR}/vectors/src/sha256.cpp)
magfx_set_warnings(magfx_fuzz_formats)
target_include_directories(magfx_fuzz_formats PUBLIC ${PROJECT_SOURCE_DIR}/analysis/include
                           ${PROJECT_SOURCE_DIR}/vectors/include)
target_compile_definitions(magfx_fuzz_formats PRIVATE
  MAGFX_VECTORS_VERSION="${PROJECT_VERSION}" MAGFX_VECTORS_GIT_REVISION="fuzz")
target_link_libraries(magfx_fuzz_formats PUBLIC magfx_fuzz_ref magfx::fixed OpenSSL::Crypto)

# harness name -> longest input (bytes), seed files (globs under the source root; committed seeds
# for what the tree does not ship)
set(fuzz_spec_json_max_len 8192)
set(fuzz_spec_json_seeds "specs/*.json;specs/modes/*.json")
set(fuzz_recording_max_len 4096)
set(fuzz_recording_seeds
    "data/bazhin/mag_out.txt;data/sunsided-fullsphere/*.csv;data/wmm/test-values.csv")
set(fuzz_calibration_json_max_len 4096)
set(fuzz_calibration_json_seeds "tests/fuzz/seeds/calibration/*.json")
set(fuzz_manifest_max_len 16384)
set(fuzz_manifest_seeds "vectors/golden/*/*/manifest.json")
set(fuzz_hex_max_len 4096)
set(fuzz_hex_seeds "vectors/golden/low-power-12/*/*.hex;vectors/golden/default-16/corners/*.hex")

foreach(harness fuzz_spec_json fuzz_recording fuzz_calibration_json fuzz_manifest fuzz_hex)
  add_executable(${harness} ${harness}.cpp)
  magfx_set_warnings(${harness})
  target_link_libraries(${harness} PRIVATE magfx_fuzz_formats)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  add_test(NAME ${harness}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:${harness}>
                   ${CMAKE_CURRENT_BINARY_DIR}/${harness}.run ${MAGFX_FUZZ_SECONDS}
                   ${${harness}_max_len} ${PROJECT_SOURCE_DIR} ${${harness}_seeds})
  math(EXPR fuzz_timeout "${MAGFX_FUZZ_SECONDS} + 120")
  set_tests_properties(${harness} PROPERTIES LABELS fuzz TIMEOUT ${fuzz_timeout})
endforeach()
