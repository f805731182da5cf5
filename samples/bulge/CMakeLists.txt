# A sphere bulging along its normals (docs/samples.md).
add_executable(cgvk_bulge bulge.cpp)
target_include_directories(cgvk_bulge PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_link_libraries(cgvk_bulge PRIVATE cgvk_render cgvk_warnings)
target_compile_definitions(cgvk_bulge PRIVATE CGVK_SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
