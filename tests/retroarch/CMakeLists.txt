# RetroArch as the oracle of the GLSL presets (tests/retroarch/README.md):
# the test core that shows a PNG, the PNG comparer, their own tests
# (ctest -L harness), and scripts/retroarch-compare.sh on the
# hand-written pairs of presets/ (ctest -L retroarch).
find_package(PNG)
find_path(CGVK_LIBRETRO_INCLUDE_DIR libretro.h PATH_SUFFIXES libretro-common
  DOC "libretro.h (Debian: retroarch-dev)")
if(NOT PNG_FOUND)
  message(STATUS "tests/retroarch: libpng not found, skipped")
  return()
endif()

# PNG reading, writing and comparing, for the comparer and the tests.
add_library(cgvk_retroarch_png STATIC png_rgb.cpp png_diff.cpp)
target_include_directories(cgvk_retroarch_png PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgvk_retroarch_png PUBLIC PNG::PNG PRIVATE cgvk_warnings)

add_executable(cgvk-png-compare png_compare.cpp)
target_link_libraries(cgvk-png-compare PRIVATE cgvk_retroarch_png cgvk_warnings)
set_target_properties(cgvk-png-compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

set(CGVK_RETROARCH_TESTS png_compare_test.cpp)
if(CGVK_LIBRETRO_INCLUDE_DIR)
  # The core RetroArch loads: build/lib/cgvk_testimage_libretro.so.
  add_library(cgvk_testimage_libretro MODULE core/testimage_core.c)
  target_include_directories(cgvk_testimage_libretro PRIVATE ${CGVK_LIBRETRO_INCLUDE_DIR})
  target_link_libraries(cgvk_testimage_libretro PRIVATE PNG::PNG)
  target_compile_options(cgvk_testimage_libretro PRIVATE $<$<C_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
  set_target_properties(cgvk_testimage_libretro PROPERTIES PREFIX "" C_STANDARD 11 C_STANDARD_REQUIRED ON
    C_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  list(APPEND CGVK_RETROARCH_TESTS testimage_core_test.cpp)
else()
  message(STATUS "tests/retroarch: libretro.h not found (retroarch-dev), the test core skipped")
endif()

add_executable(cgvk_retroarch_tests ${CGVK_RETROARCH_TESTS})
target_link_libraries(cgvk_retroarch_tests PRIVATE cgvk_retroarch_png cgvk_warnings GTest::gtest_main ${CMAKE_DL_LIBS})
target_compile_definitions(cgvk_retroarch_tests PRIVATE CGVK_PNG_COMPARE="$<TARGET_FILE:cgvk-png-compare>")
add_dependencies(cgvk_retroarch_tests cgvk-png-compare)
if(TARGET cgvk_testimage_libretro)
  target_include_directories(cgvk_retroarch_tests PRIVATE ${CGVK_LIBRETRO_INCLUDE_DIR})
  target_compile_definitions(cgvk_retroarch_tests PRIVATE
    CGVK_TESTIMAGE_CORE="$<TARGET_FILE:cgvk_testimage_libretro>")
  add_dependencies(cgvk_retroarch_tests cgvk_testimage_libretro)
endif()
gtest_discover_tests(cgvk_retroarch_tests PROPERTIES LABELS harness DISCOVERY_TIMEOUT 60)

# The real host: RetroArch's screenshots of presets/*.glslp against
# cgvk-preset's pictures of presets/*.cgp. Needs RetroArch and Xvfb; not in
# a sanitizer build (RetroArch cannot load an instrumented core).
find_program(CGVK_RETROARCH retroarch)
find_program(CGVK_XVFB_RUN xvfb-run)
if(NOT TARGET cgvk_testimage_libretro OR NOT TARGET cgvk-preset OR NOT TARGET cgvk-convert OR NOT CGVK_RETROARCH OR NOT CGVK_XVFB_RUN)
  message(STATUS "tests/retroarch: retroarch, xvfb-run or the test core missing, the RetroArch comparison skipped")
  return()
endif()
if(CGVK_SANITIZE)
  message(STATUS "tests/retroarch: the RetroArch comparison skipped in a sanitizer build")
  return()
endif()
set(CGVK_RETROARCH_COMPARE ${CMAKE_CURRENT_SOURCE_DIR}/../../scripts/retroarch-compare.sh)
set(CGVK_RETROARCH_TOOLS CGVK_PRESET=$<TARGET_FILE:cgvk-preset> CGVK_PNG_COMPARE=$<TARGET_FILE:cgvk-png-compare>
  CGVK_TESTIMAGE_CORE=$<TARGET_FILE:cgvk_testimage_libretro> RETROARCH=${CGVK_RETROARCH}
  VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json)
# Every pair of presets/pairs.txt matches, at frame 7 (frame count 6).
add_test(NAME retroarch_compare_pairs
  COMMAND env ${CGVK_RETROARCH_TOOLS} ${CGVK_RETROARCH_COMPARE} --frames 7 --list ${CMAKE_CURRENT_SOURCE_DIR}/presets/pairs.txt)
# And the harness tells presets apart: the frame counter's preset is not the pass-through.
add_test(NAME retroarch_compare_detects_differences
  COMMAND env ${CGVK_RETROARCH_TOOLS} ${CGVK_RETROARCH_COMPARE} --frames 7
    ${CMAKE_CURRENT_SOURCE_DIR}/presets/passthrough.cgp ${CMAKE_CURRENT_SOURCE_DIR}/presets/framecount.glslp)
# cgvk-convert's GLSL presets of the project's own Cg presets, in RetroArch
# against cgvk-preset (the converter, checked by the real host).
set(CGVK_CONVERTED_PRESETS
  ${CMAKE_CURRENT_SOURCE_DIR}/presets/passthrough.cgp ${CMAKE_CURRENT_SOURCE_DIR}/presets/framecount.cgp
  ${CMAKE_CURRENT_SOURCE_DIR}/presets/twopass.cgp ${CMAKE_CURRENT_SOURCE_DIR}/presets/history.cgp
  ${PROJECT_SOURCE_DIR}/tests/convert/cases/interface.cgp ${PROJECT_SOURCE_DIR}/tests/preset/presets/parameters.cgp
  ${PROJECT_SOURCE_DIR}/tests/preset/presets/axes.cgp ${PROJECT_SOURCE_DIR}/tests/preset/presets/lookup.cgp
  ${PROJECT_SOURCE_DIR}/tests/preset/presets/texture-sizes.cgp ${PROJECT_SOURCE_DIR}/tests/convert/cases/shared-parameter.cgp)
add_test(NAME retroarch_converted_presets
  COMMAND env ${CGVK_RETROARCH_TOOLS} CGVK_CONVERT=$<TARGET_FILE:cgvk-convert>
    ${CMAKE_CURRENT_SOURCE_DIR}/converted.sh --frames 7 -- ${CGVK_CONVERTED_PRESETS})
set_tests_properties(retroarch_converted_presets PROPERTIES LABELS "retroarch;convert" TIMEOUT 300 RUN_SERIAL TRUE)
set_tests_properties(retroarch_compare_pairs retroarch_compare_detects_differences PROPERTIES
  LABELS retroarch TIMEOUT 300 RUN_SERIAL TRUE)
set_tests_properties(retroarch_compare_detects_differences PROPERTIES
  PASS_REGULAR_EXPRESSION "passthrough: differs \\(max [0-9]+, mean [0-9.]+, 100.0000% over 8\\)")
