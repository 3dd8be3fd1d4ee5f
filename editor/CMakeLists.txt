# The one executable, build/bin/doodle: the command line of docs/contract.md and the editor.
# Each subcommand lives in its own file under src/commands and registers itself.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/commands/*.cpp)
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(doodle src/main.cpp ${cli_sources} ${command_sources})
target_include_directories(doodle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(doodle PRIVATE doodle::sdk)
target_compile_definitions(doodle PRIVATE DOODLE_VERSION="${PROJECT_VERSION}")
install(TARGETS doodle RUNTIME DESTINATION bin)

# The editor's document model (content, commands, undo/redo, autosave, live drawing): no window
# and no ImGui, so that tests/editor_model drives it headless.
file(GLOB editor_model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/app/model/*.cpp)
add_library(doodle_editor_model STATIC ${editor_model_sources})
target_include_directories(doodle_editor_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(doodle_editor_model PUBLIC doodle::sdk Threads::Threads)
target_link_libraries(doodle PRIVATE doodle_editor_model)

# The ImGui editor itself (panels, canvas, main loop), when GLFW and Dear ImGui are there.
if(DOODLE_EDITOR AND glfw3_FOUND AND IMGUI_FOUND)
  file(GLOB editor_ui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/app/ui/*.cpp)
  target_sources(doodle PRIVATE ${editor_ui_sources})
  target_link_libraries(doodle PRIVATE glfw PkgConfig::IMGUI OpenGL::OpenGL)
  target_compile_definitions(doodle PRIVATE DOODLE_HAVE_EDITOR_UI=1)
elseif(DOODLE_EDITOR)
  message(STATUS "doodle: GLFW or Dear ImGui not found; `doodle edit` will say so")
endif()

# tests/editor_model is defined after this folder; link the model into it once it exists, and
# build the motion plugins with it (recognition without them reports every gesture unknown).
function(doodle_link_editor_model_tests)
  if(TARGET editor_model_tests)
    target_link_libraries(editor_model_tests PRIVATE doodle_editor_model)
    file(GLOB plugin_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/plugins/*)
    foreach(dir ${plugin_dirs})
      get_filename_component(plugin ${dir} NAME)
      if(TARGET doodle_plugin_${plugin})
        add_dependencies(editor_model_tests doodle_plugin_${plugin})
      endif()
    endforeach()
  endif()
  # The Xvfb + xdotool end-to-end run of the editor (about a minute; prints SKIP without the tools).
  if(DOODLE_TESTS AND TARGET doodle AND DOODLE_EDITOR AND glfw3_FOUND AND IMGUI_FOUND)
    find_package(Python3 COMPONENTS Interpreter)
    if(Python3_FOUND)
      add_test(NAME editor_e2e COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/editor_e2e/editor_e2e.py
               ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/editor_e2e)
      # The two window tests each run an editor drawing with llvmpipe on its own Xvfb: not at once.
      set_tests_properties(editor_e2e PROPERTIES TIMEOUT 400 LABELS e2e SKIP_REGULAR_EXPRESSION "SKIP:" RESOURCE_LOCK editor_window)
      # Condition-waiting window tests: a long doodle, one spanning days, two editors' autosaves.
      add_test(NAME editor_windows_e2e COMMAND Python3::Interpreter
               ${PROJECT_SOURCE_DIR}/tests/editor_e2e/editor_windows_e2e.py ${PROJECT_BINARY_DIR}
               ${PROJECT_BINARY_DIR}/editor_windows_e2e)
      set_tests_properties(editor_windows_e2e PROPERTIES TIMEOUT 400 LABELS e2e SKIP_REGULAR_EXPRESSION "SKIP:"
                          RESOURCE_LOCK editor_window)
      # The editor as a newcomer meets it: the guide, annotations, the mech-bot switch, Fit and
      # resizing, the Export prompt, examples opened as copies (issue 15).
      add_test(NAME editor_newcomer_e2e COMMAND Python3::Interpreter
               ${PROJECT_SOURCE_DIR}/tests/editor_e2e/editor_newcomer_e2e.py ${PROJECT_BINARY_DIR}
               ${PROJECT_BINARY_DIR}/editor_newcomer_e2e)
      set_tests_properties(editor_newcomer_e2e PROPERTIES TIMEOUT 400 LABELS e2e SKIP_REGULAR_EXPRESSION "SKIP:"
                          RESOURCE_LOCK editor_window)
      # The doodle as a re-editable source: a gesture's apex dragged, a timeline block stretched (issue 15).
      add_test(NAME editor_reshape_e2e COMMAND Python3::Interpreter
               ${PROJECT_SOURCE_DIR}/tests/editor_e2e/editor_reshape_e2e.py ${PROJECT_BINARY_DIR}
               ${PROJECT_BINARY_DIR}/editor_reshape_e2e)
      set_tests_properties(editor_reshape_e2e PROPERTIES TIMEOUT 400 LABELS e2e SKIP_REGULAR_EXPRESSION "SKIP:"
                          RESOURCE_LOCK editor_window)
      # Under the sanitizers the editor runs with ASan and UBSan but no leak check: at exit GLFW
      # dlcloses libGLX_mesa and swrast_dri.so, and what their globals held is then reported as
      # leaked from "<unknown module>", which no suppression can name (with the modules kept
      # loaded, the editor exits with no report).
      if(DOODLE_SANITIZE)
        set_tests_properties(editor_e2e editor_windows_e2e editor_newcomer_e2e editor_reshape_e2e PROPERTIES
                             ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
      endif()
    endif()
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL doodle_link_editor_model_tests)
