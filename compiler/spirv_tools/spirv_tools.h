// Back ends: the only code that touches SPIRV-Tools and SPIRV-Cross.
//
// Every function takes a finished SPIR-V module, reports failure through its
// return value and a one-line `message`, and never throws or aborts, whatever
// the words it is given (a truncated or corrupted module included).
//
//   std::string msg;
//   if (!spirv_tools::validate(words, spirv_tools::TargetEnv::Vulkan1_0, &msg)) ...
//   if (!spirv_tools::optimize(words, 2, spirv_tools::TargetEnv::Vulkan1_0, &msg)) ...
//   std::string glsl;
//   spirv_tools::crossCompile(words, {spirv_tools::CrossTarget::Glsl}, nullptr, &glsl, &msg);
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cgvk/reflection.h"

namespace cgvk::spirv_tools {

// The Vulkan version a module is validated and optimized for (`-po target-env=`).
enum class TargetEnv : uint8_t { Vulkan1_0, Vulkan1_1, Vulkan1_2, Vulkan1_3 };

// "vulkan1.0".."vulkan1.3"; nullopt for anything else.
std::optional<TargetEnv> parseTargetEnv(std::string_view name);
const char* targetEnvName(TargetEnv env);

// spirv-val with the options glslang uses for Vulkan modules: standard
// (std140/std430) block layout rules, no relaxed or scalar layouts.
bool validate(const std::vector<uint32_t>& spirv, TargetEnv env, std::string* message);

// Highest level optimize() accepts.
constexpr int kMaxOptimizationLevel = 3;

// -O3 unrolls every loop whose trip count is a constant, however long; a
// loop of 10,000 iterations would multiply the module by as much. When the
// result is more than this many times its input's size, -O3 gives -O2's.
constexpr size_t kMaxUnrollGrowth = 8;

// Runs the spirv-opt pipeline of `level` (0..3, see spirv_tools.cpp) in
// place. The input is validated first and the result afterwards; on failure
// `spirv` is left as it was.
bool optimize(std::vector<uint32_t>& spirv, int level, TargetEnv env, std::string* message);

// optimize() for a module that has just passed validate() for `env`: skips
// validating the input again (each spirv-val run costs as much as the whole
// front end on a small program); the result is still validated.
bool optimizeValidated(std::vector<uint32_t>& spirv, int level, TargetEnv env, std::string* message);

// What compile() runs after lowering: validates the front end's module and
// optimizes it at `level` (0..3). A straight-line module at -O1 (every
// function one block, no calls, no local read back) gets cgvk's own passes
// instead of spirv-opt's and is validated once, after them. On failure
// `invalidInput` says whether the front end's module itself was invalid.
bool validateAndOptimize(std::vector<uint32_t>& spirv, int level, TargetEnv env, std::string* message,
                         bool* invalidInput);

// validateAndOptimize() without spirv-val (CompileOptions::validate off):
// the front end's module is trusted, and so is the optimizer's.
bool optimizeUnvalidated(std::vector<uint32_t>& spirv, int level, TargetEnv env, std::string* message);

// -O1's passes for a straight-line module (straight_line.cpp):
// forwards members of composites the module constructs, fuses multiply-adds
// into Fma as spirv-opt does, and removes dead values, stores to locals
// nothing reads, and the declarations left unused. Returns false, leaving
// the words as they were, when they do not parse as a module.
bool simplifyStraightLine(std::vector<uint32_t>& spirv);

// spirv-dis text with friendly names and indented operands, as spirv-dis
// prints it by default. Empty, with `message` set, when the words are not a
// module the disassembler can read.
std::string disassemble(const std::vector<uint32_t>& spirv, std::string* message = nullptr);

// Cross-compilation through SPIRV-Cross.
enum class CrossTarget : uint8_t { Glsl, Hlsl, Msl };

struct CrossOptions {
  CrossTarget target = CrossTarget::Glsl;
  uint32_t glslVersion = 450;  // 110..460 desktop, 100/300/310/320 with glslEs
  bool glslEs = false;
  uint32_t hlslShaderModel = 50;  // 30, 40, 41, 50, 51, 60..
  uint32_t mslMajor = 2, mslMinor = 0;
};

// Translates `spirv` to source text for `options.target`. With a reflection,
// HLSL inputs and outputs carry the program's Cg semantics (POSITION stays
// SV_Position), which SPIRV-Cross would otherwise name TEXCOORD<location>.
bool crossCompile(const std::vector<uint32_t>& spirv, const CrossOptions& options, const Reflection* reflection,
                  std::string* text, std::string* message);

// Makes each of `variables` (module-scope variable ids) a Private variable:
// it and every access chain into it take Private pointer types, its
// Location, Binding, DescriptorSet and Component decorations and its
// block's Block decoration go, and the entry points no longer list it.
// False, with `message` set and the words unchanged, for a module it cannot
// rewrite (a pointer into such a variable passed to a function).
bool makePrivate(std::vector<uint32_t>& spirv, const std::vector<uint32_t>& variables, std::string* message);

// Replaces every use of variable `from` by variable `into` (of the same
// type) and removes `from`: two samplers that a host binds to one texture.
bool mergeVariable(std::vector<uint32_t>& spirv, uint32_t from, uint32_t into, std::string* message);

// A host that declares a program's interface itself, as libretro's slang
// and GLSL shader formats do (runtime/convert/): the program's uniform
// block becomes a private global that `prologue` fills, at the start of
// main, from the host's own uniforms in `declarations`.
struct HostInterface {
  bool vulkan = true;  // Vulkan GLSL (a slang stage), else OpenGL GLSL
  uint32_t glslVersion = 450;
  // Inter-stage varyings keep their Cg locations (layout(location = N), with
  // ARB_separate_shader_objects before GLSL 4.10): OpenGL then matches them
  // by location, which a geometry program's inputs need (they cannot take
  // the names of the vertex program's outputs, which its outputs have).
  bool varyingLocations = false;
  struct Name {
    uint32_t location = 0;   // the Cg program's location
    std::string name;        // the host's name
    int32_t newLocation = -1;  // -1: no location
  };
  // Vertex inputs the host feeds; every other vertex input becomes private.
  std::vector<Name> inputs;
  // Fragment outputs, renamed.
  std::vector<Name> outputs;
  struct SamplerName {
    uint32_t binding = 0;  // the Cg program's binding
    std::string name;
    int32_t newBinding = -1;  // -1: no binding
  };
  std::vector<SamplerName> samplers;
  // GLSL after the #version and #extension lines.
  std::string declarations;
  // Statements at the start of main: `@PATH@` stands for the uniform of the
  // Cg path PATH ("IN.video_size", "modelViewProj") and `@in:L@` for the
  // private variable of vertex input location L.
  std::string prologue;
};

// What of its interface a module still uses after optimization: the
// members of the uniform block it reads (a leaf's path starts with one of
// them: "IN" for "IN.video_size") and the locations of its inputs.
struct InterfaceUse {
  std::vector<std::string> uniformRoots;
  std::vector<uint32_t> inputLocations;
};
InterfaceUse interfaceUse(const std::vector<uint32_t>& spirv, const Reflection& reflection);

// The program as GLSL for such a host. False, with `message` naming the
// construct, for what the host cannot hold (Cg buffers, a placeholder
// naming no uniform, an interface the rewrite cannot reach).
bool crossCompileForHost(const std::vector<uint32_t>& spirv, const Reflection& reflection, const HostInterface& host,
                         std::string* text, std::string* message);

}  // namespace cgvk::spirv_tools
