// Modules that cgvk did not compile (cgvk-run --spirv): a SPIR-V file from
// another compiler, glslang say, made ready for the runtime.
//
//   cgvk-run --spirv peer.spv [--reflect peer.json] --job JOB.json
//   cgvk-run V.cg -entry V --fragment-spirv peer.spv [--fragment-reflect peer.json] --job JOB.json --pixels OUT.json
//
// The interface comes from the module itself (program::reflectModule): its
// varyings with their locations, OpNames and, where the module has them,
// HLSL semantics; its uniform block's members by name and offset. With a
// reflection file (the JSON that `cgc -reflect` writes for the program the
// module was made from) varyings take that file's names and semantics by
// location or built-in, and uniforms its paths and defaults, each checked
// against the module's own block: a leaf the module does not have at that
// offset with that shape is an error.
#pragma once

#include <string>
#include <vector>

#include "cgvk/compiler.h"

namespace cgvk::run {

// Reads a SPIR-V binary (a whole number of little-endian words starting with
// the magic number); throws cgvk::Error naming the file.
std::vector<uint32_t> readSpirv(const std::string& path);

// Writes `words` as a SPIR-V binary (--rewritten: the module as cgvk-run
// rewrote it, for spirv-val); throws cgvk::Error naming the file.
void writeSpirv(const std::string& path, const std::vector<uint32_t>& words);

// Reads `cgc -reflect` JSON; throws cgvk::Error naming the file and item.
Reflection readReflection(const std::string& path);

// The module's reflection, overlaid with `given` when there is one.
Reflection reflectExternal(const std::vector<uint32_t>& words, const Reflection* given);

// A vertex module ready for VertexProgram::fromCompiled: its reflection
// (as reflectExternal) and its outputs captured by transform feedback.
CompileResult captureModule(const std::string& spirvPath, const std::string& reflectPath);

// A geometry module (--geometry-spirv) as it is, with its reflection (as
// reflectExternal): its varyings must be at the locations of Cg's semantics
// (a module cgc made, say), since the renderer links by location.
CompileResult geometryModule(const std::string& spirvPath, const std::string& reflectPath);

// A fragment module ready for RenderProgram::fromCompiled beside a vertex
// (or geometry) program with reflection `vertex`: its reflection (as reflectExternal),
// each input with a semantic moved to the location of the vertex output of
// that semantic (another compiler numbers them its own way), each COLORn
// output at location n, and no UserSemantic decorations. An input no vertex output has stays where it is,
// for the renderer's link check to name.
CompileResult fragmentModule(const std::string& spirvPath, const std::string& reflectPath, const Reflection& vertex);

}  // namespace cgvk::run
