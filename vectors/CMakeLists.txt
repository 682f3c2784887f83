# magfx::vectors: golden test vectors ($readmemh hex files + JSON manifest) for RTL testbenches,
# generated from the bit-exact fixed/ pipeline and checked back by `magfx replay`.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of every file (libssl-dev)
find_package(Threads REQUIRED)  # generate() computes the next chunk while writing this one
set(vectors_sources
  src/args.cpp
  src/blocks.cpp
  src/generate.cpp
  src/hex_io.cpp
  src/inputs_io.cpp
  src/manifest.cpp
  src/provenance.cpp
  src/reading_synthesis.cpp
  src/replay.cpp
  src/replay_comparison.cpp
  src/replay_folder.cpp
  src/replay_formats.cpp
  src/replay_stream.cpp
  src/rtl_timing.cpp
  src/run.cpp
  src/scenarios.cpp
  src/sha256.cpp
  src/start_value.cpp)
set(vectors_depends magfx::fixed magfx::ref magfx::analysis Boost::json OpenSSL::Crypto Threads::Threads)
if(TARGET magfx::rtl_model)
  list(APPEND vectors_depends magfx::rtl_model)
endif()
magfx_add_library(vectors SOURCES ${vectors_sources} DEPENDS ${vectors_depends})
if(TARGET magfx::rtl_model)
  target_compile_definitions(magfx_vectors PRIVATE MAGFX_VECTORS_HAVE_RTL=1)
endif()
# The vector bits must not depend on the compiler: no FMA contraction in anything computed here.
target_compile_options(magfx_vectors PRIVATE -ffp-contract=off)

# Provenance written into every manifest: version and git revision (read at configure time).
set(magfx_git_revision unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE rev
                  RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rc EQUAL 0 AND rev)
    set(magfx_git_revision ${rev})
  endif()
endif()
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/provenance.cpp APPEND PROPERTY
  COMPILE_DEFINITIONS MAGFX_VECTORS_VERSION="${PROJECT_VERSION}"
                      MAGFX_VECTORS_GIT_REVISION="${magfx_git_revision}")
# GCC 12 reports false -Wrestrict positives on operator+(const char*, std::string&&) (GCC PR105329).
# The other sources build such strings by appending; json_text.cpp still has two such lines.
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/json_text.cpp APPEND PROPERTY
  COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
