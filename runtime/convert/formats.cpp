// The formats' files; see formats.h.
#include "convert/formats.h"

#include <charconv>
#include <sstream>

namespace cgvk::convert {
namespace {

std::string number(float v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// The GLSL of a stage without its #version line: the file has one, first.
std::string withoutVersion(const std::string& glsl) {
  if (glsl.rfind("#version", 0) != 0) return glsl;
  size_t nl = glsl.find('\n');
  return nl == std::string::npos ? std::string() : glsl.substr(nl + 1);
}

// std140 packs best with the matrices and vectors first.
int rank(const HostValue& v) { return v.matrix ? 0 : v.type == "vec4" ? 1 : v.type == "vec2" ? 2 : 3; }

}  // namespace

std::string slangDeclarations(const std::vector<HostValue>& values) {
  if (values.empty()) return "";
  std::string s = "layout(std140, set = 0, binding = 0) uniform UBO\n{\n";
  for (int r = 0; r < 4; ++r)
    for (const HostValue& v : values)
      if (rank(v) == r) s += "    " + v.type + " " + v.name + ";\n";
  return s + "} global;\n";
}

std::string glslDeclarations(const std::vector<HostValue>& values) {
  std::string s;
  for (const HostValue& v : values) s += "uniform " + v.type + " " + v.name + ";\n";
  return s;
}

std::string passFileText(Format format, const PassFile& file, const PassText& text) {
  const bool slang = format == Format::Slang;
  std::string s = slang ? "#version 450\n" : "#version 330\n";
  s += "// " + file.source + ", converted by cgvk-convert (" + (slang ? "libretro slang" : "RetroArch GLSL") + ")\n";
  if (slang && !file.alias.empty()) s += "#pragma name " + file.alias + "\n";
  for (const preset::Parameter& p : file.parameters)
    s += "#pragma parameter " + p.name + " \"" + p.label + "\" " + number(p.initial) + " " + number(p.minimum) + " " +
         number(p.maximum) + " " + number(p.step) + "\n";
  if (slang && file.floatFramebuffer) s += "#pragma format R32G32B32A32_SFLOAT\n";
  else if (slang && file.srgbFramebuffer) s += "#pragma format R8G8B8A8_SRGB\n";
  if (slang) {
    s += "\n#pragma stage vertex\n" + withoutVersion(text.vertex);
    s += "\n#pragma stage fragment\n" + withoutVersion(text.fragment);
  } else {
    s += "\n#if defined(VERTEX)\n" + withoutVersion(text.vertex);
    s += "\n#elif defined(FRAGMENT)\n" + withoutVersion(text.fragment);
    s += "#endif\n";
  }
  return s;
}

std::string presetText(const preset::Preset& p, const std::vector<std::string>& shaders,
                       const std::vector<std::string>& textures) {
  using preset::ScaleType;
  auto scaleType = [](ScaleType t) { return t == ScaleType::Source ? "source" : t == ScaleType::Viewport ? "viewport" : "absolute"; };
  auto wrap = [](Wrap w) {
    switch (w) {
      case Wrap::ClampToEdge: return "clamp_to_edge";
      case Wrap::Repeat: return "repeat";
      case Wrap::MirroredRepeat: return "mirrored_repeat";
      default: return "clamp_to_border";
    }
  };
  auto scale = [](const preset::AxisScale& a) {
    return a.type == ScaleType::Absolute ? std::to_string(a.size) : number(a.scale);
  };
  std::ostringstream o;
  o << "shaders = " << p.passes.size() << "\n";
  for (size_t i = 0; i < p.passes.size(); ++i) {
    const preset::Pass& pass = p.passes[i];
    const std::string n = std::to_string(i);
    o << "\nshader" << n << " = \"" << shaders[i] << "\"\n";
    if (pass.filterLinear) o << "filter_linear" << n << " = " << (*pass.filterLinear ? "true" : "false") << "\n";
    o << "wrap_mode" << n << " = " << wrap(pass.wrap) << "\n";
    if (pass.floatFramebuffer) o << "float_framebuffer" << n << " = true\n";
    if (pass.srgbFramebuffer) o << "srgb_framebuffer" << n << " = true\n";
    if (pass.mipmapInput) o << "mipmap_input" << n << " = true\n";
    if (pass.frameCountMod) o << "frame_count_mod" << n << " = " << pass.frameCountMod << "\n";
    if (!pass.alias.empty()) o << "alias" << n << " = \"" << pass.alias << "\"\n";
    if (!pass.scaled) continue;
    if (pass.x.type == pass.y.type) o << "scale_type" << n << " = " << scaleType(pass.x.type) << "\n";
    else o << "scale_type_x" << n << " = " << scaleType(pass.x.type) << "\nscale_type_y" << n << " = " << scaleType(pass.y.type) << "\n";
    if (scale(pass.x) == scale(pass.y)) o << "scale" << n << " = " << scale(pass.x) << "\n";
    else o << "scale_x" << n << " = " << scale(pass.x) << "\nscale_y" << n << " = " << scale(pass.y) << "\n";
  }
  if (!p.textures.empty()) {
    o << "\ntextures = \"";
    for (size_t i = 0; i < p.textures.size(); ++i) o << (i ? ";" : "") << p.textures[i].name;
    o << "\"\n";
    for (size_t i = 0; i < p.textures.size(); ++i) {
      const preset::LookupTexture& t = p.textures[i];
      o << t.name << " = \"" << textures[i] << "\"\n";
      o << t.name << "_linear = " << (t.linear ? "true" : "false") << "\n";
      o << t.name << "_wrap_mode = " << wrap(t.wrap) << "\n";
      if (t.mipmap) o << t.name << "_mipmap = true\n";
    }
  }
  if (!p.parameters.empty()) {
    o << "\nparameters = \"";
    for (size_t i = 0; i < p.parameters.size(); ++i) o << (i ? ";" : "") << p.parameters[i].name;
    o << "\"\n";
    for (const preset::ParameterValue& v : p.parameters) o << v.name << " = " << number(v.value) << "\n";
  }
  return o.str();
}

}  // namespace cgvk::convert
