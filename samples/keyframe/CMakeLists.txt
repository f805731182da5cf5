# The main job: key-frame animation of an MD2 model (docs/samples.md).
# The MD2 reader and the shared scene helpers serve the other model samples too.
add_library(cgvk_sample_md2 STATIC md2.cpp)
target_include_directories(cgvk_sample_md2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_link_libraries(cgvk_sample_md2 PUBLIC cgvk_render PRIVATE cgvk_warnings)

add_executable(cgvk_keyframe keyframe.cpp)
target_link_libraries(cgvk_keyframe PRIVATE cgvk_sample_md2 cgvk_warnings)
target_compile_definitions(cgvk_keyframe PRIVATE CGVK_SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
