// The hosts' names for libretro's values; see host_names.h.
#include "convert/host_names.h"

namespace cgvk::convert {
namespace {

using preset::TextureRef;
using UW = preset::UniformBinding::What;

// slang: Original, OriginalHistory1.., PassOutput0.., and its vec4 size,
// the number after "Size": OriginalSize, OriginalHistorySize1, PassOutputSize0.
std::string slangTexture(const TextureRef& t, const char* suffix = "") {
  switch (t.kind) {
    case TextureRef::Kind::Original: return std::string("Original") + suffix;
    case TextureRef::Kind::Previous: return "OriginalHistory" + std::string(suffix) + std::to_string(t.index + 1);
    case TextureRef::Kind::PassOutput: return "PassOutput" + std::string(suffix) + std::to_string(t.index);
  }
  return "Original";
}

// GLSL: the prefix of a texture's uniforms (OrigTexture, Prev1InputSize, Pass2TextureSize).
std::string glslPrefix(const TextureRef& t) {
  switch (t.kind) {
    case TextureRef::Kind::Original: return "Orig";
    case TextureRef::Kind::Previous: return t.index == 0 ? "Prev" : "Prev" + std::to_string(t.index);
    case TextureRef::Kind::PassOutput: return "Pass" + std::to_string(t.index + 1);
  }
  return "Orig";
}

HostValue slangValue(const preset::UniformBinding& b) {
  switch (b.what) {
    case UW::ModelViewProj: return {"MVP", "mat4", "transpose(global.MVP)", 16, true};
    case UW::FrameCount: return {"FrameCount", "uint", "float(global.FrameCount)", 1};
    case UW::FrameDirection: return {"FrameDirection", "int", "float(global.FrameDirection)", 1};
    case UW::Parameter: return {b.member.path, "float", "global." + b.member.path, 1};
    case UW::VideoSize:
    case UW::TextureSize:
    case UW::OutputSize: break;
  }
  // A slang texture is as large as its picture: its video and texture sizes agree.
  std::string name = b.ofPass ? (b.what == UW::OutputSize ? "OutputSize" : "SourceSize") : slangTexture(b.texture, "Size");
  return {name, "vec4", "global." + name + ".xy", 2};
}

HostValue glslValue(const preset::UniformBinding& b) {
  switch (b.what) {
    case UW::ModelViewProj: return {"MVPMatrix", "mat4", "transpose(MVPMatrix)", 16, true};
    case UW::FrameCount: return {"FrameCount", "int", "float(FrameCount)", 1};
    case UW::FrameDirection: return {"FrameDirection", "int", "float(FrameDirection)", 1};
    case UW::Parameter: return {b.member.path, "float", b.member.path, 1};
    case UW::VideoSize:
    case UW::TextureSize:
    case UW::OutputSize: break;
  }
  std::string name;
  if (b.ofPass) name = b.what == UW::VideoSize ? "InputSize" : b.what == UW::TextureSize ? "TextureSize" : "OutputSize";
  else name = glslPrefix(b.texture) + (b.what == UW::TextureSize ? "TextureSize" : "InputSize");
  return {name, "vec2", name, 2};
}

}  // namespace

HostValue hostValue(Format format, const preset::UniformBinding& binding) {
  return format == Format::Slang ? slangValue(binding) : glslValue(binding);
}

std::string samplerName(Format format, const preset::SamplerBinding& b) {
  using SW = preset::SamplerBinding::What;
  if (b.what == SW::Lookup) return b.path;
  if (b.what == SW::Source) return format == Format::Slang ? "Source" : "Texture";
  return format == Format::Slang ? slangTexture(b.texture) : glslPrefix(b.texture) + "Texture";
}

std::string glslTexCoordName(const preset::TextureRef* texture) {
  return texture ? glslPrefix(*texture) + "TexCoord" : "TexCoord";
}

}  // namespace cgvk::convert
