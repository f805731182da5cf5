// One pass in a host's format: what each stage's interface becomes
// (spirv_tools::HostInterface: the inputs, outputs and samplers the host
// feeds, under its names, and a prologue that fills the program's uniforms
// and other inputs from the host's values) and the GLSL of both stages.
#pragma once

#include <string>
#include <vector>

#include "cgvk/compiler.h"
#include "convert/host_names.h"
#include "preset/bindings.h"
#include "spirv_tools/spirv_tools.h"

namespace cgvk::convert {

struct PassText {
  std::string vertex, fragment;  // each stage's GLSL, as SPIRV-Cross wrote it with the host's interface
  std::vector<HostValue> values;  // what the host supplies, in order, without repeats
  std::vector<std::string> samplers;  // the sampler names, in binding order
  std::vector<std::string> warnings;
};

// `declare` writes the declarations of the host's values for one stage
// (the slang UBO, the GLSL uniforms), the same for both stages. Throws
// ConvertError naming the construct the format cannot hold.
PassText convertPass(Format format, const CompileResult& vertex, const CompileResult& fragment,
                     const preset::PassBindings& bindings,
                     std::string (*declare)(const std::vector<HostValue>& values));

}  // namespace cgvk::convert
