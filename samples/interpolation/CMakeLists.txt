# Linear, quadratic and step interpolation of the same key frames (docs/samples.md).
add_executable(cgvk_interpolation interpolation.cpp)
target_link_libraries(cgvk_interpolation PRIVATE cgvk_sample_md2 cgvk_warnings)
target_compile_definitions(cgvk_interpolation PRIVATE CGVK_SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
