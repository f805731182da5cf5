find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(support)  # cgvk_test_support: files, folders, programs, the device

# Compiler unit tests: no device needed.
file(GLOB CGVK_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
add_executable(cgvk_unit_tests ${CGVK_UNIT_TESTS})
# Unit tests see inside the layers they test, and cgc's driver (tools/cgc).
target_sources(cgvk_unit_tests PRIVATE $<TARGET_OBJECTS:cgvk_layer_tool_cgc>)
target_include_directories(cgvk_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/compiler ${PROJECT_SOURCE_DIR}/grammar
  ${PROJECT_SOURCE_DIR}/tools/cgc)
target_link_libraries(cgvk_unit_tests PRIVATE cgvk_compiler cgvk_test_support cgvk_warnings GTest::gtest_main
  nlohmann_json::nlohmann_json SPIRV-Tools-static SPIRV-Headers::SPIRV-Headers)
gtest_discover_tests(cgvk_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Runtime tests: run programs on lavapipe with the validation layer on.
file(GLOB CGVK_RUNTIME_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*_test.cpp)
add_executable(cgvk_runtime_tests ${CGVK_RUNTIME_TESTS})
target_include_directories(cgvk_runtime_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgvk_runtime_tests PRIVATE cgvk_job cgvk_test_support cgvk_warnings GTest::gtest_main
  nlohmann_json::nlohmann_json)
add_dependencies(cgvk_runtime_tests cgc cgvk-run)
# Every device test runs on lavapipe, whatever else the machine has. One
# variable only: gtest_discover_tests splits a list-valued ENVIRONMENT.
set(CGVK_TEST_ENV "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")
gtest_discover_tests(cgvk_runtime_tests PROPERTIES LABELS runtime ENVIRONMENT "${CGVK_TEST_ENV}" DISCOVERY_TIMEOUT 60)

include(lit/LitTools.cmake)  # lit, FileCheck and the other tools lit tests run

# cgc's lit tests: every option and profile (tests/cgc, docs/cgc.md).
add_test(NAME cgc_lit COMMAND ${CGVK_LIT_COMMAND} -sv ${CMAKE_CURRENT_SOURCE_DIR}/cgc ${CGVK_LIT_PARAMS}
  --param cgc=$<TARGET_FILE:cgc> --param out=${CMAKE_BINARY_DIR}/tests-cgc)
set_tests_properties(cgc_lit PROPERTIES LABELS cgc TIMEOUT 600)
add_subdirectory(shaders)  # cgvk_add_shaders and its depfiles
add_subdirectory(docs)  # the job format's JSON Schema against every job (ctest -L docs)

add_subdirectory(fuzz)  # libFuzzer targets and their smoke runs, with -DCGVK_FUZZ=ON

# The conformance suite: lit over tests/conformance (ctest -L conformance).
add_subdirectory(conformance)
add_subdirectory(render)  # rendering tests (ctest -L render)
add_subdirectory(preset)  # the libretro preset runner (ctest -L preset)
add_subdirectory(slang_check)  # cgvk-slang-check, the slang spec's oracle (ctest -L slang_check)
add_subdirectory(convert)  # cgvk-convert: slang and GLSL presets (ctest -L convert)
add_subdirectory(retroarch)  # RetroArch as the oracle of GLSL presets (ctest -L retroarch, -L harness)
add_subdirectory(capi)  # the Cg C API and the installed package (ctest -L capi, -L package)
add_subdirectory(cggl)  # cgGL over OpenGL in headless EGL contexts (ctest -L cggl)
add_subdirectory(layering)  # a backwards include fails the build (ctest -L layering)
