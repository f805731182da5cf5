# A consumer of the installed package, built out of tree by package_test.cmake:
# a C program that finds cgvk with find_package and links cgvk::cg.
cmake_minimum_required(VERSION 3.25)
project(cgvk_consumer LANGUAGES C)

find_package(cgvk 0.1 REQUIRED)
add_executable(keyframe_demo keyframe_demo.c)
set_target_properties(keyframe_demo PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(keyframe_demo PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(keyframe_demo PRIVATE cgvk::cg m)
