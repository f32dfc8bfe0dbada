find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary mirroring the source tree: faster to build and link on two cores
# than one executable per file.
file(GLOB_RECURSE UAVMARL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(uavmarl_tests ${UAVMARL_TEST_SOURCES})
target_link_libraries(uavmarl_tests PRIVATE uavmarl_cli GTest::gtest GTest::gtest_main)
target_compile_definitions(uavmarl_tests PRIVATE
  UAVMARL_BINARY="$<TARGET_FILE:uavmarl>"
  UAVMARL_PLUGIN_DIR="${UAVMARL_PLUGIN_OUTPUT_DIR}"
  UAVMARL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  UAVMARL_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")
add_dependencies(uavmarl_tests uavmarl uavmarl_default_plugins)
gtest_discover_tests(uavmarl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Plug-ins the loader tests load: one good, three broken in different ways.
foreach(fixture extra_policy no_entry wrong_version duplicate_greedy)
  add_library(test_plugin_${fixture} MODULE plugins/fixtures/${fixture}.cc)
  target_link_libraries(test_plugin_${fixture} PRIVATE uavmarl_core)
  set_target_properties(test_plugin_${fixture} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins
    OUTPUT_NAME ${fixture} PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
  add_dependencies(uavmarl_tests test_plugin_${fixture})
endforeach()

# The operations page of `uavmarl serve` in Debian's headless chromium; skipped (77) only
# where chromium is absent. Screenshots go to <build>/serve_screenshots.
add_test(NAME serve_browser
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/core/serve/browser_test.py
          $<TARGET_FILE:uavmarl> ${CMAKE_BINARY_DIR}/serve_screenshots)
set_tests_properties(serve_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
