# Each motion family is a shared module loaded with dlopen. A plugin includes only the plain-C ABI
# header <doodle/plugin.h> (doodle::plugin); it links nothing of the SDK, so it survives SDK rebuilds.
# `doodle_plugins` builds them all; the executables and tests depend on it (they load them).
add_custom_target(doodle_plugins)
function(doodle_plugin name)
  add_library(doodle_plugin_${name} MODULE ${ARGN})
  target_link_libraries(doodle_plugin_${name} PRIVATE doodle::plugin)
  set_target_properties(doodle_plugin_${name} PROPERTIES
    PREFIX "" OUTPUT_NAME ${name} LIBRARY_OUTPUT_DIRECTORY ${DOODLE_PLUGIN_OUTPUT_DIR}
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden)
  add_dependencies(doodle_plugins doodle_plugin_${name})
  install(TARGETS doodle_plugin_${name} LIBRARY DESTINATION ${DOODLE_INSTALL_PLUGIN_DIR})
endfunction()

file(GLOB plugin_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${plugin_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
