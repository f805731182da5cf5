# A bicubic Bezier patch tessellated by tessellation control and evaluation programs (docs/samples.md).
add_executable(cgvk_bezier bezier.cpp)
target_include_directories(cgvk_bezier PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_link_libraries(cgvk_bezier PRIVATE cgvk_render cgvk_warnings)
target_compile_definitions(cgvk_bezier PRIVATE CGVK_SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
