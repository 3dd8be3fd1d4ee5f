# libdoodle: one static library per pipeline stage (sdk/src/<stage>/*.cpp), so that each stage
# builds and tests alone; `doodle::sdk` links them all. No window or GUI dependency here.

function(doodle_stage name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  set(target doodle_${name})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(${target} PUBLIC ${ARG_DEPS})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(${target} INTERFACE ${ARG_DEPS})
  endif()
  add_library(doodle::${name} ALIAS ${target})
endfunction()

doodle_stage(sketch DEPS glm::glm nlohmann_json::nlohmann_json)
doodle_stage(character DEPS doodle::sketch)
doodle_stage(recognition DEPS doodle::sketch PkgConfig::RE2)
doodle_stage(vocabulary DEPS doodle::recognition doodle::character ${CMAKE_DL_LIBS})
doodle_stage(synthesis DEPS doodle::vocabulary doodle::character doodle::recognition)
doodle_stage(render DEPS doodle::synthesis OpenGL::OpenGL OpenGL::EGL)
doodle_stage(export DEPS doodle::synthesis TinyGLTF::TinyGLTF)

add_library(doodle_sdk INTERFACE)
target_link_libraries(doodle_sdk INTERFACE doodle::sketch doodle::character doodle::recognition
                      doodle::vocabulary doodle::synthesis doodle::render doodle::export)
add_library(doodle::sdk ALIAS doodle_sdk)

# The vocabulary stage finds data in the source tree and plugins in the build tree as a fallback.
target_compile_definitions(doodle_vocabulary PRIVATE DOODLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           DOODLE_BINARY_DIR="${PROJECT_BINARY_DIR}")
