# cgvk_add_shaders (cmake/cgvkShaders.cmake): a project of its own built in a
# temporary folder compiles shaders at build time with two calls on one
# target, and editing the header they include rebuilds them (the depfile
# works). The installed package's use of it is tests/capi/package_test.cmake.
add_test(NAME cgvk_add_shaders
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DCGC=$<TARGET_FILE:cgc>
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/project -P ${CMAKE_CURRENT_SOURCE_DIR}/shaders_test.cmake)
set_tests_properties(cgvk_add_shaders PROPERTIES LABELS cgc TIMEOUT 300)

# Its rule for output extensions against every profile cgc lists.
add_test(NAME cgvk_add_shaders.extensions
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DCGC=$<TARGET_FILE:cgc>
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/extensions -P ${CMAKE_CURRENT_SOURCE_DIR}/extensions_test.cmake)
set_tests_properties(cgvk_add_shaders.extensions PROPERTIES LABELS cgc TIMEOUT 60)
