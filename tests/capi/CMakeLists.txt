# The Cg C API's tests: every function and its error paths (gtest), the
# seed's key-frame loop and a drawn quad in C, and the installed package
# used out of tree.
add_executable(cgvk_capi_tests capi_program_test.cpp capi_run_test.cpp capi_misuse_test.cpp capi_batch_test.cpp
  capi_draw_test.cpp capi_buffer_test.cpp capi_geometry_test.cpp capi_tessellation_test.cpp capi_effect_test.cpp
  capi_pass_test.cpp capi_profiles_test.cpp)
target_include_directories(cgvk_capi_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(cgvk_capi_tests PRIVATE cgvk_cg cgvk_test_support cgvk_warnings GTest::gtest_main)
# gtest_discover_tests flattens list-valued PROPERTIES (two environment
# variables, two labels), so they are set on the discovered tests by a CTest
# include file that runs after the discovery's own.
gtest_discover_tests(cgvk_capi_tests TEST_LIST CGVK_CAPI_TESTS DISCOVERY_TIMEOUT 60)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/capi_test_properties.cmake
  "set_tests_properties(\${CGVK_CAPI_TESTS} PROPERTIES LABELS [[capi;runtime]] ENVIRONMENT [[${CGVK_TEST_ENV}]])\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/capi_test_properties.cmake)

# A C99 program: the header must compile as C, and the API must serve one.
add_executable(cgvk_capi_keyframe_loop keyframe_loop_test.c)
set_target_properties(cgvk_capi_keyframe_loop PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  LINKER_LANGUAGE CXX)
target_compile_options(cgvk_capi_keyframe_loop PRIVATE -Wall -Wextra -Wpedantic)
target_include_directories(cgvk_capi_keyframe_loop PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(cgvk_capi_keyframe_loop PRIVATE cgvk_cg m)
add_test(NAME capi.keyframe_loop
  COMMAND cgvk_capi_keyframe_loop ${PROJECT_SOURCE_DIR}/samples/keyframe/C6E3v_keyFrame.cg)
set_tests_properties(capi.keyframe_loop PROPERTIES LABELS "capi;runtime" ENVIRONMENT "${CGVK_TEST_ENV}")

# Drawing from C99: a quad's pixels against values worked out by hand.
add_executable(cgvk_capi_draw_quad draw_quad_test.c)
set_target_properties(cgvk_capi_draw_quad PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  LINKER_LANGUAGE CXX)
target_compile_options(cgvk_capi_draw_quad PRIVATE -Wall -Wextra -Wpedantic)
target_include_directories(cgvk_capi_draw_quad PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(cgvk_capi_draw_quad PRIVATE cgvk_cg m)
add_test(NAME capi.draw_quad COMMAND cgvk_capi_draw_quad)
set_tests_properties(capi.draw_quad PROPERTIES LABELS "capi;runtime" ENVIRONMENT "${CGVK_TEST_ENV}")

# A two-pass effect from C99: a blend's pixels against OpenGL's equation by hand.
add_executable(cgvk_capi_effect_two_pass effect_two_pass_test.c)
set_target_properties(cgvk_capi_effect_two_pass PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  LINKER_LANGUAGE CXX)
target_compile_options(cgvk_capi_effect_two_pass PRIVATE -Wall -Wextra -Wpedantic)
target_include_directories(cgvk_capi_effect_two_pass PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(cgvk_capi_effect_two_pass PRIVATE cgvk_cg m)
add_test(NAME capi.effect_two_pass COMMAND cgvk_capi_effect_two_pass)
set_tests_properties(capi.effect_two_pass PROPERTIES LABELS "capi;runtime" ENVIRONMENT "${CGVK_TEST_ENV}")

# The installed package: install into a temporary prefix, then build and run
# a C program against it out of tree (find_package and pkg-config), the
# find_package build with two cgvk_add_shaders calls made by the installed
# cgc (package_shaders.cmake). It needs every installed target built, cgc and
# cgvk-run included. Not in sanitized
# builds: their archives need the sanitizer runtime, which an ordinary
# consumer does not link.
if(NOT CGVK_SANITIZE)
  add_test(NAME capi.package
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test -DC_COMPILER=${CMAKE_C_COMPILER}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
  set_tests_properties(capi.package PROPERTIES LABELS "package;capi" ENVIRONMENT "${CGVK_TEST_ENV}" TIMEOUT 120)
endif()
