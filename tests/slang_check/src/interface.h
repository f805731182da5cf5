// The interface rules RetroArch's slang_reflection.cpp applies to a pass's
// two SPIR-V modules (vertex inputs, the fragment output, one UBO and one
// push-constant block, every member and sampler a known semantic), and the
// rules of the spec RetroArch leaves to the driver (varyings link by
// location and type, bindings explicit and unique, the output's type
// matches the format). Reflection is SPIRV-Cross's, as in RetroArch.
#pragma once

#include "issues.h"
#include "semantics.h"
#include "target.h"

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace slang_check {

// RetroArch's SLANG_NUM_BINDINGS: bindings 0..15.
inline constexpr unsigned kMaxBindings = 16;
// Vulkan's minimum maxPushConstantsSize, which RetroArch holds shaders to.
inline constexpr size_t kMaxPushBytes = 128;

struct PassContext {
  unsigned pass = 0;       // this pass's index in the preset
  unsigned passCount = 1;  // the preset's passes
  unsigned lutCount = 0;   // the preset's lookup textures
  const PresetNames* names = nullptr;  // aliases of passes 0..pass, and the lookup textures
  std::set<std::string> parameters;    // every #pragma parameter of the preset
  Target target = Target::RetroArch1_14;
  std::string format = "R8G8B8A8_UNORM";  // the pass's render target format
};

struct BlockSummary {
  bool present = false;
  size_t size = 0;       // the larger of the two stages' declared sizes
  unsigned binding = 0;  // UBO only
};

struct SamplerSummary {
  std::string name;
  unsigned binding = 0;
  std::string meaning;  // "Source", "PassOutput0", "User1"
};

struct UniformSummary {
  std::string name;
  std::string block;  // "ubo" or "push"
  size_t offset = 0;
  std::string meaning;  // "MVP", "SourceSize", "parameter"
};

struct InterfaceSummary {
  unsigned vertexInputs = 0, vertexOutputs = 0, fragmentInputs = 0, fragmentOutputs = 0;
  BlockSummary ubo, push;
  std::vector<SamplerSummary> samplers;
  std::vector<UniformSummary> uniforms;  // the members the stages use
};

InterfaceSummary checkInterface(const std::vector<uint32_t>& vertex, const std::vector<uint32_t>& fragment,
                                const PassContext& context, Issues& issues);

}  // namespace slang_check
