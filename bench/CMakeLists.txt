# Google Benchmark programs; run build/bin/doodle_bench (figures go into docs/benchmarks.md).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(sources AND TARGET doodle_test_support)
  add_executable(doodle_bench ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/long_doodle.cpp)
  target_link_libraries(doodle_bench PRIVATE doodle::sdk doodle_test_support benchmark::benchmark_main)
  target_compile_definitions(doodle_bench PRIVATE DOODLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
