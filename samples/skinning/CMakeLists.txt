# Four-bone skinning of a tube (docs/samples.md).
add_executable(cgvk_skinning skinning.cpp)
target_include_directories(cgvk_skinning PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_link_libraries(cgvk_skinning PRIVATE cgvk_render cgvk_warnings)
target_compile_definitions(cgvk_skinning PRIVATE CGVK_SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
