// libretro's names for what a pass reads (preset/bindings.h), as the two
// host formats spell them: libretro's slang semantics (the slang-shaders
// README: SourceSize, OriginalHistory1, PassOutputSize0, ...) and the uniform
// and attribute names of RetroArch's GLSL driver (InputSize, OrigTexture,
// Pass1TexCoord, ...).
#pragma once

#include <cstdint>
#include <string>

#include "convert/convert.h"
#include "preset/bindings.h"

namespace cgvk::convert {

// A value the host supplies: declared once per stage (a member of the slang
// UBO, a GLSL uniform) and read as `expr`, of `components` components.
struct HostValue {
  std::string name;  // "SourceSize", "InputSize", "MVP", "FrameCount", a parameter
  std::string type;  // its GLSL type: "vec4", "vec2", "mat4", "uint", "int", "float"
  std::string expr;  // the Cg value from it: "global.SourceSize.xy", "float(FrameCount)"
  uint32_t components = 1;
  bool matrix = false;
};

HostValue hostValue(Format format, const preset::UniformBinding& binding);

// The name a sampler takes: Source / Texture, Original / OrigTexture, a
// lookup texture's own name, ...
std::string samplerName(Format format, const preset::SamplerBinding& binding);

// The GLSL driver's attribute for a texture's coordinates: TexCoord for the
// pass's input, OrigTexCoord, Prev1TexCoord, Pass2TexCoord, ...
std::string glslTexCoordName(const preset::TextureRef* texture);

}  // namespace cgvk::convert
