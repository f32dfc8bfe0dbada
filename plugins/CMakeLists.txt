# Plug-ins see the registry's layer (core/CMakeLists.txt) and plugins/, the folder of
# plugin_api.h, and nothing above.
uavmarl_expose(plugins plugins)
add_library(uavmarl_plugin_api INTERFACE)
target_include_directories(uavmarl_plugin_api INTERFACE
                           $<BUILD_INTERFACE:${UAVMARL_LAYER_TREES}/plugins>
                           $<INSTALL_INTERFACE:include/uavmarl>)
target_link_libraries(uavmarl_plugin_api INTERFACE uavmarl_train)
set_target_properties(uavmarl_plugin_api PROPERTIES EXPORT_NAME plugin_api)

add_library(uavmarl_plugin_loader STATIC plugin_loader.cpp)
target_link_libraries(uavmarl_plugin_loader PUBLIC uavmarl_plugin_api ${CMAKE_DL_LIBS})

# uavmarl_add_plugin(NAME SOURCES...): a shared library in <build>/plugins that the
# executable loads at start; only the entry point is exported.
function(uavmarl_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE uavmarl_plugin_api)
  set_target_properties(${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${UAVMARL_PLUGIN_OUTPUT_DIR}
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    INSTALL_RPATH "$ORIGIN/../..")
  install(TARGETS ${name} LIBRARY DESTINATION lib/uavmarl/plugins)
endfunction()

uavmarl_add_plugin(uavmarl_random random/random_policy.cpp)
uavmarl_add_plugin(uavmarl_greedy greedy/greedy_policy.cpp greedy/greedy_dispatch.cpp)
add_custom_target(uavmarl_default_plugins DEPENDS uavmarl_random uavmarl_greedy)

# The Python module: uavmarl plugged into Python (python/CMakeLists.txt).
add_subdirectory(python)
