# cgvk_add_shaders: compile Cg programs at build time with cgc.
#
#   cgvk_add_shaders(my_app
#     SOURCES shaders/keyframe.cg shaders/lit.cg
#     PROFILE spirvv ENTRY main
#     [OUTPUT_DIR dir]          # default: ${CMAKE_CURRENT_BINARY_DIR}/shaders (a relative dir is under it)
#     [OPTIONS -O2 -DFOO=1 ...])  # more cgc options
#
# Each SOURCE becomes OUTPUT_DIR/<name><extension>, the extension named by
# the profile's language (cgvk_shader_extension below): .spv for spirvv and
# spirvf (and spirvg, spirvtc, spirvte), .vert, .frag, .geom, .tesc and .tese for glslv, glslf, glslg,
# glsltc and glslte, .hlsl and .metal for the HLSL
# and Metal profiles. cgc writes a gcc-style depfile (-MD -MF), so editing a
# file the program #includes rebuilds it.
#
# A target may take any number of calls (a vertex and a fragment profile,
# SPIR-V and a text profile, ...). Each call's outputs are built by a custom
# target `<target>_shaders_<n>` (n counting the calls from 1), all of them
# gathered under `<target>_shaders`, which `target` (which must exist)
# depends on; the paths of every call's outputs accumulate in the target
# property CGVK_SHADERS. Two calls may not write one file: compiling one
# source for two stages of one language needs an OUTPUT_DIR for one of them.
#
# cgc is the in-tree target when there is one, else the installed binary
# (CGVK_CGC_EXECUTABLE, set by find_package(cgvk)).

# cgvk_shader_extension(profile out_var): the extension of `profile`'s
# output, or "" for a profile the rule does not know. A profile's name is
# its language followed by its stage's letter (spirvv, glslf, mslv: v for
# vertex, f for fragment, g for geometry, tc and te for tessellation control
# and evaluation), so the rule needs only the languages below, not
# cgc's list of profiles; tests/shaders checks it against every profile
# `cgc -help` lists.
function(cgvk_shader_extension profile out_var)
  # The extension of each language's output, for vertex, fragment and
  # geometry programs: SPIR-V as spirv-as writes it; GLSL as glslangValidator reads
  # the stage from it; HLSL and Metal by their languages' own extensions.
  # They are the suffixes cgc gives an output it names itself (the target
  # of -M without -o), so both tools agree. (In the function, not beside
  # it: the function is global, a variable only of find_package's folder.)
  set(languages
    # language  vertex  fragment  geometry  tess control  tess evaluation
    "spirv      .spv    .spv      .spv      .spv          .spv"
    "glsl       .vert   .frag     .geom     .tesc         .tese"
    "hlsl       .hlsl   .hlsl     .hlsl     .hlsl         .hlsl"
    "msl        .metal  .metal    .metal    .metal        .metal")
  set(extension "")
  # (Two tests, one after the other: a failed MATCHES clears CMAKE_MATCH_n.)
  set(matched FALSE)
  if(profile MATCHES "^([a-z]+)(tc|te)$")
    set(matched TRUE)
  elseif(profile MATCHES "^([a-z]+)([vfg])$")
    set(matched TRUE)
  endif()
  if(matched)
    set(language ${CMAKE_MATCH_1})
    set(column 1)
    if(CMAKE_MATCH_2 STREQUAL "f")
      set(column 2)
    elseif(CMAKE_MATCH_2 STREQUAL "g")
      set(column 3)
    elseif(CMAKE_MATCH_2 STREQUAL "tc")
      set(column 4)
    elseif(CMAKE_MATCH_2 STREQUAL "te")
      set(column 5)
    endif()
    foreach(row IN LISTS languages)
      string(REGEX REPLACE " +" ";" fields "${row}")
      list(GET fields 0 name)
      if(name STREQUAL language)
        list(GET fields ${column} extension)
      endif()
    endforeach()
  endif()
  set(${out_var} "${extension}" PARENT_SCOPE)
endfunction()

function(cgvk_add_shaders target)
  cmake_parse_arguments(ARG "" "PROFILE;ENTRY;OUTPUT_DIR" "SOURCES;OPTIONS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "cgvk_add_shaders(${target}): no SOURCES given")
  endif()
  if(NOT TARGET ${target})
    message(FATAL_ERROR "cgvk_add_shaders(${target}): there is no target ${target}")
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
  get_filename_component(ARG_OUTPUT_DIR ${ARG_OUTPUT_DIR} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_BINARY_DIR})
  cgvk_shader_extension(${ARG_PROFILE} extension)
  if(NOT extension)
    message(FATAL_ERROR "cgvk_add_shaders(${target}): no output extension for profile '${ARG_PROFILE}' "
                        "(a profile is one of cgvk_shader_extension's languages and v or f)")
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

  # One output file, one call: CMake would otherwise attach a second rule
  # to the file, or fail, far from the call that caused it.
  get_property(written GLOBAL PROPERTY CGVK_SHADER_OUTPUTS)
  file(MAKE_DIRECTORY ${ARG_OUTPUT_DIR})
  set(outputs)
  foreach(src ${ARG_SOURCES})
    get_filename_component(abs ${src} ABSOLUTE)
    get_filename_component(name ${src} NAME_WE)
    set(out ${ARG_OUTPUT_DIR}/${name}${extension})
    if(out IN_LIST written OR out IN_LIST outputs)
      message(FATAL_ERROR "cgvk_add_shaders(${target}): ${out} is written by an earlier call or source; "
                          "give this call an OUTPUT_DIR of its own")
    endif()
    add_custom_command(OUTPUT ${out}
      COMMAND ${cgc} -quiet -profile ${ARG_PROFILE} -entry ${ARG_ENTRY} ${ARG_OPTIONS}
              -MD -MF ${out}.d -MT ${out} -o ${out} ${abs}
      DEPENDS ${abs} ${cgc_dep}
      DEPFILE ${out}.d
      COMMENT "cgc ${ARG_PROFILE} ${name}.cg"
      VERBATIM)
    list(APPEND outputs ${out})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY CGVK_SHADER_OUTPUTS ${outputs})

  # A custom target's DEPENDS cannot grow after it is made, so each call
  # has its own, gathered under <target>_shaders.
  get_property(calls TARGET ${target} PROPERTY CGVK_SHADER_CALLS)
  if(NOT calls)
    set(calls 0)
    add_custom_target(${target}_shaders)
    add_dependencies(${target} ${target}_shaders)
  endif()
  math(EXPR calls "${calls} + 1")
  set_property(TARGET ${target} PROPERTY CGVK_SHADER_CALLS ${calls})
  add_custom_target(${target}_shaders_${calls} DEPENDS ${outputs})
  add_dependencies(${target}_shaders ${target}_shaders_${calls})
  set_property(TARGET ${target} APPEND PROPERTY CGVK_SHADERS ${outputs})
endfunction()
