# The runtime over Vulkan, in layers (cmake/Layers.cmake): vulkan <- program
# <- render <- job, capi, preset. Each library is the objects of its layers.
#
# The runtime opens the Vulkan loader at run time (vulkan/loader.cpp), so it
# needs only the Vulkan headers at build time, and a machine without a
# loader gets a clear error instead of a program that cannot start.
find_package(ZLIB REQUIRED)
set(r ${CMAKE_CURRENT_SOURCE_DIR})
cgvk_layer(vulkan FOLDER ${r}/vulkan PUBLIC buffer.h device.h device_select.h loader.h functions.def pipeline.h
  INCLUDES ${CGVK_RUNTIME_INCLUDES} LINK Vulkan::Headers)
cgvk_layer(program FOLDER ${r}/program DEPS vulkan
  PUBLIC compute_program.h device_program.h spirv_scan.h spirv_words.h uniform_block.h varyings.h
  INCLUDES ${CGVK_RUNTIME_INCLUDES} LINK Vulkan::Headers SPIRV-Headers::SPIRV-Headers)
# Rendering: vertex+fragment pairs drawn offscreen, textures, PNG files.
cgvk_layer(render FOLDER ${r}/render DEPS program PUBLIC spirv_patch.h INCLUDES ${CGVK_RUNTIME_INCLUDES}
  LINK Vulkan::Headers ZLIB::ZLIB SPIRV-Headers::SPIRV-Headers)
# stb_image is third-party code: built once, without our warning flags.
set_source_files_properties(${r}/render/stb_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
# cgvk-run's job: reading it, running it, the output document, foreign modules;
# what a geometry program emits, its modules linked as rendering links them.
cgvk_layer(job FOLDER ${r}/job DEPS program render PUBLIC job.h render_job.h spirv_module.h
  INCLUDES ${CGVK_RUNTIME_INCLUDES} LINK Vulkan::Headers nlohmann_json::nlohmann_json)
# NVIDIA's Cg runtime API (Cg/cg.h, Cg/cgVK.h): cgCreateProgram's args and
# CG_COMPILED_PROGRAM mean what they mean to cgc (cgc_args).
cgvk_layer(capi FOLDER ${r}/capi DEPS program cgc_args effects PUBLIC state.h INCLUDES ${CGVK_RUNTIME_INCLUDES})
target_compile_definitions(cgvk_layer_capi PRIVATE CGVK_VERSION_STRING="${PROJECT_VERSION}")
# cgGL over OpenGL: GL through libepoxy, the current context through EGL
# (scripts/install-deps.sh installs both); left out, with its tests, where
# they are missing.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CGVK_GL QUIET IMPORTED_TARGET epoxy egl)
endif()
if(CGVK_GL_FOUND)
  cgvk_layer(cggl FOLDER ${r}/cggl DEPS capi INCLUDES ${CGVK_RUNTIME_INCLUDES} LINK PkgConfig::CGVK_GL)
else()
  message(STATUS "libepoxy or EGL not found (pkg-config epoxy egl): cgGL and its tests are left out")
endif()
# libretro presets: .cgp parsing, pass planning, the runner.
cgvk_layer(preset FOLDER ${r}/preset PUBLIC bindings.h config.h names.h parameters.h passes.h plan.h preset.h runner.h stock.h
  INCLUDES ${CGVK_RUNTIME_INCLUDES})
# libretro's slang and RetroArch's GLSL presets from Cg presets (cgvk-convert).
cgvk_layer(convert FOLDER ${r}/convert DEPS preset spirv_tools PUBLIC convert.h INCLUDES ${CGVK_RUNTIME_INCLUDES})
unset(r)
foreach(layer vulkan program render job)
  target_compile_definitions(cgvk_layer_${layer} PRIVATE VK_NO_PROTOTYPES)
endforeach()

# The libraries. The capture runtime (cgvk::runtime) does not gain zlib and
# stb_image: rendering is a library of its own.
macro(cgvk_runtime_library target export output)
  cgvk_layer_objects(objects ${ARGN})
  add_library(${target} STATIC ${objects})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export} OUTPUT_NAME ${output} LINKER_LANGUAGE CXX)
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endmacro()
cgvk_runtime_library(cgvk_runtime runtime cgvk-runtime vulkan program)
add_library(cgvk::runtime ALIAS cgvk_runtime)
target_link_libraries(cgvk_runtime PUBLIC cgvk_compiler PRIVATE cgvk_warnings ${CMAKE_DL_LIBS})
cgvk_runtime_library(cgvk_render render cgvk-render render)
add_library(cgvk::render ALIAS cgvk_render)
target_link_libraries(cgvk_render PUBLIC cgvk_runtime PRIVATE cgvk_warnings ZLIB::ZLIB)
cgvk_runtime_library(cgvk_cg cg cgvk-cg capi)
add_library(cgvk::cg ALIAS cgvk_cg)
# cgvk_render draws vertex+fragment pairs for cgVKDrawPrograms.
target_link_libraries(cgvk_cg PUBLIC cgvk_runtime PRIVATE cgvk_render cgvk_warnings)
# Not installed: the tools' and the tests' libraries.
if(CGVK_GL_FOUND)
  cgvk_runtime_library(cgvk_cggl cggl cgvk-cggl cggl)
  add_library(cgvk::cggl ALIAS cgvk_cggl)
  target_link_libraries(cgvk_cggl PUBLIC cgvk_cg PkgConfig::CGVK_GL PRIVATE cgvk_warnings ${CMAKE_DL_LIBS})
endif()
cgvk_runtime_library(cgvk_job job cgvk-job job)
target_link_libraries(cgvk_job PUBLIC cgvk_render PRIVATE cgvk_warnings nlohmann_json::nlohmann_json)
cgvk_runtime_library(cgvk_preset preset cgvk-preset-lib preset)
target_link_libraries(cgvk_preset PUBLIC cgvk_render PRIVATE cgvk_warnings)
cgvk_runtime_library(cgvk_convert convert cgvk-convert-lib convert)
target_link_libraries(cgvk_convert PUBLIC cgvk_preset PRIVATE cgvk_warnings)
