# A consumer of the installed package, built out of tree by package_test.cmake:
# a C program that finds cgvk with find_package and links cgvk::cg (and one
# that links cgvk::cggl where the package has it), and two
# cgvk_add_shaders calls on it (SPIR-V and GLSL from one source).
cmake_minimum_required(VERSION 3.25)
project(cgvk_consumer LANGUAGES C)

find_package(cgvk 0.1 REQUIRED)
add_executable(keyframe_demo keyframe_demo.c)
set_target_properties(keyframe_demo PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(keyframe_demo PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(keyframe_demo PRIVATE cgvk::cg m)

# cgGL, where the package has it.
if(TARGET cgvk::cggl)
  add_executable(cggl_demo cggl_demo.c)
  set_target_properties(cggl_demo PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(cggl_demo PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(cggl_demo PRIVATE cgvk::cggl)
endif()

cgvk_add_shaders(keyframe_demo SOURCES shaders/tinted.cg PROFILE spirvv ENTRY tintedV)
cgvk_add_shaders(keyframe_demo SOURCES shaders/tinted.cg PROFILE glslf ENTRY tintedF OPTIONS -po version=330)

# What package_test.cmake checks: the cgc the package chose, and every
# call's outputs in CGVK_SHADERS.
get_target_property(shaders keyframe_demo CGVK_SHADERS)
file(WRITE ${CMAKE_BINARY_DIR}/cgvk_shaders.txt "cgc=${CGVK_CGC_EXECUTABLE}\nshaders=${shaders}\n")
