# An algorithm plug-in built outside uavmarl's tree, against an installed uavmarl only
# (README.md beside this file walks through it). Copy this folder anywhere, then:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/uavmarl/is/installed
#   cmake --build build
#   uavmarl train --plugin build/libuavmarl_spo.so --algo spo
cmake_minimum_required(VERSION 3.22)
project(uavmarl_spo LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The installed package: imported targets (uavmarl::algorithms, the built-in learners) and
# uavmarl_add_plugin, which builds lib<NAME>.so exporting only the entry point.
find_package(uavmarl 0.1 REQUIRED)
message(STATUS "building against uavmarl ${uavmarl_VERSION}, plug-in API "
               "${UAVMARL_PLUGIN_API_VERSION}")

uavmarl_add_plugin(uavmarl_spo SOURCES spo_plugin.cpp spo_loss.cpp LINK uavmarl::algorithms)
