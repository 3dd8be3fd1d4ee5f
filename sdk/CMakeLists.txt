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
  # The stage graph, enforced: every object of the stage, linked with only the stages it names,
  # must resolve. A call into a later stage (a cycle the full link's order would hide) fails here.
  if(sources)
    add_executable(doodle_link_check_${name} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/link_check.cpp)
    target_link_libraries(doodle_link_check_${name} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${target}>" ${ARG_DEPS})
    set_target_properties(doodle_link_check_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/link-check)
  endif()
endfunction()

doodle_stage(sketch DEPS glm::glm nlohmann_json::nlohmann_json)
target_include_directories(doodle_sketch PRIVATE ${FAST_FLOAT_INCLUDE_DIR})
doodle_stage(character DEPS doodle::sketch)
doodle_stage(recognition DEPS doodle::sketch)
doodle_stage(vocabulary DEPS doodle::recognition doodle::character doodle::scene OpenSSL::Crypto ${CMAKE_DL_LIBS})
doodle_stage(synthesis DEPS doodle::vocabulary doodle::character doodle::recognition)
doodle_stage(render DEPS doodle::synthesis doodle::placement OpenGL::OpenGL OpenGL::EGL)
doodle_stage(export DEPS doodle::synthesis TinyGLTF::TinyGLTF)
doodle_stage(scene DEPS doodle::sketch)
doodle_stage(placement DEPS doodle::scene doodle::synthesis)
# Output jobs: render and export to files, with progress and cancellation (stb encodes the PNGs).
doodle_stage(output DEPS doodle::render doodle::export stb)

add_library(doodle_sdk INTERFACE)
target_link_libraries(doodle_sdk INTERFACE doodle::sketch doodle::character doodle::recognition
                      doodle::vocabulary doodle::synthesis doodle::render doodle::export
                      doodle::scene doodle::placement doodle::output)
add_library(doodle::sdk ALIAS doodle_sdk)

# The vocabulary stage finds its data and plugins in the installed layout beside the executable,
# or (run from a build) in the source tree and the build tree.
target_compile_definitions(doodle_vocabulary PRIVATE DOODLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           DOODLE_BINARY_DIR="${PROJECT_BINARY_DIR}"
                           DOODLE_INSTALL_DATA_DIR="${DOODLE_INSTALL_DATA_DIR}"
                           DOODLE_INSTALL_PLUGIN_DIR="${DOODLE_INSTALL_PLUGIN_DIR}")

# The plugin ABI: the plain-C header <doodle/plugin.h>, nothing to link. Plugins in this tree use
# it as doodle::plugin, and an installed doodle exports the same target for plugins of their own
# (find_package(doodle); docs/plugins.md).
add_library(doodle_plugin_abi INTERFACE)
target_include_directories(doodle_plugin_abi INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                       $<INSTALL_INTERFACE:include>)
set_target_properties(doodle_plugin_abi PROPERTIES EXPORT_NAME plugin)
add_library(doodle::plugin ALIAS doodle_plugin_abi)

install(DIRECTORY include/doodle DESTINATION include)
install(TARGETS doodle_plugin_abi EXPORT doodleTargets)
install(EXPORT doodleTargets NAMESPACE doodle:: DESTINATION ${DOODLE_INSTALL_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/doodleConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/doodleConfig.cmake
                              INSTALL_DESTINATION ${DOODLE_INSTALL_CMAKE_DIR})
# Header-only: any architecture may use it. The ABI's own version is checked when a plugin loads.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/doodleConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/doodleConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/doodleConfigVersion.cmake
        DESTINATION ${DOODLE_INSTALL_CMAKE_DIR})
