cmake_minimum_required(VERSION 3.22)
project(uavmarl VERSION 0.1.0 LANGUAGES C CXX)

# Release with -O3 -march=native unless told otherwise: the simulator and the
# networks are the product's speed, and the machines that run it build it.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(UAVMARL_NATIVE "Compile for the building machine's CPU (-march=native)" ON)
option(UAVMARL_TESTS "Build the GoogleTest suite" ON)
option(UAVMARL_PYTHON "Build the Python module (plugins/python/) when pybind11 is found" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(UAVMARL_NATIVE)
  add_compile_options(-march=native)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# Our shared libraries never rely on a symbol being interposed, so calls inside them may
# bind locally and inline: bench env measured +3.6% (6.24 M against 6.02 M agent-steps/s at
# N = 8, one thread, median of 3 alternating runs; experiments/speed/env-phases.md).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-semantic-interposition)
endif()
# GCC 12 at -O3 reports std::string concatenation as overlapping memcpy (-Wrestrict), a
# known false positive of that release (GCC bug 105651); silenced there alone.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# oneDNN runs the bf16 matrix products on AMX (core/nn/gemm_bf16.cpp, nn.precision).
find_package(dnnl 2.6 CONFIG QUIET)
if(NOT dnnl_FOUND)
  message(FATAL_ERROR "oneDNN (2.6 or later) not found: install Debian's libdnnl-dev "
                      "(scripts/setup.sh does) or set dnnl_DIR to its lib/cmake/dnnl folder")
endif()
# Debian's oneDNN threads with OpenMP; core/nn calls omp_set_num_threads to keep it on the
# calling thread, so it links libgomp itself (no -fopenmp: our code has no OpenMP regions).
find_package(OpenMP REQUIRED COMPONENTS CXX)
# OpenStreetMap extracts (core/osm/): libosmium and protozero are header-only (Debian's
# libosmium2-dev, libprotozero-dev); XML needs expat, PBF zlib (and lz4 for blocks that
# osmium-tool wrote with lz4), .osm.gz zlib, .osm.bz2 bzip2. All are libosmium2-dev's
# dependencies.
find_path(OSMIUM_INCLUDE_DIR osmium/version.hpp)
find_path(PROTOZERO_INCLUDE_DIR protozero/version.hpp)
if(NOT OSMIUM_INCLUDE_DIR OR NOT PROTOZERO_INCLUDE_DIR)
  message(FATAL_ERROR "libosmium or protozero not found: install Debian's libosmium2-dev "
                      "(scripts/setup.sh does)")
endif()
find_package(EXPAT REQUIRED)
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
find_path(LZ4_INCLUDE_DIR lz4.h)
find_library(LZ4_LIBRARY lz4)
if(NOT LZ4_INCLUDE_DIR OR NOT LZ4_LIBRARY)
  message(FATAL_ERROR "lz4 not found: install Debian's liblz4-dev (libosmium2-dev pulls it in)")
endif()

# Everything a user needs at run time is compiled in (scenario, presets), so the
# binary never reads the source tree.
set(UAVMARL_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
# embed_text_file(SOURCE SYMBOL OUTPUT): compiles a text file into the library
# as `extern const char* const uavmarl::embedded::SYMBOL`, so the product never
# reads the source tree at run time. Re-runs when the file changes.
function(embed_text_file source symbol output)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
  file(READ ${source} content)
  set(delimiter "uavmarl_embed")
  file(WRITE ${UAVMARL_GENERATED_DIR}/${output}
    "// Generated from ${source}; do not edit.\n"
    "namespace uavmarl::embedded {\n"
    "extern const char* const ${symbol};\n"
    "const char* const ${symbol} = R\"${delimiter}(${content})${delimiter}\";\n"
    "}  // namespace uavmarl::embedded\n")
endfunction()
embed_text_file(${CMAKE_SOURCE_DIR}/experiments/scenarios/brussels_facilities.csv
                kBrusselsFacilitiesCsv embedded_brussels.cpp)
embed_text_file(${CMAKE_SOURCE_DIR}/experiments/presets/paper-table.ini
                kPaperTablePresetIni embedded_paper_table.cpp)
embed_text_file(${CMAKE_SOURCE_DIR}/experiments/presets/rllib-defaults.ini
                kRllibDefaultsPresetIni embedded_rllib_defaults.cpp)
# The operations page of `uavmarl serve`: no file is read at run time, nothing fetched.
embed_text_file(${CMAKE_SOURCE_DIR}/core/serve/page/index.html kServePageHtml embedded_serve_html.cpp)
embed_text_file(${CMAKE_SOURCE_DIR}/core/serve/page/app.js kServePageJs embedded_serve_js.cpp)
embed_text_file(${CMAKE_SOURCE_DIR}/core/serve/page/style.css kServePageCss embedded_serve_css.cpp)

execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE UAVMARL_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT UAVMARL_GIT_COMMIT)
  set(UAVMARL_GIT_COMMIT "unknown")
endif()
configure_file(core/version.cpp.in ${UAVMARL_GENERATED_DIR}/version.cpp @ONLY)

# Include trees: each library's include path is a folder of links to the source folders it
# may see (core/CMakeLists.txt says why). uavmarl_expose(TREE PATH) links the repository's
# PATH (a folder or a file) into <build>/layers/TREE/PATH.
set(UAVMARL_LAYER_TREES ${CMAKE_BINARY_DIR}/layers)
function(uavmarl_expose tree path)
  get_filename_component(parent ${UAVMARL_LAYER_TREES}/${tree}/${path} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${path} ${UAVMARL_LAYER_TREES}/${tree}/${path} SYMBOLIC)
endfunction()

# core: the simulator, networks, pools, HDF5 I/O, configuration and registry, as one
# library per layer (core/CMakeLists.txt).
add_subdirectory(core)

# algorithms: the built-in learning algorithms, registered by the executable.
file(GLOB_RECURSE UAVMARL_ALGO_SOURCES CONFIGURE_DEPENDS algorithms/*.cpp)
if(UAVMARL_ALGO_SOURCES)
  # Shared, like core, so that a plug-in algorithm reuses algorithms/common and the
  # built-in learners (tests/plugins/fixtures/reused_ppo.cc) instead of copying them.
  add_library(uavmarl_algorithms SHARED ${UAVMARL_ALGO_SOURCES})
  # Like a layer (core/CMakeLists.txt): it sees its own headers and the layers it builds on.
  uavmarl_expose(algorithms algorithms)
  target_include_directories(uavmarl_algorithms PUBLIC
                             $<BUILD_INTERFACE:${UAVMARL_LAYER_TREES}/algorithms>
                             $<INSTALL_INTERFACE:include/uavmarl>)
  set_target_properties(uavmarl_algorithms PROPERTIES EXPORT_NAME algorithms INSTALL_RPATH "$ORIGIN")
  target_link_libraries(uavmarl_algorithms PUBLIC uavmarl_train)
  target_link_options(uavmarl_algorithms PRIVATE -Wl,--no-undefined)
else()
  add_library(uavmarl_algorithms INTERFACE)
  target_link_libraries(uavmarl_algorithms INTERFACE uavmarl_train)
  set_target_properties(uavmarl_algorithms PROPERTIES EXPORT_NAME algorithms)
endif()

# Plug-ins are shared libraries in <build>/plugins, next to the executable.
set(UAVMARL_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
add_subdirectory(plugins)

file(GLOB UAVMARL_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
list(REMOVE_ITEM UAVMARL_CLI_SOURCES ${CMAKE_SOURCE_DIR}/cli/main.cpp)
add_library(uavmarl_cli STATIC ${UAVMARL_CLI_SOURCES})
target_link_libraries(uavmarl_cli PUBLIC uavmarl_algorithms uavmarl_plugin_loader uavmarl_core
                      Boost::program_options)
uavmarl_expose(cli cli)
target_include_directories(uavmarl_cli PUBLIC ${UAVMARL_LAYER_TREES}/cli)
add_executable(uavmarl cli/main.cpp)
target_link_libraries(uavmarl PRIVATE uavmarl_cli)
set_target_properties(uavmarl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                                         INSTALL_RPATH "$ORIGIN/../lib")
add_dependencies(uavmarl uavmarl_default_plugins)

# Installing (README.md, "Installing"): the executable, the layers' libraries, the default
# plug-ins, the headers a plug-in needs, a CMake package and the Python package
# (plugins/install.cmake), and a Debian package from them (cpack -G DEB).
include(plugins/install.cmake)

if(UAVMARL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
