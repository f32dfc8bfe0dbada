# What `cmake --install build --prefix P` puts under P, and the Debian package made from it
# (README.md, "Installing"; plugins/template/README.md, "Writing an algorithm plug-in"):
#   bin/uavmarl                          the executable
#   lib/libuavmarl_*.so                  the core's layers and the built-in algorithms
#   lib/uavmarl/plugins/*.so             the default plug-ins, found beside bin/ at start
#   include/uavmarl/{core,algorithms,plugins}/...   the headers a plug-in builds against
#   lib/cmake/uavmarl/                   find_package(uavmarl): imported targets
#                                        uavmarl::<layer>, uavmarl::algorithms,
#                                        uavmarl::plugin_api, and uavmarl_add_plugin()
#   lib/python3/dist-packages/uavmarl/   the Python package (plugins/python/CMakeLists.txt)
include(CMakePackageConfigHelpers)

get_property(UAVMARL_LAYER_TARGETS GLOBAL PROPERTY UAVMARL_LAYERS)
install(TARGETS uavmarl RUNTIME DESTINATION bin)
install(TARGETS ${UAVMARL_LAYER_TARGETS} uavmarl_algorithms uavmarl_core uavmarl_plugin_api
        EXPORT uavmarlTargets
        LIBRARY DESTINATION lib
        INCLUDES DESTINATION include/uavmarl)

# Every header of the core, the algorithms (a plug-in may reuse the built-in learners) and
# the plug-in API; nothing of cli/ or tests/.
foreach(folder core algorithms)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/${folder}/ DESTINATION include/uavmarl/${folder}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${CMAKE_SOURCE_DIR}/plugins/plugin_api.h DESTINATION include/uavmarl/plugins)

# The plug-in API version, read from plugin_api.h so that the package states what it builds.
file(STRINGS ${CMAKE_SOURCE_DIR}/plugins/plugin_api.h api_line
     REGEX "kPluginApiVersion = [0-9]+;")
string(REGEX REPLACE ".*kPluginApiVersion = ([0-9]+);.*" "\\1" UAVMARL_PLUGIN_API_VERSION
       "${api_line}")
install(EXPORT uavmarlTargets NAMESPACE uavmarl:: DESTINATION lib/cmake/uavmarl)
configure_package_config_file(${CMAKE_SOURCE_DIR}/plugins/uavmarlConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/uavmarlConfig.cmake
                              INSTALL_DESTINATION lib/cmake/uavmarl)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/uavmarlConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/uavmarlConfig.cmake ${CMAKE_BINARY_DIR}/uavmarlConfigVersion.cmake
        DESTINATION lib/cmake/uavmarl)

# cpack -G DEB (run in the build folder): uavmarl_<version>_<arch>.deb, installing under /usr.
# Its Depends are computed by dpkg-shlibdeps from every ELF file it holds, so they follow
# what the build really links; only what no ELF file shows is named: the Python package's
# interpreter and numpy, which it imports.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME uavmarl)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "uavmarl maintainers <maintainers@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "multi-agent reinforcement learning for UAV medical-supply delivery")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The package's own libraries, so dpkg-shlibdeps resolves them inside it.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS
    ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/core ${CMAKE_BINARY_DIR}/plugins)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-numpy")
include(CPack)
