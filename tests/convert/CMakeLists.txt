# The preset converter (cgvk-convert) and the interface rewrite under it
# (ctest -L convert); every slang and GLSL file of the project's presets
# through glslang and the slang checker (convert-samples.sh).
add_executable(cgvk_convert_tests ${CMAKE_CURRENT_SOURCE_DIR}/convert_test.cpp)
target_include_directories(cgvk_convert_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(cgvk_convert_tests PRIVATE cgvk_convert cgvk_test_support cgvk_warnings GTest::gtest_main)
add_dependencies(cgvk_convert_tests cgvk-convert)
gtest_discover_tests(cgvk_convert_tests PROPERTIES LABELS convert DISCOVERY_TIMEOUT 60)
