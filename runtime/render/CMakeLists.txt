# Rendering: vertex+fragment pairs drawn offscreen, textures, PNG files.
# A library of its own over cgvk_runtime, so that the capture runtime does
# not gain zlib and stb_image.
find_package(ZLIB REQUIRED)
file(GLOB CGVK_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER CGVK_RENDER_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(cgvk_render STATIC ${CGVK_RENDER_SOURCES})
add_library(cgvk::render ALIAS cgvk_render)
target_include_directories(cgvk_render
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime/include>
  PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_compile_definitions(cgvk_render PRIVATE VK_NO_PROTOTYPES)
target_link_libraries(cgvk_render PUBLIC cgvk_runtime PRIVATE cgvk_warnings Vulkan::Headers ZLIB::ZLIB)
# stb_image is third-party code: built once, without our warning flags.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/stb_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")

# cgvk-run's --fragment path (runtime/run/render_job.cpp) renders through this library.
target_sources(cgvk-run PRIVATE ${PROJECT_SOURCE_DIR}/runtime/run/render_job.cpp)
target_link_libraries(cgvk-run PRIVATE cgvk_render)
