# A sphere whose triangles shrink toward their centroids, through a geometry program (docs/samples.md).
add_executable(cgvk_shrink shrink.cpp)
target_include_directories(cgvk_shrink PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_link_libraries(cgvk_shrink PRIVATE cgvk_render cgvk_warnings)
target_compile_definitions(cgvk_shrink PRIVATE CGVK_SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
