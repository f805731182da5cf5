// A preset's passes as sources and compiled programs, as RetroArch's Cg
// driver compiled them: main_vertex and main_fragment of each pass's file,
// the file's folder on the include path, PARAMETER_UNIFORM defined. The
// runner and the converter (runtime/convert/) both start here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cgvk/compiler.h"
#include "preset/parameters.h"
#include "preset/preset.h"

namespace cgvk::preset {

struct PassSource {
  std::string text, path;
};

// Reads every pass's file (PresetError at its shaderN line for one that
// cannot be opened) and the parameters they declare, the preset's values
// applied; `warnings` gains a line for each value no pass declares.
std::vector<PassSource> readPassSources(const Preset& preset, std::vector<Parameter>& parameters,
                                        std::vector<std::string>& warnings);

// One stage of pass `index`, with `<ALIAS>_ALIAS` defined for every
// pass's alias, as RetroArch defines them for each pass of a preset;
// throws cgvk::CompileError with the compiler's messages when it does not
// compile.
CompileResult compilePass(const PassSource& source, Stage stage, uint32_t index,
                          const std::vector<std::string>& aliases = {});

// The pass names of a preset: each pass's alias ("" if none), each lookup texture's name.
std::vector<std::string> passAliases(const Preset& preset);
std::vector<std::string> lookupNames(const Preset& preset);

}  // namespace cgvk::preset
