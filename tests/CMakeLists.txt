# One test executable per SDK stage (tests/<stage>/*_test.cpp) plus the editor's tests.
# tests/support holds the generators of sketched characters and doodles shared by the tests.
include(GoogleTest)
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(doodle_test_support STATIC ${support_sources})
target_include_directories(doodle_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(doodle_test_support PUBLIC doodle::sdk GTest::gtest)

function(doodle_test_folder stage)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  set(target ${stage}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE doodle_test_support doodle::sdk GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    DOODLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DOODLE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(${target} doodle_plugins doodle)
  # One label (gtest_discover_tests flattens a list), a regular expression away from either
  # selection: `ctest -L unit` runs every stage's tests, `ctest -L unit-render` one stage's.
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS unit-${stage})
endfunction()

foreach(stage sketch character recognition vocabulary synthesis render export output scene placement cli editor_model)
  doodle_test_folder(${stage})
endforeach()
# The export tests read the glTF model as tinygltf holds it, the export stage's own header.
target_include_directories(export_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src)
# The sketch tests hold the reader's fast path to the DOM reader (sketch/plain_sketch.hpp).
target_include_directories(sketch_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src)
# The render tests read the PNGs `doodle render` writes (stb_image).
target_link_libraries(render_tests PRIVATE stb)
# tests/vocabulary/install_test installs this build and builds a plugin project against it with
# the same cmake, generator and compiler; it needs everything installed built first.
target_compile_definitions(vocabulary_tests PRIVATE DOODLE_CMAKE_COMMAND="${CMAKE_COMMAND}"
  DOODLE_CMAKE_GENERATOR="${CMAKE_GENERATOR}" DOODLE_CXX_COMPILER="${CMAKE_CXX_COMPILER}")
target_compile_definitions(doodle_test_support PRIVATE
  DOODLE_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DOODLE_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}")

# Deliberately broken (and deliberately old or odd) plugins for the plugin host tests, built into
# build/test-plugins/. The editor's tests load some too (a plugin's messages in the log panel, a
# plugin crash that must cost no drawing).
function(doodle_test_plugin name source)
  add_library(test_plugin_${name} MODULE vocabulary/broken_plugins/${source})
  target_link_libraries(test_plugin_${name} PRIVATE doodle::plugin)
  set_target_properties(test_plugin_${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/test-plugins)
  foreach(tests vocabulary_tests editor_model_tests)
    if(TARGET ${tests})
      add_dependencies(${tests} test_plugin_${name})
    endif()
  endforeach()
endfunction()
foreach(source wrong_abi.cpp missing_symbol.cpp bad_motions.cpp refuses.cpp marker.cpp newer_minor.cpp
               abi_one.cpp old_style.cpp lifecycle.c misspelled_threshold.cpp swapper.cpp)
  get_filename_component(broken ${source} NAME_WE)
  doodle_test_plugin(${broken} ${source})
endforeach()
# Plugins that crash, hang or quit (one source, five behaviours): their trial run must refuse the
# first four, and `fragile` passes it and crashes later. Test-only, never in a shipped vocabulary.
foreach(hostile crash_init crash_identify hang_identify exit_init fragile)
  string(TOUPPER ${hostile} way)
  doodle_test_plugin(${hostile} hostile.cpp)
  target_compile_definitions(test_plugin_${hostile} PRIVATE HOSTILE_${way} HOSTILE_NAME="${hostile}")
  # A real fault, not a sanitizer's report of one (DOODLE_SANITIZE): the trial must see the signal.
  target_compile_options(test_plugin_${hostile} PRIVATE -fno-sanitize=all)
endforeach()
# Plugins that write lines of their own on the trial's report pipe (one source, two behaviours).
foreach(forged forged_report flood_report)
  doodle_test_plugin(${forged} forged_report.cpp)
  target_compile_definitions(test_plugin_${forged} PRIVATE FORGED_NAME="${forged}")
endforeach()
target_compile_definitions(test_plugin_flood_report PRIVATE FORGED_FLOOD)
# The plugin host's tests also load modules directly, as a host of another minor would.
if(TARGET vocabulary_tests)
  target_include_directories(vocabulary_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src)
endif()

# A tool to write generated doodles as sketch files (for looking at what the tests draw).
add_executable(doodle_generate tools/generate.cpp)
target_link_libraries(doodle_generate PRIVATE doodle_test_support doodle::sdk)

# The outside-view corpora (tests/outside): doodles and characters drawn from docs/contract.md alone,
# with wide variation, held to accuracy floors. Their full reports: run the scripts with --help.
find_package(Python3 COMPONENTS Interpreter)
# The stage graph for includes (the link checks in sdk/CMakeLists.txt hold it for calls).
if(Python3_FOUND)
  add_test(NAME stage_includes COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_stage_includes.py)
  set_tests_properties(stage_includes PROPERTIES LABELS build)
endif()
if(Python3_FOUND AND TARGET doodle)
  add_test(NAME outside_motion_corpus
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/outside/motion_corpus.py --n 200 --seed 2024
                   --doodle $<TARGET_FILE:doodle> --min-correct 97.5 --show 5)
  add_test(NAME outside_character_corpus
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/outside/character_corpus.py --n 300 --seed 1
                   --doodle $<TARGET_FILE:doodle> --out ${PROJECT_BINARY_DIR}/outside_character_failures
                   --min-correct 88 --max-mislabelled 0.5)
  # Corpus B (a second generator, independent of the first): every input profile, scribbles.
  # The floors are what seed 3 held when they were set (session 9: 98.6 %, 96.1 %, 1 of 36).
  add_test(NAME outside_doodle_corpus_b
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/outside/doodle_corpus_b.py --n 180 --seed 3
                   --doodle $<TARGET_FILE:doodle> --min-correct 98.5 --min-doodles 96.0 --max-scribbles-named 1)
  # The recorded corpus: 100 doodles drawn with the mouse into the editor under Xvfb, kept as the
  # editor saved them with their input logs (tests/fixtures/recorded; record_corpus.py record).
  # The floors are what it held when they were set (session 10: 99.3 %, 96.0 %).
  add_test(NAME outside_recorded_corpus
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/outside/record_corpus.py score
                   ${PROJECT_SOURCE_DIR}/tests/fixtures/recorded --doodle $<TARGET_FILE:doodle>
                   --min-correct 99.5 --min-doodles 98.5)
  # Corpus C (a third generator, written from the contract alone without reading A or B, with
  # event-driven mice and mid-air hesitations): floors from seed 5 (session 10: 96.8 %, 86.5 %, 0 of 49; session 11: 98.0 %, 92.0 %; session 13: 98.2 %, 92.5 %).
  add_test(NAME outside_doodle_corpus_c
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/outside/doodle_corpus_c.py --n 60 --seed 5
                   --doodle $<TARGET_FILE:doodle> --min-correct 98.2 --min-doodles 92.5 --max-scribbles-named 0)
  # Corpus D (a fourth generator, written from the contract and the paper alone by someone who read
  # neither the other generators nor the recognizer): floors from seed 21 (session 15: 100 %, 100 %,
  # 0 of 20), a doodle or two below.
  add_test(NAME outside_doodle_corpus_d
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/outside/doodle_corpus_d.py --n 60 --seed 21
                   --doodle $<TARGET_FILE:doodle> --min-correct 99.0 --min-doodles 96.0 --max-scribbles-named 0)
  set_tests_properties(outside_motion_corpus outside_character_corpus outside_doodle_corpus_b outside_recorded_corpus
                       outside_doodle_corpus_c outside_doodle_corpus_d
                       PROPERTIES TIMEOUT 600 LABELS outside)
endif()
