# Layering as a build fact (cmake/Layers.cmake): a file of a layer that
# includes a header the layer may not see fails to compile. Each case compiles
# one probe with a layer's own include flags, as the layer's sources are
# compiled, and expects success or the compiler's "No such file" for the
# forbidden header (tests/layering/probe.cmake).
function(cgvk_layering_case name layer header expect)
  set(dirs "$<TARGET_PROPERTY:cgvk_layer_${layer},INCLUDE_DIRECTORIES>")
  add_test(NAME layering.${name}
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DINCLUDES=${dirs}" -DHEADER=${header}
            -DEXPECT=${expect} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/probe.cmake)
  set_tests_properties(layering.${name} PROPERTIES LABELS layering TIMEOUT 120)
endfunction()

# What a layer may include compiles...
cgvk_layering_case(syntax_sees_its_dependencies syntax lex/token.h compiles)
cgvk_layering_case(sema_sees_syntax sema syntax/ast.h compiles)
cgvk_layering_case(lower_sees_sema lower sema/sema.h compiles)
cgvk_layering_case(render_sees_program render program/varyings.h compiles)
# ...and an include that runs backwards, across, or into a private header fails.
cgvk_layering_case(syntax_cannot_reach_back_into_sema syntax sema/types.h fails)
cgvk_layering_case(lex_cannot_reach_the_parser lex syntax/parser.h fails)
cgvk_layering_case(sema_cannot_reach_lowering sema lower/lower.h fails)
cgvk_layering_case(spirv_tools_cannot_reach_the_front_end spirv_tools sema/sema.h fails)
cgvk_layering_case(lower_cannot_reach_sema_internals lower sema/sema_impl.h fails)
cgvk_layering_case(program_cannot_reach_render program render/pipeline.h fails)
cgvk_layering_case(render_cannot_reach_the_c_api render capi/state.h fails)
cgvk_layering_case(preset_cannot_reach_the_device preset vulkan/device.h fails)

# docs/architecture.md's layer table and the build agree.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering.doc_agrees COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc_agrees.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layering.doc_agrees PROPERTIES LABELS layering)
