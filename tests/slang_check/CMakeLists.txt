# cgvk-slang-check: an independent checker of libretro's slang shader
# specification (README.md here), the oracle for the Cg-to-slang converter's
# output. It shares no code with the converter: it reads presets and .slang
# files itself, compiles with glslang as RetroArch does and reflects the SPIR-V
# with SPIRV-Cross. Builds inside the project (tests/CMakeLists.txt:
# add_subdirectory(slang_check)) or alone:
#   cmake -S tests/slang_check -B /tmp/sc-build -G Ninja && cmake --build /tmp/sc-build -j1
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(cgvk_slang_check LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
  enable_testing()
endif()

# Every dependency is a Debian 12 package: glslang-dev,
# libspirv-cross-c-shared-dev, nlohmann-json3-dev, libgtest-dev.
find_package(Threads REQUIRED)  # before glslang: its config names Threads::Threads
find_package(glslang REQUIRED)
find_package(spirv_cross_core REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(GTest REQUIRED)
include(GoogleTest)

if(TARGET cgvk_warnings)
  set(slang_check_warnings cgvk_warnings)
else()
  add_library(slang_check_warnings INTERFACE)
  target_compile_options(slang_check_warnings INTERFACE
    $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic -Wno-unused-parameter>)
  set(slang_check_warnings slang_check_warnings)
endif()

set(sc ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The checker's library: everything but main, so the tests can call it too.
add_library(cgvk_slang_check STATIC
  ${sc}/issues.cpp ${sc}/text.cpp ${sc}/preset.cpp ${sc}/slang_source.cpp ${sc}/pragmas.cpp
  ${sc}/compile.cpp ${sc}/semantics.cpp ${sc}/interface.cpp ${sc}/checker.cpp ${sc}/report.cpp)
target_include_directories(cgvk_slang_check PUBLIC ${sc})
target_link_libraries(cgvk_slang_check
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE ${slang_check_warnings} glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          spirv-cross-core)

add_executable(cgvk-slang-check ${sc}/main.cpp)
target_link_libraries(cgvk-slang-check PRIVATE cgvk_slang_check ${slang_check_warnings})
# Like the project's other tools (the root CMakeLists.txt sets
# CMAKE_RUNTIME_OUTPUT_DIRECTORY for tools/): build/bin/cgvk-slang-check.
set_target_properties(cgvk-slang-check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The checker's own tests: hand-written slang files and presets in cases/,
# each run through the tool, asserting its exit status and the rule it names
# (ctest -L slang_check).
add_executable(cgvk_slang_check_tests ${CMAKE_CURRENT_SOURCE_DIR}/test/slang_check_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test/unit_test.cpp)
target_link_libraries(cgvk_slang_check_tests PRIVATE cgvk_slang_check ${slang_check_warnings} GTest::gtest_main)
target_compile_definitions(cgvk_slang_check_tests PRIVATE
  SLANG_CHECK_TOOL="$<TARGET_FILE:cgvk-slang-check>"
  SLANG_CHECK_CASES="${CMAKE_CURRENT_SOURCE_DIR}/cases")
add_dependencies(cgvk_slang_check_tests cgvk-slang-check)
gtest_discover_tests(cgvk_slang_check_tests PROPERTIES LABELS slang_check DISCOVERY_TIMEOUT 60)
unset(sc)
