# The one executable, build/bin/doodle: the command line of CONTRACT.md and the editor.
# Each subcommand lives in its own file under src/commands and registers itself.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/commands/*.cpp)
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(doodle src/main.cpp ${cli_sources} ${command_sources})
target_include_directories(doodle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(doodle PRIVATE doodle::sdk)
target_compile_definitions(doodle PRIVATE DOODLE_VERSION="${PROJECT_VERSION}"
                           DOODLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(doodle PRIVATE stb)
