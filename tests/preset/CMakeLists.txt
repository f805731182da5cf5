# The libretro preset runner: the preset format and planning without a
# device, the project's own presets on lavapipe, and cgvk-preset's command
# line (ctest -L preset).
add_executable(cgvk_preset_tests ${CMAKE_CURRENT_SOURCE_DIR}/preset_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/run_test.cpp)
target_include_directories(cgvk_preset_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(cgvk_preset_tests PRIVATE cgvk_preset cgvk_test_support cgvk_warnings GTest::gtest_main)
add_dependencies(cgvk_preset_tests cgvk-preset)
gtest_discover_tests(cgvk_preset_tests PROPERTIES LABELS preset
  ENVIRONMENT "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json" DISCOVERY_TIMEOUT 60)
