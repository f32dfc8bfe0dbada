# The Python module (plugins/python/README.md): build/python/uavmarl/, a package of the
# wrapper (uavmarl/*.py, copied) and the compiled _uavmarl, importable with
# PYTHONPATH=build/python /usr/bin/python3. Built when pybind11 and Python's headers are
# found, unless -DUAVMARL_PYTHON=OFF.
if(NOT UAVMARL_PYTHON)
  message(STATUS "uavmarl: the Python module is off (UAVMARL_PYTHON=OFF)")
  return()
endif()

# Debian's interpreter, which has numpy and torch, rather than whatever python3 is first
# on PATH; -DPython_EXECUTABLE=... chooses another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(WARNING "uavmarl: the Python module is not built: pybind11 or Python's headers not "
                  "found (install pybind11-dev and python3-dev, as scripts/setup.sh does, or "
                  "pass -DUAVMARL_PYTHON=OFF to silence this)")
  return()
endif()

set(UAVMARL_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/uavmarl)
pybind11_add_module(uavmarl_python MODULE NO_EXTRAS
  module.cpp bind_config.cpp bind_batch_env.cpp bind_policy.cpp
  batch_env.cpp batch_policy.cpp module_config.cpp module_registry.cpp)
# Only the layers it uses (core/CMakeLists.txt): no service, OpenStreetMap reader or bench.
target_link_libraries(uavmarl_python PRIVATE uavmarl_algorithms uavmarl_plugin_loader uavmarl_run)
set_target_properties(uavmarl_python PROPERTIES
  OUTPUT_NAME _uavmarl
  LIBRARY_OUTPUT_DIRECTORY ${UAVMARL_PYTHON_PACKAGE_DIR})
# The module loads the default plug-ins from <build>/plugins at import.
add_dependencies(uavmarl_python uavmarl_default_plugins)

file(GLOB UAVMARL_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/uavmarl/*.py)
foreach(source ${UAVMARL_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${UAVMARL_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()
# Installed (plugins/install.cmake): the package goes where Debian's python3 looks, under the
# prefix; the module finds the libraries three folders up and the default plug-ins in
# lib/uavmarl/plugins (uavmarl/__init__.py).
set(UAVMARL_PYTHON_INSTALL_DIR lib/python3/dist-packages/uavmarl CACHE STRING
    "Where cmake --install puts the Python package, under the prefix")
set_target_properties(uavmarl_python PROPERTIES INSTALL_RPATH "$ORIGIN/../../..")
install(TARGETS uavmarl_python LIBRARY DESTINATION ${UAVMARL_PYTHON_INSTALL_DIR})
install(FILES ${UAVMARL_PYTHON_SOURCES} DESTINATION ${UAVMARL_PYTHON_INSTALL_DIR})
# The interpreter the tests (tests/python/) run the package with.
set_property(GLOBAL PROPERTY UAVMARL_PYTHON_INTERPRETER ${Python_EXECUTABLE})
message(STATUS "uavmarl: the Python module goes to ${UAVMARL_PYTHON_PACKAGE_DIR} "
               "(Python ${Python_VERSION}, ${Python_EXECUTABLE})")
