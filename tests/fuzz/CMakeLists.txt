# libFuzzer targets (docs/robustness.md). Built only with -DCGVK_FUZZ=ON, in a
# build of their own configured with clang (scripts/fuzz.sh, scripts/sanitize.sh):
#
#   fuzz_preprocess_parse  raw bytes -> preprocessor -> parser -> renderers
#   fuzz_compile           raw bytes -> the whole compile; spirv-val is the oracle
#   fuzz_job               raw bytes -> cgvk-run's job reader
#   fuzz_capi_names        raw bytes -> the C API's name lookup and parameter iteration
#   fuzz_preset            raw bytes -> the .cgp reader and the #pragma parameter scanner
#   fuzz_effect            raw bytes -> the CgFX effect reader, its evaluations, programs and JSON
#
# Each gets a seed corpus and the Cg dictionary, both made here at configure
# time from the project's own files, and a smoke run in the test suite
# (label `fuzz`). scripts/fuzz.sh runs them for as long as one likes.
if(NOT CGVK_FUZZ)
  return()
endif()

set(CGVK_FUZZ_DIR ${CMAKE_CURRENT_BINARY_DIR})
# Seconds each smoke run fuzzes for in the test suite.
set(CGVK_FUZZ_SMOKE_SECONDS 30 CACHE STRING "Seconds of fuzzing per target in the test suite")

# ---- The dictionary: every keyword, operator, semantic, built-in type and
# standard-library name from grammar/*.def, and the preprocessor's words.
# Built as text, not as a CMake list: "[" and ";" are words too.
set(dict "# Cg words, generated from grammar/*.def by tests/fuzz/CMakeLists.txt\n")
function(cgvk_dict_add word)
  string(REPLACE "\\" "\\\\" word "${word}")
  string(REPLACE "\"" "\\\"" word "${word}")
  string(FIND "${dict}" "\n\"${word}\"\n" seen)
  if(seen EQUAL -1)
    set(dict "${dict}\"${word}\"\n" PARENT_SCOPE)
  endif()
endfunction()
foreach(def tokens semantics stdlib types)
  set(file ${PROJECT_SOURCE_DIR}/grammar/${def}.def)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} text)
  # List separators and brackets stand in as placeholders until the word is out.
  string(REPLACE ";" "@SEMI@" text "${text}")
  string(REPLACE "[" "@LBRACKET@" text "${text}")
  string(REPLACE "]" "@RBRACKET@" text "${text}")
  string(REGEX MATCHALL "\n(KEYWORD|PUNCT|SEMANTIC|BUILTIN|SCALAR_TYPE|SAMPLER_TYPE|OTHER_TYPE)\\([^\"\n]*\"[^\"\n]+\""
    entries "${text}")
  foreach(entry IN LISTS entries)
    string(REGEX MATCH "\"([^\"]+)\"$" _ "${entry}")
    set(word "${CMAKE_MATCH_1}")
    cgvk_dict_add("${word}")
    if(entry MATCHES "SCALAR_TYPE")  # a scalar base: its vectors and square matrices too
      foreach(shape 2 3 4 3x3 4x4)
        cgvk_dict_add("${word}${shape}")
      endforeach()
    endif()
  endforeach()
endforeach()
foreach(word "#define" "#undef" "#include" "#if" "#ifdef" "#ifndef" "#elif" "#else" "#endif"
    "#line" "#pragma" "#error" "defined" "__LINE__" "__FILE__" "__VA_ARGS__" "#pragma once"
    "main" ": POSITION" "1.0f" "0x1F" "1e38" "/*" "*/" "//")
  cgvk_dict_add("${word}")
endforeach()
# The effect reader's words and the state table's names (grammar/effect_states.def).
foreach(word "technique" "pass" "compile" "sampler_state" "latest" "NULL" "texture" "string" "vertexshader"
    "pixelshader" "<string UIName = \"x\";>")
  cgvk_dict_add("${word}")
endforeach()
set(file ${PROJECT_SOURCE_DIR}/grammar/effect_states.def)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
file(READ ${file} text)
string(REGEX MATCHALL "\n(STATE|SAMPLER_STATE|PROGRAM_STATE)\\(\"[A-Za-z0-9_]+\"" entries "${text}")
foreach(entry IN LISTS entries)
  string(REGEX MATCH "\"([^\"]+)\"$" _ "${entry}")
  cgvk_dict_add("${CMAKE_MATCH_1}")
endforeach()
string(REPLACE "@SEMI@" ";" dict "${dict}")
string(REPLACE "@LBRACKET@" "[" dict "${dict}")
string(REPLACE "@RBRACKET@" "]" dict "${dict}")
file(WRITE ${CGVK_FUZZ_DIR}/cg.dict "${dict}")

# ---- Seed corpora. Every .cg file of the project, its entry point renamed to
# `main` (fuzz_compile's entry) by a first line `#define ENTRY main`: the entry
# is the name after `-entry` in the file's RUN lines, else the file's stem.
file(GLOB_RECURSE cg_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/samples/*.cg ${PROJECT_SOURCE_DIR}/tests/*.cg)
file(REMOVE_RECURSE ${CGVK_FUZZ_DIR}/seeds)
foreach(cg IN LISTS cg_files)
  file(READ ${cg} text)
  get_filename_component(stem ${cg} NAME_WE)
  set(entry ${stem})
  if(text MATCHES "-entry[ \t]+([A-Za-z_][A-Za-z0-9_]*)")
    set(entry ${CMAKE_MATCH_1})
  elseif(text MATCHES "(^|\n)[A-Za-z0-9_ \t]+[ \t]([A-Za-z_][A-Za-z0-9_]*)[ \t]*\\([^;{]*:[ \t]*COLOR")
    set(entry ${CMAKE_MATCH_2})  # a fragment program: first function returning : COLOR
  endif()
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${cg})
  string(REPLACE "/" "_" name ${rel})
  set(prefix "#define ${entry} main\n")
  # A fragment program: fuzz_compile compiles inputs whose first line is
  # `//fragment` as fragment programs.
  if(text MATCHES "fragment program" OR rel MATCHES "fragment")
    set(prefix "//fragment\n${prefix}")
  endif()
  file(WRITE ${CGVK_FUZZ_DIR}/seeds/compile/${name} "${prefix}${text}")
  file(WRITE ${CGVK_FUZZ_DIR}/seeds/preprocess_parse/${name} "${text}")
endforeach()
# Effects: the project's .cgfx files.
file(GLOB_RECURSE cgfx_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*.cgfx)
foreach(fx IN LISTS cgfx_files)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${fx})
  string(REPLACE "/" "_" name ${rel})
  configure_file(${fx} ${CGVK_FUZZ_DIR}/seeds/effect/${name} COPYONLY)
endforeach()
file(GLOB extra_seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/*.cg)
foreach(seed IN LISTS extra_seeds)
  file(COPY ${seed} DESTINATION ${CGVK_FUZZ_DIR}/seeds/compile)
  file(COPY ${seed} DESTINATION ${CGVK_FUZZ_DIR}/seeds/preprocess_parse)
endforeach()
file(GLOB_RECURSE job_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/samples/*.json ${PROJECT_SOURCE_DIR}/tests/*.job.json
  ${CMAKE_CURRENT_SOURCE_DIR}/seeds/*.json)
foreach(job IN LISTS job_files)
  file(COPY ${job} DESTINATION ${CGVK_FUZZ_DIR}/seeds/job)
endforeach()

# Presets: the project's own (tests/preset/presets, the bad ones too) and
# their passes' shaders, whose #pragma parameter lines the target scans.
file(GLOB_RECURSE preset_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/preset/presets/*.cgp
  ${PROJECT_SOURCE_DIR}/tests/preset/presets/*.cg)
foreach(preset IN LISTS preset_files)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/tests/preset/presets ${preset})
  string(REPLACE "/" "_" name ${rel})
  configure_file(${preset} ${CGVK_FUZZ_DIR}/seeds/preset/${name} COPYONLY)
endforeach()

# The C API's names: hand-written paths (tests/fuzz/seeds/capi_names) and
# their own dictionary.
file(GLOB name_seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/capi_names/*)
file(COPY ${name_seeds} DESTINATION ${CGVK_FUZZ_DIR}/seeds/capi_names)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/capi_names.dict ${CGVK_FUZZ_DIR}/capi_names.dict COPYONLY)

# ---- The targets.
function(cgvk_fuzz_target name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/compiler ${PROJECT_SOURCE_DIR}/grammar
    ${PROJECT_SOURCE_DIR}/runtime)
  target_link_libraries(${name} PRIVATE cgvk_test_support cgvk_warnings ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()
cgvk_fuzz_target(fuzz_preprocess_parse cgvk_compiler)
cgvk_fuzz_target(fuzz_compile cgvk_compiler SPIRV-Tools-static)
cgvk_fuzz_target(fuzz_job cgvk_job)
cgvk_fuzz_target(fuzz_capi_names cgvk_cg)
cgvk_fuzz_target(fuzz_preset cgvk_preset)
cgvk_fuzz_target(fuzz_effect cgvk_compiler)

# ---- Tests. Each target replays the inputs that once crashed it
# (tests/fuzz/regressions/<target>/; the normal build replays them too, through
# tests/unit/robustness_test.cpp), then fuzzes for a short while from its
# seeds: a crash, a leak, a timeout (30 s an input: the seed that reaches the
# macro-expansion limit takes some 10 s under ASan on a loaded machine) or
# 2 GiB of memory fails.
set(common_flags -timeout=30 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1)
foreach(target preprocess_parse compile job capi_names preset effect)
  set(dict ${CGVK_FUZZ_DIR}/cg.dict)
  if(target STREQUAL capi_names)
    set(dict ${CGVK_FUZZ_DIR}/capi_names.dict)
  endif()
  file(GLOB regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}/*)
  if(regressions)
    # Given files rather than folders, libFuzzer runs each once and stops.
    add_test(NAME fuzz_regressions_${target} COMMAND fuzz_${target} -timeout=30 -rss_limit_mb=2048 ${regressions})
    set_tests_properties(fuzz_regressions_${target} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
  # The corpus the long runs grew, minimized (scripts/fuzz.sh's merge): each
  # input once, so that what fuzzing covered stays covered.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    add_test(NAME fuzz_corpus_${target}
      COMMAND fuzz_${target} -runs=0 -timeout=120 -rss_limit_mb=2048 -max_len=65536
        ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_corpus_${target} PROPERTIES LABELS fuzz TIMEOUT 900)
  endif()
  add_test(NAME fuzz_smoke_${target}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh $<TARGET_FILE:fuzz_${target}> ${CGVK_FUZZ_DIR}/work/${target}
      ${CGVK_FUZZ_DIR}/seeds/${target} -dict=${dict} -max_total_time=${CGVK_FUZZ_SMOKE_SECONDS}
      ${common_flags})
  set_tests_properties(fuzz_smoke_${target} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
