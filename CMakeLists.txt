cmake_minimum_required(VERSION 3.25)
project(cgvk VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(CGVK_BUILD_TESTS "Build the tests" ON)
option(CGVK_BUILD_SAMPLES "Build the samples" ON)
option(CGVK_BUILD_BENCHMARKS "Build the benchmarks (needs libbenchmark-dev)" OFF)
include(cmake/Sanitizers.cmake)  # CGVK_SANITIZE, CGVK_FUZZ: docs/robustness.md
include(cmake/Layers.cmake)  # cgvk_layer(): one library a phase, includes checked by the build

# Every dependency is a Debian 12 package (scripts/install-deps.sh).
find_package(Threads REQUIRED)  # before glslang: its config names Threads::Threads
find_package(SPIRV-Headers REQUIRED)
find_package(SPIRV-Tools REQUIRED)
find_package(SPIRV-Tools-opt REQUIRED)
find_package(Vulkan REQUIRED)
find_package(nlohmann_json REQUIRED)

# Warnings on and clean, for our own targets only.
add_library(cgvk_warnings INTERFACE)
target_compile_options(cgvk_warnings INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic -Wno-unused-parameter>)

# The tree reads as the pipeline: compiler/ (one folder a phase), runtime/,
# tools/ (cgc, cgvk-run, cgvk-preset); docs/architecture.md.
set(CGVK_COMPILER_INCLUDES ${PROJECT_SOURCE_DIR}/compiler/include ${PROJECT_SOURCE_DIR}/grammar)
set(CGVK_RUNTIME_INCLUDES ${PROJECT_SOURCE_DIR}/runtime/include ${PROJECT_SOURCE_DIR}/compiler/include)
add_subdirectory(compiler)
add_subdirectory(runtime)
add_subdirectory(tools)
if(CGVK_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(CGVK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CGVK_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)  # benchmarks/run.sh, docs/performance.md
endif()
include(cmake/cgvkShaders.cmake)  # cgvk_add_shaders(): Cg programs compiled at build time
include(cmake/Install.cmake)  # cmake --install: headers, libraries, tools, find_package(cgvk), cgvk.pc
