# A particle fountain drawn as PSIZE points (docs/samples.md).
add_executable(cgvk_particles particles.cpp)
target_include_directories(cgvk_particles PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_link_libraries(cgvk_particles PRIVATE cgvk_render cgvk_warnings)
target_compile_definitions(cgvk_particles PRIVATE CGVK_SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
