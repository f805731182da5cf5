# Rendering tests: draw on lavapipe with the validation layer on (any
# message fails the test) and check pixels against hand-computed values.
file(GLOB CGVK_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(cgvk_render_tests ${CGVK_RENDER_TESTS})
target_include_directories(cgvk_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/samples/common)
target_link_libraries(cgvk_render_tests PRIVATE cgvk_render cgvk_test_support cgvk_warnings GTest::gtest_main)
gtest_discover_tests(cgvk_render_tests PROPERTIES LABELS render ENVIRONMENT "${CGVK_TEST_ENV}" DISCOVERY_TIMEOUT 60)
add_dependencies(cgvk_render_tests cgvk-run)
if(TARGET cgvk_keyframe)  # absent with -DCGVK_BUILD_SAMPLES=OFF; its test then skips
  add_dependencies(cgvk_render_tests cgvk_keyframe cgvk_interpolation cgvk_particles cgvk_bulge cgvk_skinning cgvk_shrink cgvk_normals cgvk_bezier)
endif()
