# doodle: sketch a character, doodle its motion, watch it move.
cmake_minimum_required(VERSION 3.25)
project(doodle VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(DOODLE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DOODLE_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DOODLE_EDITOR "Build the ImGui editor (needs GLFW and Dear ImGui)" ON)
option(DOODLE_TESTS "Build the tests" ON)
option(DOODLE_WERROR "Treat compiler warnings as errors (the test command and CI turn it on)" OFF)

if(DOODLE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12-14 warn falsely inside libstdc++'s <regex> under -fsanitize=address (GCC PR 105616);
  # the plain build keeps the warning, as an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
add_compile_options(-Wall -Wextra)
if(DOODLE_WERROR)
  add_compile_options(-Werror)
endif()

# Everything lands in build/bin and build/lib so the executable finds plugins relative to itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(DOODLE_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/doodle/plugins)

# The installed layout (`cmake --install build --prefix P`), relative to P: P/bin/doodle finds its
# plugins and data from where it is (sdk/src/vocabulary/search_path.cpp), so P can be anywhere and
# moved. The build tree mirrors it for bin/ and lib/doodle/plugins.
set(DOODLE_INSTALL_DATA_DIR share/doodle)         # vocabularies/, examples/
set(DOODLE_INSTALL_PLUGIN_DIR lib/doodle/plugins)  # the bundled motion plugins
set(DOODLE_INSTALL_CMAKE_DIR lib/cmake/doodle)     # find_package(doodle): doodle::plugin

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# fast_float (header-only, Debian libfast-float-dev): the sketch reader's numbers.
find_path(FAST_FLOAT_INCLUDE_DIR fast_float/fast_float.h REQUIRED)
find_package(PkgConfig REQUIRED)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(TinyGLTF REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of approved plugin modules
find_package(glfw3 3.3)
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)

add_subdirectory(sdk)
add_subdirectory(plugins)
add_subdirectory(editor)
install(DIRECTORY vocabularies/ DESTINATION ${DOODLE_INSTALL_DATA_DIR}/vocabularies)
install(DIRECTORY examples/ DESTINATION ${DOODLE_INSTALL_DATA_DIR}/examples)
# The documentation, for the editor's Help > Documentation to point at.
install(DIRECTORY docs/ DESTINATION ${DOODLE_INSTALL_DATA_DIR}/docs)

if(DOODLE_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(DOODLE_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
