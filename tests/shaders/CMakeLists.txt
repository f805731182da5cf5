# cgvk_add_shaders (cmake/cgvkShaders.cmake): a project of its own built in a
# temporary folder compiles a shader at build time, and editing the header
# it includes rebuilds it (the depfile works).
add_test(NAME cgvk_add_shaders
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DCGC=$<TARGET_FILE:cgc>
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/project -P ${CMAKE_CURRENT_SOURCE_DIR}/shaders_test.cmake)
set_tests_properties(cgvk_add_shaders PROPERTIES LABELS cgc TIMEOUT 300)
