find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary mirroring the source tree: faster to build and link on two cores
# than one executable per file.
file(GLOB_RECURSE UAVMARL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(uavmarl_tests ${UAVMARL_TEST_SOURCES})
target_link_libraries(uavmarl_tests PRIVATE uavmarl_cli GTest::gtest GTest::gtest_main)
# The tests reach into every folder (tests/support, cli/, plugins/...) from the repository root.
target_include_directories(uavmarl_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(uavmarl_tests PRIVATE
  UAVMARL_BINARY="$<TARGET_FILE:uavmarl>"
  UAVMARL_PLUGIN_DIR="${UAVMARL_PLUGIN_OUTPUT_DIR}"
  UAVMARL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  UAVMARL_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")
add_dependencies(uavmarl_tests uavmarl uavmarl_default_plugins)
# The Python module's batch and policy need no Python: built into the test binary, they are
# tested in C++ (tests/plugins/python/) whether or not the module is built.
target_sources(uavmarl_tests PRIVATE ${CMAKE_SOURCE_DIR}/plugins/python/batch_env.cpp
                                     ${CMAKE_SOURCE_DIR}/plugins/python/batch_policy.cpp)
# The template plug-in's loss (plugins/template/), tested here; the plug-in itself is built
# out of tree against an installed uavmarl (tests/plugins/out_of_tree_test.py).
target_sources(uavmarl_tests PRIVATE ${CMAKE_SOURCE_DIR}/plugins/template/spo_loss.cpp)
gtest_discover_tests(uavmarl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The programs the tests run besides uavmarl, found in Debian's system folders only (not
# /usr/local, not a user's PATH): their paths land in the cache, where the set-up check
# below maps each to the package that brings it, and the C++ tests run them through these
# paths alone (tests/support/programs.h). The Python tests run the same programs from PATH.
set(UAVMARL_TEST_PROGRAMS
  python3                                            # h5py, pandas, the results/ scripts
  osmium gzip bzip2                                  # OSM extracts in every format
  ffmpeg ffprobe                                     # episode videos
  chromium                                           # the serve page's browser test
  readelf                                            # the libraries the layers test reads
  dpkg-shlibdeps file dpkg-deb                       # the Debian package cpack makes
  munged slurmctld slurmd sbatch scontrol squeue scancel sinfo)  # the Slurm test
set(UAVMARL_TEST_PROGRAM_PATHS "")
foreach(program ${UAVMARL_TEST_PROGRAMS})
  string(TOUPPER "UAVMARL_TEST_PROGRAM_${program}" variable)
  find_program(${variable} ${program} PATHS /usr/bin /usr/sbin /bin /sbin NO_DEFAULT_PATH)
  set(path "${${variable}}")
  if(NOT path)
    message(STATUS "tests: ${program} not found; the tests that run it skip "
                   "(UAVMARL_REQUIRE_TOOLS=1 fails them)")
    set(path "")
  endif()
  list(APPEND UAVMARL_TEST_PROGRAM_PATHS "${program}=${path}")
endforeach()
string(JOIN "|" UAVMARL_TEST_PROGRAM_DEFINE ${UAVMARL_TEST_PROGRAM_PATHS})
target_compile_definitions(uavmarl_tests PRIVATE
  UAVMARL_TEST_PROGRAMS="${UAVMARL_TEST_PROGRAM_DEFINE}")

# Set-up: every header, library, CMake file, program and Python module the build, the
# tests and the documented commands used comes from a package scripts/setup.sh installs or
# a hard dependency of one (tests/setup/setup_packages_test.py). It reads what the build
# recorded, so it needs the build, not the other tests.
add_test(NAME setup_packages
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/setup/setup_packages_test.py
                 --build ${CMAKE_BINARY_DIR} --source ${CMAKE_SOURCE_DIR})
# The check of the check: without ocl-icd-opencl-dev in setup.sh's list (the package a new
# machine once lacked), it must fail and name oneDNN's OpenCL library.
add_test(NAME setup_packages_names_a_missing_package
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/setup/setup_packages_test.py
                 --build ${CMAKE_BINARY_DIR} --source ${CMAKE_SOURCE_DIR}
                 --without ocl-icd-opencl-dev)
set_tests_properties(setup_packages_names_a_missing_package PROPERTIES
  PASS_REGULAR_EXPRESSION "missing: [^\n]*libOpenCL[^\n]*from ocl-icd-opencl-dev")
# scripts/build.sh configures again after a configure that failed half-way.
add_test(NAME setup_build_script_reconfigures
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/setup/build_script_test.py
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(setup_packages setup_packages_names_a_missing_package
                     setup_build_script_reconfigures PROPERTIES TIMEOUT 300 LABELS setup)

# The core's layers (core/CMakeLists.txt): no include reaches up, the include trees stop one
# that would, the Python module links only what it uses, and README.md lists them as built.
add_test(NAME layers
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/setup/layers_test.py
                 --source ${CMAKE_SOURCE_DIR} --build ${CMAKE_BINARY_DIR}
                 --readelf "${UAVMARL_TEST_PROGRAM_READELF}")
set_tests_properties(layers PROPERTIES TIMEOUT 300 LABELS setup)

# The template plug-in (plugins/template/) built against an installed uavmarl from a copy
# outside the tree, trained, evaluated, put through the conformance suite, and refused when
# built for another plug-in API version.
add_test(NAME plugin_out_of_tree
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plugins/out_of_tree_test.py
                 --source ${CMAKE_SOURCE_DIR} --build ${CMAKE_BINARY_DIR}
                 --tests $<TARGET_FILE:uavmarl_tests>)
set_tests_properties(plugin_out_of_tree PROPERTIES TIMEOUT 600)

# Plug-ins the loader tests load: one good, three broken in different ways.
foreach(fixture extra_policy no_entry wrong_version duplicate_greedy)
  add_library(test_plugin_${fixture} MODULE plugins/fixtures/${fixture}.cc)
  target_link_libraries(test_plugin_${fixture} PRIVATE uavmarl_plugin_api)
  set_target_properties(test_plugin_${fixture} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins
    OUTPUT_NAME ${fixture} PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
  add_dependencies(uavmarl_tests test_plugin_${fixture})
endforeach()
# A plug-in algorithm that reuses the shared algorithm library.
add_library(test_plugin_reused_ppo MODULE plugins/fixtures/reused_ppo.cc)
target_link_libraries(test_plugin_reused_ppo PRIVATE uavmarl_algorithms uavmarl_plugin_api)
set_target_properties(test_plugin_reused_ppo PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins
  OUTPUT_NAME reused_ppo PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
add_dependencies(uavmarl_tests test_plugin_reused_ppo)

# The job-array script under a real one-node Slurm (tests/slurm/slurm_sweep_test.py): needs
# root and Debian's slurm-wlm and munge, else it reports SKIP (exit 77). Its two array tasks
# that run at once take both cores of a two-core machine, hence PROCESSORS.
add_test(NAME slurm_sweep_array
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_sweep_test.py
                 --uavmarl $<TARGET_FILE:uavmarl> --source ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_sweep_array PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 300 PROCESSORS 2 LABELS slurm)

# The Python module's tests (tests/python/test_*.py), one ctest test per file, run with the
# interpreter the module was built for on the package in <build>/python. Without the module
# (UAVMARL_PYTHON=OFF, or pybind11 missing) each one reports itself skipped.
file(GLOB UAVMARL_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
get_property(UAVMARL_PYTHON_INTERPRETER GLOBAL PROPERTY UAVMARL_PYTHON_INTERPRETER)
foreach(test_file ${UAVMARL_PYTHON_TESTS})
  get_filename_component(test_module ${test_file} NAME_WE)
  if(TARGET uavmarl_python)
    add_test(NAME python.${test_module}
             COMMAND ${UAVMARL_PYTHON_INTERPRETER} -m unittest -v ${test_module}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${test_module} PROPERTIES TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;UAVMARL_BINARY=$<TARGET_FILE:uavmarl>;UAVMARL_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
  else()
    add_test(NAME python.${test_module}
             COMMAND sh -c "echo 'skipped: the Python module was not built'; [ \"$UAVMARL_REQUIRE_TOOLS\" = 1 ] && exit 1; exit 77")
    set_tests_properties(python.${test_module} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endforeach()
# The operations page of `uavmarl serve` in Debian's headless chromium; skipped (77) only
# where chromium is absent. Screenshots go to <build>/serve_screenshots.
add_test(NAME serve_browser
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/core/serve/browser_test.py
          $<TARGET_FILE:uavmarl> ${CMAKE_BINARY_DIR}/serve_screenshots)
set_tests_properties(serve_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
