// The two formats' files: a pass's shader file (.slang: one file, the
// stages after `#pragma stage`; .glsl: one file, the stages under
// `#if defined(VERTEX)` / `#elif defined(FRAGMENT)`) and the preset
// (.slangp / .glslp: the .cgp's keys with the shaders renamed).
#pragma once

#include <string>
#include <vector>

#include "convert/pass.h"
#include "preset/parameters.h"
#include "preset/preset.h"

namespace cgvk::convert {

// The declarations of the host's values in one stage: the slang UBO at set
// 0, binding 0, or the GLSL driver's uniforms.
std::string slangDeclarations(const std::vector<HostValue>& values);
std::string glslDeclarations(const std::vector<HostValue>& values);

struct PassFile {
  std::string source;  // the Cg file, as the summary and the header name it
  std::string alias;
  bool floatFramebuffer = false, srgbFramebuffer = false;
  std::vector<preset::Parameter> parameters;  // the #pragma parameter lines
};

std::string passFileText(Format format, const PassFile& file, const PassText& text);

// The preset's keys for the host, `shaders[i]` being pass i's file and
// `textures[i]` lookup texture i's path, both relative to the preset.
std::string presetText(const preset::Preset& preset, const std::vector<std::string>& shaders,
                       const std::vector<std::string>& textures);

}  // namespace cgvk::convert
