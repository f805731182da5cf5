# check_package_shaders(consumer cgc): what tests/capi/package's two
# cgvk_add_shaders calls on keyframe_demo built in the build folder
# `consumer`, checked as a user of the package would see it:
#   - CGVK_SHADERS holds both calls' outputs, named for their languages:
#     shaders/tinted.spv (spirvv) and shaders/tinted.frag (glslf; cgc's own
#     suffixes, cmake/cgvkShaders.cmake);
#   - tinted.spv is a SPIR-V binary (the magic number of the SPIR-V
#     specification, section 3.1) that spirv-val accepts;
#   - tinted.frag is GLSL text: cgc's listing header, `#version 330` as
#     -po version=330 asked, accepted by glslangValidator as a fragment shader;
#   - ninja built both with `cgc`, the installed binary under the package's
#     prefix (not the build tree's, not one on PATH or in /usr/bin).
function(check_package_shaders consumer cgc)
  set(spv ${consumer}/shaders/tinted.spv)
  set(frag ${consumer}/shaders/tinted.frag)

  file(READ ${consumer}/cgvk_shaders.txt got)
  set(want "cgc=${cgc}\nshaders=${spv};${frag}\n")
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "find_package(cgvk) and cgvk_add_shaders gave\n${got}expected\n${want}")
  endif()

  foreach(out ${spv} ${frag})
    if(NOT EXISTS ${out})
      file(GLOB made ${consumer}/shaders/*)
      message(FATAL_ERROR "cgvk_add_shaders wrote no ${out}; the folder holds: ${made}")
    endif()
    # The command ninja ran for the file: the installed cgc, by its full path.
    file(RELATIVE_PATH rel ${consumer} ${out})
    execute_process(COMMAND ninja -C ${consumer} -t commands -s ${rel} OUTPUT_VARIABLE command
                    RESULT_VARIABLE status OUTPUT_STRIP_TRAILING_WHITESPACE)
    string(REGEX REPLACE "^cd [^&]* && " "" program "${command}")  # ninja's custom commands start in the folder
    string(FIND "${program}" "${cgc} " at)
    if(NOT status EQUAL 0 OR NOT at EQUAL 0)
      message(FATAL_ERROR "${rel} was not built by the installed ${cgc}:\n${command}")
    endif()
  endforeach()

  # SPIR-V: the magic number 0x07230203 as the first word, little-endian as
  # cgc writes it, and a module spirv-val accepts.
  file(READ ${spv} magic LIMIT 4 HEX)
  if(NOT magic STREQUAL "03022307")
    message(FATAL_ERROR "${spv} does not start with SPIR-V's magic number: ${magic}")
  endif()
  run(spirv-val ${spv})

  # GLSL: text with cgc's header, the version asked for, and a fragment
  # shader glslangValidator compiles (the .frag names the stage for it).
  file(READ ${frag} text)
  foreach(line "// cgc version " "//profile glslf" "#version 330")
    string(FIND "${text}" "${line}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${frag} lacks '${line}':\n${text}")
    endif()
  endforeach()
  run(glslangValidator ${frag})
endfunction()
