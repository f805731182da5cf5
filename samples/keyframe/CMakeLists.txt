# The main job: key-frame animation of an MD2 model (docs/samples.md).
add_executable(cgvk_keyframe keyframe.cpp md2.cpp)
target_link_libraries(cgvk_keyframe PRIVATE cgvk_render cgvk_warnings)
target_compile_definitions(cgvk_keyframe PRIVATE CGVK_SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
