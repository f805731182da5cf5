# The preset converter (cgvk-convert) and the interface rewrite under it
# (ctest -L convert); every slang and GLSL file of the project's presets
# through glslang and the slang checker (convert-samples.sh).
add_executable(cgvk_convert_tests ${CMAKE_CURRENT_SOURCE_DIR}/convert_test.cpp)
target_include_directories(cgvk_convert_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(cgvk_convert_tests PRIVATE cgvk_convert cgvk_test_support cgvk_warnings GTest::gtest_main)
add_dependencies(cgvk_convert_tests cgvk-convert)
gtest_discover_tests(cgvk_convert_tests PROPERTIES LABELS convert DISCOVERY_TIMEOUT 60)

# The project's own presets through both formats and both checkers.
find_program(CGVK_GLSLANG_VALIDATOR glslangValidator)
if(TARGET cgvk-slang-check AND CGVK_GLSLANG_VALIDATOR)
  file(GLOB CGVK_SAMPLE_PRESETS ${PROJECT_SOURCE_DIR}/tests/preset/presets/*.cgp ${PROJECT_SOURCE_DIR}/tests/retroarch/presets/*.cgp
    ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.cgp)
  add_test(NAME convert_samples_check
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/convert-samples.sh $<TARGET_FILE:cgvk-convert> $<TARGET_FILE:cgvk-slang-check>
      ${CGVK_SAMPLE_PRESETS})
  set_tests_properties(convert_samples_check PROPERTIES LABELS convert TIMEOUT 300)
endif()
