// Binding a pass's names; see bindings.h.
#include "preset/bindings.h"

#include "cgvk/runtime.h"
#include "cgvk/semantics.h"

namespace cgvk::preset {
namespace {

using UW = UniformBinding::What;

// The members of IN and of the texture structs, and what each one is.
struct MemberName {
  std::string_view name;
  UW what;
  bool inOnly;  // only IN has it
};
constexpr MemberName kMembers[] = {
    {"video_size", UW::VideoSize, false},     {"texture_size", UW::TextureSize, false},
    {"output_size", UW::OutputSize, false},   {"frame_count", UW::FrameCount, true},
    {"frame_direction", UW::FrameDirection, true},
};

// The vertex inputs RetroArch's Cg driver feeds by semantic (any spelling
// of it: canonicalSemantic).
struct InputRole {
  std::string_view semantic;
  InputBinding::What what;
};
constexpr InputRole kInputRoles[] = {
    {"POSITION", InputBinding::What::Position},
    {"TEXCOORD0", InputBinding::What::TexCoord},
    {"TEXCOORD1", InputBinding::What::LutTexCoord},
    {"COLOR0", InputBinding::What::Color},
};

bool bindUniform(const UniformMember& m, uint32_t pass, const std::vector<std::string>& aliases,
                 const std::vector<Parameter>& parameters, UniformBinding& b) {
  b.member = m;
  if (m.path == "modelViewProj" || m.path == "IN.mvp_matrix") {
    b.what = UW::ModelViewProj;
    return true;
  }
  for (uint32_t i = 0; i < parameters.size(); ++i) {
    if (parameters[i].name != m.path) continue;
    b.what = UW::Parameter;
    b.index = i;
    return true;
  }
  auto split = splitMember(m.path);
  if (!split) return false;
  auto texture = resolveTextureName(split->owner, pass, aliases);
  if (split->owner != "IN" && !texture) return false;
  for (const MemberName& k : kMembers) {
    if (k.name != split->member || (k.inOnly && texture)) continue;
    b.what = k.what;
    b.ofPass = !texture;
    if (texture) b.texture = *texture;
    return true;
  }
  return false;
}

UniformMember asMember(const Varying& v) {
  UniformMember m;
  m.path = v.name;
  m.type = v.type;
  return m;
}

std::string passName(uint32_t pass) { return "pass " + std::to_string(pass); }

}  // namespace

PassBindings bindPass(const Reflection& vertex, const Reflection& fragment, uint32_t pass,
                      const std::vector<std::string>& aliases, const std::vector<std::string>& lookups,
                      const std::vector<Parameter>& parameters) {
  PassBindings out;
  std::vector<std::string> seen;
  auto once = [&seen](const std::string& path) {
    for (const std::string& s : seen)
      if (s == path) return false;
    seen.push_back(path);
    return true;
  };

  for (const Reflection* r : {&vertex, &fragment}) {
    for (const UniformMember& m : r->uniforms) {
      if (!once("u:" + m.path)) continue;
      UniformBinding b;
      if (bindUniform(m, pass, aliases, parameters, b)) {
        out.uniforms.push_back(std::move(b));
      } else {
        out.warnings.push_back(passName(pass) + ": uniform '" + m.path +
                               "' is not a libretro input or a parameter; it keeps its initial value");
      }
    }
  }

  bool haveSource = false;
  std::string sourcePath;
  for (const Reflection* r : {&fragment, &vertex}) {
    for (const Sampler& smp : r->samplers) {
      if (!once("s:" + smp.path)) continue;
      SamplerBinding b;
      b.path = smp.path;
      auto split = splitMember(smp.path);
      std::optional<TextureRef> texture;
      if (split && split->member == "texture") texture = resolveTextureName(split->owner, pass, aliases);
      bool lookup = false;
      for (uint32_t i = 0; i < lookups.size() && !texture && !lookup; ++i) {
        if (lookups[i] != smp.path) continue;
        b.what = SamplerBinding::What::Lookup;
        b.lookup = i;
        lookup = true;
      }
      if (texture) {
        b.what = SamplerBinding::What::Texture;
        b.texture = *texture;
      } else if (!lookup) {
        // The first other sampler is the input (`decal : TEXUNIT0`, or IN.texture); a further one most
        // likely names TEXUNIT0 again (the reflection does not say), so it reads the input too.
        if (haveSource)
          out.warnings.push_back(passName(pass) + ": sampler '" + smp.path + "' is neither a libretro texture "
                                 "(ORIG.texture, PASS1.texture, ...) nor a lookup texture; it reads the pass's input, "
                                 "as '" + sourcePath + "' does");
        b.what = SamplerBinding::What::Source;
        if (!haveSource) sourcePath = smp.path;
        haveSource = true;
      }
      out.samplers.push_back(std::move(b));
    }
  }

  for (const Varying& v : vertex.inputs) {
    if (v.location < 0) continue;  // a built-in
    InputBinding b;
    b.name = v.name;
    b.components = v.type.components();
    auto split = splitMember(v.name);
    auto texture = split && split->member == "tex_coord" ? resolveTextureName(split->owner, pass, aliases) : std::nullopt;
    if (v.name == "IN.vertex_coord") {
      b.what = InputBinding::What::Position;
    } else if (v.name == "IN.tex_coord") {
      b.what = InputBinding::What::TexCoord;
    } else if (texture) {
      b.what = InputBinding::What::TexCoord;
      b.value.ofPass = false;
      b.value.texture = *texture;
    } else if (bindUniform(asMember(v), pass, aliases, {}, b.value) && b.value.what != UW::ModelViewProj) {
      b.what = InputBinding::What::Constant;
    } else {
      const std::string semantic = canonicalSemantic(v.semantic);
      for (const InputRole& role : kInputRoles)
        if (semantic == canonicalSemantic(role.semantic)) b.what = role.what;
    }
    out.inputs.push_back(std::move(b));
  }
  return out;
}

}  // namespace cgvk::preset
