# SPIRV-Cross (libspirv-cross-c-shared-dev ships its static C++ libraries);
# only compiler/spirv_tools uses it.
find_package(spirv_cross_core REQUIRED)
find_package(spirv_cross_glsl REQUIRED)
find_package(spirv_cross_hlsl REQUIRED)
find_package(spirv_cross_msl REQUIRED)

# The compiler: one layer per phase, in pipeline order (docs/architecture.md).
# A layer sees its own folder, the public headers of its DEPS, the grammar's
# tables and the public API (include/cgvk); cmake/Layers.cmake says how.
set(c ${CMAKE_CURRENT_SOURCE_DIR})
cgvk_layer(source FOLDER ${c}/source PUBLIC source.h INCLUDES ${CGVK_COMPILER_INCLUDES})
cgvk_layer(diag FOLDER ${c}/diag DEPS source PUBLIC diag.h INCLUDES ${CGVK_COMPILER_INCLUDES}
  LINK nlohmann_json::nlohmann_json)
cgvk_layer(lex FOLDER ${c}/lex DEPS diag PUBLIC lexer.h token.h thread_kept.h type_names.h INCLUDES ${CGVK_COMPILER_INCLUDES})
cgvk_layer(preprocess FOLDER ${c}/preprocess DEPS lex PUBLIC preprocess.h INCLUDES ${CGVK_COMPILER_INCLUDES})
cgvk_layer(syntax FOLDER ${c}/syntax DEPS lex PUBLIC ast.h node_arena.h parser.h INCLUDES ${CGVK_COMPILER_INCLUDES})
cgvk_layer(sema FOLDER ${c}/sema DEPS syntax PUBLIC sema.h types.h builtins.h layout.h opaque.h walk.h
  INCLUDES ${CGVK_COMPILER_INCLUDES})
cgvk_layer(lower FOLDER ${c}/lower DEPS sema PUBLIC lower.h INCLUDES ${CGVK_COMPILER_INCLUDES}
  LINK SPIRV-Headers::SPIRV-Headers)
cgvk_layer(spirv_tools FOLDER ${c}/spirv_tools PUBLIC spirv_tools.h INCLUDES ${CGVK_COMPILER_INCLUDES}
  LINK SPIRV-Headers::SPIRV-Headers SPIRV-Tools-opt SPIRV-Tools-static
       spirv-cross-msl spirv-cross-hlsl spirv-cross-glsl spirv-cross-core)
# The compile function, at the compiler's root: the pipeline over the phases.
cgvk_layer(compile FOLDER ${c} SOURCES ${c}/compile.cpp ${c}/reflection.cpp DEPS preprocess syntax sema lower spirv_tools
  INCLUDES ${CGVK_COMPILER_INCLUDES})
target_compile_definitions(cgvk_layer_compile PRIVATE CGVK_VERSION="${PROJECT_VERSION}")
# cgc's command line (options, profiles, the listing), shared by cgc and by
# the Cg runtime's cgCreateProgram arguments and CG_COMPILED_PROGRAM.
cgvk_layer(cgc_args FOLDER ${c}/cgc_args DEPS spirv_tools PUBLIC cgc_options.h cgc_listing.h
  INCLUDES ${CGVK_COMPILER_INCLUDES} LINK nlohmann_json::nlohmann_json)
# CgFX effect files: techniques, passes, state and compile statements around
# the program's declarations, which compile through the layers above.
cgvk_layer(effects FOLDER ${c}/effects DEPS preprocess PUBLIC effect.h states.h
  INCLUDES ${CGVK_COMPILER_INCLUDES} LINK nlohmann_json::nlohmann_json)
unset(c)

set(CGVK_COMPILER_LAYERS source diag lex preprocess syntax sema lower spirv_tools compile cgc_args effects)
cgvk_layer_objects(CGVK_COMPILER_OBJECTS ${CGVK_COMPILER_LAYERS})
add_library(cgvk_compiler STATIC ${CGVK_COMPILER_OBJECTS})
add_library(cgvk::compiler ALIAS cgvk_compiler)
set_target_properties(cgvk_compiler PROPERTIES EXPORT_NAME compiler OUTPUT_NAME cgvk-compiler LINKER_LANGUAGE CXX)
target_include_directories(cgvk_compiler
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cgvk_compiler
  PRIVATE cgvk_warnings SPIRV-Headers::SPIRV-Headers SPIRV-Tools-opt SPIRV-Tools-static nlohmann_json::nlohmann_json
          spirv-cross-msl spirv-cross-hlsl spirv-cross-glsl spirv-cross-core)

