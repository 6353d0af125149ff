# Benchmarks (not tests: timings are noisy, compare ratios within one run).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_element bench_element.cpp)
  target_link_libraries(bench_element PRIVATE ancf_core benchmark::benchmark)
  add_executable(bench_render bench_render.cpp)
  target_link_libraries(bench_render PRIVATE benchmark::benchmark)
  ancf_headless_executable(bench_render)
endif()
