# cgGL's tests (ctest -L cggl): C programs written against NVIDIA's cgGL
# API, each in a headless EGL context on Mesa (gl_context.c); a test that
# cannot have one is skipped, saying why. The key-frame model's pictures
# are compared with cgVK's of the same draw.
if(NOT TARGET cgvk_cggl)
  return()
endif()
set(CGVK_ASSIMP_MODELS /usr/share/assimp/models/MD2)

function(cgvk_cggl_test name)
  add_executable(cgvk_cggl_${name} ${ARGN} gl_context.c)
  set_target_properties(cgvk_cggl_${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
    LINKER_LANGUAGE CXX)
  target_compile_options(cgvk_cggl_${name} PRIVATE -Wall -Wextra -Wpedantic)
  target_include_directories(cgvk_cggl_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(cgvk_cggl_${name} PRIVATE cgvk_cggl m)
endfunction()

cgvk_cggl_test(keyframe keyframe_test.c model.c)
add_test(NAME cggl.keyframe COMMAND cgvk_cggl_keyframe ${PROJECT_SOURCE_DIR}/samples/keyframe
  ${CGVK_ASSIMP_MODELS}/faerie.md2 ${CGVK_ASSIMP_MODELS}/faerie2.bmp)
set_tests_properties(cggl.keyframe PROPERTIES LABELS "cggl;runtime" ENVIRONMENT "${CGVK_TEST_ENV}"
  SKIP_RETURN_CODE 77)

cgvk_cggl_test(api api_test.c)
add_test(NAME cggl.api COMMAND cgvk_cggl_api)
set_tests_properties(cggl.api PROPERTIES LABELS "cggl;runtime" ENVIRONMENT "${CGVK_TEST_ENV}" SKIP_RETURN_CODE 77)
