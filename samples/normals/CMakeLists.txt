# A sphere with its face normals drawn as lines by a geometry program (docs/samples.md).
add_executable(cgvk_normals normals.cpp)
target_include_directories(cgvk_normals PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_link_libraries(cgvk_normals PRIVATE cgvk_render cgvk_warnings)
target_compile_definitions(cgvk_normals PRIVATE CGVK_SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
