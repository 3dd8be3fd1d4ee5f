# Google Benchmark programs; run build/bin/doodle_bench (figures go into docs/benchmarks.md).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(sources AND TARGET doodle_test_support)
  add_executable(doodle_bench ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/long_doodle.cpp)
  target_link_libraries(doodle_bench PRIVATE doodle::sdk doodle_test_support benchmark::benchmark_main)
  target_compile_definitions(doodle_bench PRIVATE DOODLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # export_bench drives a character rig through the export stage's own header (tinygltf stays private).
  target_include_directories(doodle_bench PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src)
endif()
