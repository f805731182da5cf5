// What cgc writes besides the program: the listing header (`//var` lines
// that converters such as RetroArch's cg2glsl parse), reflection JSON, and
// make dependency rules.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "cgvk/reflection.h"
#include "cgc_args/cgc_options.h"

namespace cgvk::cgc {

// cgc's listing header, every line starting with `leader`: "//" above GLSL,
// HLSL and MSL, ";" above SPIR-V assembly, "#" in the -l file (as cgc's
// assembly profiles wrote it). One line per parameter leaf:
//   //var TYPE NAME : BINDING : RESOURCE : PARAMNUM : REFERENCED
// BINDING is $vin.SEMANTIC or $vout.SEMANTIC for varyings and empty for
// uniforms; RESOURCE is "location N", "BuiltIn Position", or "set S binding B
// [offset O]"; PARAMNUM is -1 for the return value.
std::string listingHeader(const Reflection& reflection, const Options& options, std::string_view leader);

// The program as a profile prints it (cgc without -o, cgGetProgramString's
// CG_COMPILED_PROGRAM): the listing header and the SPIR-V disassembly, or
// the GLSL, HLSL or MSL text SPIRV-Cross writes with the header in the
// language's comments (after GLSL's #version line, which must come first).
// False, with `why` set, where the module cannot be written so.
bool programText(const CompileResult& result, const Options& options, const Target& target, std::string* text,
                 std::string* why);

// The -reflect document (schema in docs/cgc.md, "Reflection JSON").
std::string reflectionJson(const Reflection& reflection, const Options& options, const Target& target);

// One make rule: `targets: mainFile includes...`, and with -MP an empty rule
// per included file so that deleting one does not break the build.
std::string dependencyRule(const Options& options, const Target& target, const std::string& mainFile,
                           const std::vector<std::string>& includedFiles);

// Where -MD/-MMD write without -MF: the -o file with its suffix replaced by
// .d, else the input's base name with .d (gcc's rule).
std::string dependencyFilePath(const Options& options);

// gcc's system folders, whose files -MM and -MMD leave out.
bool isSystemPath(std::string_view path);

}  // namespace cgvk::cgc
