# cgvk_add_shaders: compile Cg programs to SPIR-V at build time with cgc.
#
#   cgvk_add_shaders(my_app
#     SOURCES shaders/keyframe.cg shaders/lit.cg
#     PROFILE spirvv ENTRY main
#     [OUTPUT_DIR dir]          # default: ${CMAKE_CURRENT_BINARY_DIR}/shaders
#     [OPTIONS -O2 -DFOO=1 ...])  # more cgc options
#
# Each SOURCE becomes OUTPUT_DIR/<name>.spv. cgc writes a gcc-style depfile
# (-MD -MF), so editing a file the program #includes rebuilds it. The
# outputs are attached to `target` (which must exist) through a custom target
# `<target>_shaders` it depends on; their paths are in the target property
# CGVK_SHADERS. cgc is the in-tree target when there is one, else the
# installed binary (CGVK_CGC_EXECUTABLE, set by find_package(cgvk)).
function(cgvk_add_shaders target)
  cmake_parse_arguments(ARG "" "PROFILE;ENTRY;OUTPUT_DIR" "SOURCES;OPTIONS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "cgvk_add_shaders(${target}): no SOURCES given")
  endif()
  if(NOT ARG_PROFILE)
    set(ARG_PROFILE spirvv)
  endif()
  if(NOT ARG_ENTRY)
    set(ARG_ENTRY main)
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders)
  endif()
  if(TARGET cgc)
    set(cgc $<TARGET_FILE:cgc>)
    set(cgc_dep cgc)
  elseif(CGVK_CGC_EXECUTABLE)
    set(cgc ${CGVK_CGC_EXECUTABLE})
    set(cgc_dep ${CGVK_CGC_EXECUTABLE})
  else()
    message(FATAL_ERROR "cgvk_add_shaders: no cgc (build it in this tree or find_package(cgvk))")
  endif()
  file(MAKE_DIRECTORY ${ARG_OUTPUT_DIR})
  set(outputs)
  foreach(src ${ARG_SOURCES})
    get_filename_component(abs ${src} ABSOLUTE)
    get_filename_component(name ${src} NAME_WE)
    set(out ${ARG_OUTPUT_DIR}/${name}.spv)
    add_custom_command(OUTPUT ${out}
      COMMAND ${cgc} -quiet -profile ${ARG_PROFILE} -entry ${ARG_ENTRY} ${ARG_OPTIONS}
              -MD -MF ${out}.d -MT ${out} -o ${out} ${abs}
      DEPENDS ${abs} ${cgc_dep}
      DEPFILE ${out}.d
      COMMENT "cgc ${ARG_PROFILE} ${name}.cg"
      VERBATIM)
    list(APPEND outputs ${out})
  endforeach()
  add_custom_target(${target}_shaders DEPENDS ${outputs})
  add_dependencies(${target} ${target}_shaders)
  set_property(TARGET ${target} APPEND PROPERTY CGVK_SHADERS ${outputs})
endfunction()
