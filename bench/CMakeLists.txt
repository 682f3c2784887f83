# magfx_bench: one Google Benchmark binary; each bench_*.cpp adds its cases.
# Speed claims are ratios against a baseline measured in the same run.
find_package(benchmark REQUIRED)
set(bench_sources
  bench_fixed_atan2.cpp
  bench_fixed_matvec.cpp
  bench_pipeline.cpp
  bench_ref_fit.cpp
  bench_ref_heading.cpp
  bench_rtl.cpp
  bench_vectors.cpp)
add_executable(magfx_bench ${bench_sources})
magfx_set_warnings(magfx_bench)
target_link_libraries(magfx_bench PRIVATE magfx::fixed magfx::ref benchmark::benchmark_main)
foreach(optional analysis rtl_model vectors)
  if(TARGET magfx::${optional})
    target_link_libraries(magfx_bench PRIVATE magfx::${optional})
  endif()
endforeach()
