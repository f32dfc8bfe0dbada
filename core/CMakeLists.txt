# The core, as libraries by layer (README.md, "Layout"). Each layer is a shared library that
# links only the layers below it, and sees only their headers: its include path is a tree of
# links under <build>/layers/<layer>/ to its own folders and, through its dependencies, to
# theirs. An #include of a higher layer's header therefore fails to compile ("No such file"),
# and a call into a layer not linked fails to link (-Wl,--no-undefined), instead of the
# layering being held by convention alone.
#
# Shared, so that plug-ins loaded with dlopen see one registry and one copy of every type.

# uavmarl_add_layer(NAME PATHS path... [LAYERS lower...] [PUBLIC libs...] [PRIVATE libs...]
#                   [SOURCES extra...]): the library uavmarl_NAME from the .cpp files under
# PATHS (folders or single files, relative to the repository), whose headers are visible to
# it and to what links it, and to nothing else.
function(uavmarl_add_layer name)
  cmake_parse_arguments(LAYER "" "" "PATHS;LAYERS;PUBLIC;PRIVATE;SOURCES" ${ARGN})
  set(tree ${UAVMARL_LAYER_TREES}/${name})
  set(sources ${LAYER_SOURCES})
  foreach(path ${LAYER_PATHS})
    uavmarl_expose(${name} ${path})
    if(IS_DIRECTORY ${CMAKE_SOURCE_DIR}/${path})
      file(GLOB_RECURSE found CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${path}/*.cpp)
      list(APPEND sources ${found})
    elseif(path MATCHES "\\.cpp$")
      list(APPEND sources ${CMAKE_SOURCE_DIR}/${path})
    endif()
  endforeach()
  set(target uavmarl_${name})
  add_library(${target} SHARED ${sources})
  # Installed, every layer's headers sit under include/uavmarl (README.md, "Installing").
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${tree}>
                                              $<INSTALL_INTERFACE:include/uavmarl>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} INSTALL_RPATH "$ORIGIN")
  list(TRANSFORM LAYER_LAYERS PREPEND uavmarl_)
  target_link_libraries(${target} PUBLIC ${LAYER_LAYERS} ${LAYER_PUBLIC} PRIVATE ${LAYER_PRIVATE})
  target_link_options(${target} PRIVATE -Wl,--no-undefined)
  set_property(GLOBAL APPEND PROPERTY UAVMARL_LAYERS ${target})
endfunction()

# Lowest first; each line names the layers it builds on.
uavmarl_add_layer(base PATHS core/random core/exec core/error.h core/version.h core/embedded.h
  SOURCES ${UAVMARL_GENERATED_DIR}/version.cpp
  PUBLIC TBB::tbb Boost::headers Threads::Threads)
uavmarl_add_layer(config PATHS core/config LAYERS base
  SOURCES ${UAVMARL_GENERATED_DIR}/embedded_paper_table.cpp
          ${UAVMARL_GENERATED_DIR}/embedded_rllib_defaults.cpp)
# HDF5 is public: core/io headers expose hid_t.
uavmarl_add_layer(io PATHS core/io LAYERS base PUBLIC ${HDF5_C_LIBRARIES})
target_include_directories(uavmarl_io PUBLIC ${HDF5_C_INCLUDE_DIRS})
uavmarl_add_layer(env PATHS core/env core/policy.h LAYERS config base
  SOURCES ${UAVMARL_GENERATED_DIR}/embedded_brussels.cpp)
# Debian's oneDNN threads with OpenMP; core/nn calls omp_set_num_threads to keep it on the
# calling thread, so it links libgomp itself (no -fopenmp: our code has no OpenMP regions).
uavmarl_add_layer(nn PATHS core/nn LAYERS config base
  PUBLIC Eigen3::Eigen PRIVATE DNNL::dnnl ${OpenMP_CXX_LIBRARIES})
uavmarl_add_layer(eval PATHS core/eval LAYERS env)
uavmarl_add_layer(results PATHS core/results core/checkpoint LAYERS eval nn io env)
uavmarl_add_layer(train PATHS core/train core/algorithm.h core/registry.h core/registry.cpp
  LAYERS results)
uavmarl_add_layer(osm PATHS core/osm LAYERS env io
  PRIVATE EXPAT::EXPAT ZLIB::ZLIB BZip2::BZip2 ${LZ4_LIBRARY})
target_include_directories(uavmarl_osm SYSTEM PRIVATE ${OSMIUM_INCLUDE_DIR} ${PROTOZERO_INCLUDE_DIR})
target_compile_definitions(uavmarl_osm PRIVATE OSMIUM_WITH_LZ4)
# The operations page of `uavmarl serve` is compiled in: no file is read at run time.
uavmarl_add_layer(serve PATHS core/serve LAYERS train PUBLIC nlohmann_json::nlohmann_json
  SOURCES ${UAVMARL_GENERATED_DIR}/embedded_serve_html.cpp
          ${UAVMARL_GENERATED_DIR}/embedded_serve_js.cpp
          ${UAVMARL_GENERATED_DIR}/embedded_serve_css.cpp)
uavmarl_add_layer(run PATHS core/run LAYERS train)
uavmarl_add_layer(sweep PATHS core/sweep LAYERS run)
uavmarl_add_layer(bench PATHS core/bench LAYERS serve osm train PUBLIC nlohmann_json::nlohmann_json)

# Every layer, for what sits on top of them all (the command line, the tests).
add_library(uavmarl_core INTERFACE)
get_property(layers GLOBAL PROPERTY UAVMARL_LAYERS)
target_link_libraries(uavmarl_core INTERFACE ${layers})
set_target_properties(uavmarl_core PROPERTIES EXPORT_NAME core)
