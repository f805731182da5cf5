# Layering as a build fact: one object library per phase (compiler) or part
# (runtime), which sees only its own folder and the public headers of the
# layers it depends on.
#
#   cgvk_layer(NAME FOLDER dir [SOURCES f...] [DEPS layer...] [PUBLIC h...]
#              [INCLUDES dir...] [LINK target...])
#
# NAME      the layer; its target is cgvk_layer_<NAME>.
# FOLDER    the source folder; its *.cpp are the layer's sources (unless
#           SOURCES names them), and `#include "<folder>/x.h"` reaches any
#           header of it from inside the layer.
# DEPS      the layers it may use (transitively: a dependency's dependencies
#           are visible too, since public headers include theirs).
# PUBLIC    the headers of FOLDER other layers may include; the rest are the
#           layer's own.
# INCLUDES  more include folders for every file of the layer (the grammar's
#           tables, public API headers).
# LINK      external targets (packages) the layer's code uses.
#
# Each layer compiles against a view: a folder under the build tree with a
# link to its own folder and, for each dependency, a folder of links to that
# dependency's public headers alone. An include that runs backwards or
# across (syntax/ reaching into sema/) names a file the view does not have,
# and the build fails; tests/layering shows it (ctest -L layering).
function(cgvk_layer name)
  cmake_parse_arguments(ARG "" "FOLDER" "SOURCES;DEPS;PUBLIC;INCLUDES;LINK" ${ARGN})
  get_filename_component(folder ${ARG_FOLDER} ABSOLUTE)
  get_filename_component(prefix ${folder} NAME)
  if(ARG_SOURCES)
    set(sources ${ARG_SOURCES})
  else()
    file(GLOB sources CONFIGURE_DEPENDS ${folder}/*.cpp)
    list(FILTER sources EXCLUDE REGEX "(/main|_test)\\.cpp$")  # a tool's main.cpp is its executable's
  endif()

  # The dependencies' closure, in a global property per layer.
  set(closure)
  foreach(dep ${ARG_DEPS})
    get_property(defined GLOBAL PROPERTY CGVK_LAYER_FOLDER_${dep} SET)
    if(NOT defined)
      message(FATAL_ERROR "cgvk_layer(${name}): layer '${dep}' is not defined yet; define layers in dependency order")
    endif()
    get_property(dep_closure GLOBAL PROPERTY CGVK_LAYER_CLOSURE_${dep})
    list(APPEND closure ${dep} ${dep_closure})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  set_property(GLOBAL PROPERTY CGVK_LAYER_CLOSURE_${name} ${closure})
  set_property(GLOBAL PROPERTY CGVK_LAYER_FOLDER_${name} ${folder})
  set_property(GLOBAL PROPERTY CGVK_LAYER_PUBLIC_${name} ${ARG_PUBLIC})

  # The view, made anew at each configure.
  set(view ${CMAKE_BINARY_DIR}/layers/${name})
  file(REMOVE_RECURSE ${view})
  file(MAKE_DIRECTORY ${view})
  file(CREATE_LINK ${folder} ${view}/${prefix} SYMBOLIC)
  foreach(dep ${closure})
    get_property(dep_folder GLOBAL PROPERTY CGVK_LAYER_FOLDER_${dep})
    get_property(dep_public GLOBAL PROPERTY CGVK_LAYER_PUBLIC_${dep})
    get_filename_component(dep_prefix ${dep_folder} NAME)
    file(MAKE_DIRECTORY ${view}/${dep_prefix})
    foreach(h ${dep_public})
      if(NOT EXISTS ${dep_folder}/${h})
        message(FATAL_ERROR "cgvk_layer(${dep}): public header ${h} is not in ${dep_folder}")
      endif()
      file(CREATE_LINK ${dep_folder}/${h} ${view}/${dep_prefix}/${h} SYMBOLIC)
    endforeach()
  endforeach()

  set_property(GLOBAL PROPERTY CGVK_LAYER_INCLUDES_${name} ${view} ${ARG_INCLUDES})
  if(NOT sources)  # a tool that is its main.cpp alone
    return()
  endif()
  add_library(cgvk_layer_${name} OBJECT ${sources})
  target_include_directories(cgvk_layer_${name} PRIVATE ${view} ${ARG_INCLUDES})
  target_link_libraries(cgvk_layer_${name} PRIVATE cgvk_warnings ${ARG_LINK})
endfunction()

# An executable of a tool layer: its FOLDER's main.cpp and the layer's objects.
function(cgvk_tool exe layer)
  get_property(folder GLOBAL PROPERTY CGVK_LAYER_FOLDER_${layer})
  get_property(includes GLOBAL PROPERTY CGVK_LAYER_INCLUDES_${layer})
  add_executable(${exe} ${folder}/main.cpp)
  if(TARGET cgvk_layer_${layer})
    target_sources(${exe} PRIVATE $<TARGET_OBJECTS:cgvk_layer_${layer}>)
  endif()
  target_include_directories(${exe} PRIVATE ${includes})
  target_link_libraries(${exe} PRIVATE cgvk_warnings ${ARGN})
endfunction()

# The object files of layers, for the static library that ships them.
function(cgvk_layer_objects out)
  set(objects)
  foreach(layer ${ARGN})
    list(APPEND objects $<TARGET_OBJECTS:cgvk_layer_${layer}>)
  endforeach()
  set(${out} ${objects} PARENT_SCOPE)
endfunction()
