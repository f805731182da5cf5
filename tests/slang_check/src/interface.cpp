#include "interface.h"

#include "pragmas.h"

#include <spirv_cross/spirv_cross.hpp>

#include <algorithm>
#include <map>
#include <optional>

namespace slang_check {
namespace {

using spirv_cross::Compiler;
using spirv_cross::Resource;
using spirv_cross::SPIRType;

struct StageReflection {
  const char* name;
  Compiler& compiler;
  spirv_cross::ShaderResources resources;
};

// GLSL's spelling: float, vec2, ivec3, uvec4, mat4, mat2x3, vec4[2].
std::string typeName(const SPIRType& type) {
  std::string scalar, prefix;
  switch (type.basetype) {
    case SPIRType::Float: scalar = "float"; break;
    case SPIRType::Half: scalar = "float16_t"; prefix = "f16"; break;
    case SPIRType::Double: scalar = "double"; prefix = "d"; break;
    case SPIRType::Int: scalar = "int"; prefix = "i"; break;
    case SPIRType::UInt: scalar = "uint"; prefix = "u"; break;
    case SPIRType::Boolean: scalar = "bool"; prefix = "b"; break;
    case SPIRType::Struct: scalar = "struct"; break;
    default: scalar = "?"; break;
  }
  std::string name = scalar;
  if (type.columns > 1)
    name = prefix + "mat" + std::to_string(type.columns) +
           (type.columns == type.vecsize ? "" : "x" + std::to_string(type.vecsize));
  else if (type.vecsize > 1)
    name = prefix + "vec" + std::to_string(type.vecsize);
  for (auto size : type.array) name += "[" + std::to_string(size) + "]";
  return name;
}

bool sameType(const SPIRType& a, const SPIRType& b) {
  return a.basetype == b.basetype && a.vecsize == b.vecsize && a.columns == b.columns && a.width == b.width &&
         std::vector<uint32_t>(a.array.begin(), a.array.end()) == std::vector<uint32_t>(b.array.begin(), b.array.end());
}

unsigned locationCount(const SPIRType& type) {
  unsigned perColumn = (type.width == 64 && type.vecsize > 2) ? 2 : 1;
  unsigned count = std::max(1u, type.columns) * perColumn;
  for (auto size : type.array) count *= std::max(1u, uint32_t(size));
  return count;
}

std::optional<UniformType> uniformType(const SPIRType& type) {
  if (!type.array.empty()) return std::nullopt;
  ScalarKind kind;
  if (type.basetype == SPIRType::Float) kind = ScalarKind::Float;
  else if (type.basetype == SPIRType::Int) kind = ScalarKind::Int;
  else if (type.basetype == SPIRType::UInt) kind = ScalarKind::UInt;
  else return std::nullopt;
  return UniformType{kind, type.vecsize, type.columns};
}

// Resource types RetroArch rejects ("Invalid resource type detected"), and
// separate images and samplers, which it never binds.
void checkResourceTypes(const StageReflection& s, Issues& issues) {
  auto reject = [&](const spirv_cross::SmallVector<Resource>& list, const char* what) {
    for (const Resource& r : list)
      issues.error("resource-type", std::string(s.name) + " stage: '" + r.name + "' is " + what +
                                        "; slang shaders may use only sampler2D, one uniform block and one push "
                                        "constant block");
  };
  reject(s.resources.storage_buffers, "a storage buffer");
  reject(s.resources.subpass_inputs, "a subpass input");
  reject(s.resources.storage_images, "a storage image");
  reject(s.resources.atomic_counters, "an atomic counter");
  reject(s.resources.separate_images, "a separate texture (not a combined sampler2D)");
  reject(s.resources.separate_samplers, "a separate sampler (not a combined sampler2D)");
}

void checkVertexInputs(const StageReflection& v, Issues& issues) {
  const auto& inputs = v.resources.stage_inputs;
  unsigned mask = 0;
  bool misplaced = false;
  for (const Resource& r : inputs) {
    unsigned location = v.compiler.get_decoration(r.id, spv::DecorationLocation);
    misplaced |= location > 1;
    if (location > 1)
      issues.error("vertex-input-location", "vertex input '" + r.name + "' is at location " +
                                                std::to_string(location) +
                                                "; RetroArch provides only location 0 (Position) and 1 (TexCoord)");
    else mask |= 1u << location;
  }
  if (mask != 3u || (inputs.size() != 2 && !misplaced)) {
    std::string list;
    for (const Resource& r : inputs)
      list += (list.empty() ? "" : ", ") + r.name + "@" +
              std::to_string(v.compiler.get_decoration(r.id, spv::DecorationLocation));
    issues.error("vertex-input-count", "the vertex stage has " + std::to_string(inputs.size()) + " input(s)" +
                                           (list.empty() ? "" : " (" + list + ")") +
                                           "; RetroArch requires exactly two, at locations 0 and 1");
  }
}

void checkFragmentOutput(const StageReflection& f, const PassContext& context, Issues& issues) {
  const auto& outputs = f.resources.stage_outputs;
  if (outputs.size() != 1) {
    std::string list;
    for (const Resource& r : outputs)
      list += (list.empty() ? "" : ", ") + r.name + "@" +
              std::to_string(f.compiler.get_decoration(r.id, spv::DecorationLocation));
    issues.error("fragment-output-count", "the fragment stage has " + std::to_string(outputs.size()) +
                                              " output(s)" + (list.empty() ? "" : " (" + list + ")") +
                                              "; RetroArch requires exactly one, at location 0");
    return;
  }
  const Resource& out = outputs[0];
  unsigned location = f.compiler.get_decoration(out.id, spv::DecorationLocation);
  if (location != 0)
    issues.error("fragment-output-location", "fragment output '" + out.name + "' is at location " +
                                                 std::to_string(location) + "; the render target is location 0");
  std::optional<FormatKind> kind = formatKind(context.format);
  if (!kind) return;
  const SPIRType& type = f.compiler.get_type(out.type_id);
  FormatKind have = type.basetype == SPIRType::Int    ? FormatKind::SInt
                    : type.basetype == SPIRType::UInt ? FormatKind::UInt
                                                      : FormatKind::Float;
  if (have != *kind) {
    const char* want = *kind == FormatKind::Float ? "a float" : *kind == FormatKind::UInt ? "a uint" : "an int";
    issues.error("fragment-output-type", "fragment output '" + out.name + "' is " + typeName(type) +
                                             ", but the format " + context.format + " needs " + want + " output");
  }
}

// Varyings link by location: each fragment input must be a vertex output
// at the same location, of the same type. An input the fragment stage
// never reads only draws a warning: drivers ignore it, though Vulkan's
// interface rules (and its validation layer) do not.
void checkVaryings(const StageReflection& v, const StageReflection& f, Issues& issues) {
  auto active = f.compiler.get_active_interface_variables();
  struct Out {
    const Resource* r;
    unsigned first, count;
  };
  std::vector<Out> outs;
  for (const Resource& r : v.resources.stage_outputs)
    outs.push_back({&r, v.compiler.get_decoration(r.id, spv::DecorationLocation),
                    locationCount(v.compiler.get_type(r.type_id))});
  for (const Resource& in : f.resources.stage_inputs) {
    unsigned location = f.compiler.get_decoration(in.id, spv::DecorationLocation);
    const SPIRType& inType = f.compiler.get_type(in.type_id);
    auto it = std::find_if(outs.begin(), outs.end(),
                           [&](const Out& o) { return location >= o.first && location < o.first + o.count; });
    bool used = active.count(in.id) != 0;
    std::string problem;
    if (it == outs.end()) {
      problem = "fragment input '" + in.name + "' at location " + std::to_string(location) +
                " is not written by the vertex stage";
    } else {
      const SPIRType& outType = v.compiler.get_type(it->r->type_id);
      if (it->first != location || !sameType(inType, outType))
        problem = "fragment input '" + in.name + "' (" + typeName(inType) + " at location " + std::to_string(location) +
                  ") does not match vertex output '" + it->r->name + "' (" + typeName(outType) + " at location " +
                  std::to_string(it->first) + ")";
    }
    if (problem.empty()) continue;
    if (used) issues.error(it == outs.end() ? "varying-missing" : "varying-type", problem);
    else issues.warning("varying-unused", problem + ", but the fragment stage never reads it");
  }
}

struct Block {
  const StageReflection* stage = nullptr;
  const Resource* resource = nullptr;
};

// What a block member means to RetroArch, in its lookup order: a
// parameter, a built-in uniform, a size uniform of a preset name, a size
// uniform of a built-in texture name.
struct Meaning {
  std::string key;        // the semantic RetroArch files the member under
  std::string shown;      // for the summary
  std::optional<UniformType> required;
  std::optional<TextureRef> texture;
  std::string problem;    // unknown, or an index RetroArch reads oddly
  std::string rule;
  bool fromAlias = false;  // named through a pass alias or lookup texture
};

Meaning classifyMember(const std::string& name, const PassContext& context) {
  Meaning m;
  if (context.parameters.count(name)) {
    m.key = "parameter " + name;
    m.shown = "parameter";
    m.required = kFloat;
    return m;
  }
  if (std::optional<BuiltinUniform> b = findBuiltinUniform(name, context.target)) {
    m.key = m.shown = name;
    m.required = b->type;
    return m;
  }
  if (context.names) {
    auto it = context.names->sizes.find(name);
    if (it != context.names->sizes.end()) {
      m.texture = it->second;
      m.fromAlias = true;
      m.key = m.shown = describe(it->second) + " size";
      m.required = kVec4;
      return m;
    }
  }
  NameMatch match = matchTextureSizeName(name);
  if (match.ref) {
    m.texture = match.ref;
    m.key = m.shown = describe(*match.ref) + " size";
    m.required = kVec4;
    if (!match.problem.empty()) {
      m.problem = match.problem;
      m.rule = "semantic-index";
    }
    return m;
  }
  m.rule = "uniform-unknown";
  if (findBuiltinUniform(name, Target::Latest))
    m.problem = "'" + name + "' is a built-in uniform of RetroArch newer than 1.14 (check with --retroarch=latest)";
  else
    m.problem = "'" + name + "' is not a built-in uniform, a texture's size, an alias or lookup texture's size, or "
                "a #pragma parameter of the preset";
  return m;
}

// The feedback of a later pass named through its alias: the Vulkan and
// glcore drivers know every pass's alias, slang_process (the D3D, Metal
// and GL drivers) only those of passes 0..this one.
void warnLaterAlias(const TextureRef& ref, const std::string& what, const PassContext& context, Issues& issues) {
  if (ref.semantic == TextureSemantic::PassFeedback && ref.index > context.pass)
    issues.warning("alias-later-pass", what + " reads " + describe(ref) + " through the alias of pass " +
                                           std::to_string(ref.index) + ": RetroArch's Vulkan and glcore drivers know "
                                           "it, its other drivers only the aliases of passes 0.." +
                                           std::to_string(context.pass) + " (PassFeedback" +
                                           std::to_string(ref.index) + " works everywhere)");
}

// A texture semantic's index must name something that exists: a pass's
// output only for an earlier pass, feedback only for a pass of the preset,
// User# only for a lookup texture of the preset.
void checkTextureRef(const TextureRef& ref, const std::string& what, const PassContext& context, Issues& issues) {
  if (ref.semantic == TextureSemantic::PassOutput && ref.index >= context.pass)
    issues.error("pass-causality", what + " reads " + describe(ref) + ", but this is pass " +
                                       std::to_string(context.pass) + ": a pass reads only earlier passes' output");
  if (ref.semantic == TextureSemantic::PassFeedback && ref.index >= context.passCount)
    issues.error("feedback-range", what + " reads " + describe(ref) + ", but the preset has " +
                                       std::to_string(context.passCount) + " pass(es)");
  if (ref.semantic == TextureSemantic::User && ref.index >= context.lutCount)
    issues.error("user-range", what + " reads " + describe(ref) + ", but the preset has " +
                                   std::to_string(context.lutCount) + " lookup texture(s)");
}

struct Placed {
  std::string name;
  const char* stage;
  size_t offset, size;
};

void checkMembers(const std::vector<Block>& blocks, const char* kind, const PassContext& context,
                  InterfaceSummary& summary, Issues& issues) {
  std::map<std::string, Placed> bySemantic;  // RetroArch's rule: one offset a semantic
  std::vector<Placed> placed;
  for (const Block& b : blocks) {
    const Compiler& c = b.stage->compiler;
    const SPIRType& blockType = c.get_type(b.resource->base_type_id);
    std::set<uint32_t> active;
    for (const auto& range : c.get_active_buffer_ranges(b.resource->id)) active.insert(range.index);
    std::vector<std::string> unusedUnknown;
    for (uint32_t i = 0; i < blockType.member_types.size(); ++i) {
      const std::string& name = c.get_member_name(blockType.self, i);
      const SPIRType& type = c.get_type(blockType.member_types[i]);
      size_t offset = c.type_struct_member_offset(blockType, i);
      size_t size = c.get_declared_struct_member_size(blockType, i);
      std::string what = std::string(kind) + " member '" + name + "' (" + b.stage->name + " stage)";
      Meaning m = classifyMember(name, context);
      bool used = active.count(i) != 0;
      if (!used) {
        if (!m.problem.empty() && m.rule == "uniform-unknown") unusedUnknown.push_back(name);
        continue;
      }
      if (!m.problem.empty()) {
        issues.error(m.rule, what + ": " + m.problem);
        if (m.rule == "uniform-unknown") continue;
      }
      std::optional<UniformType> have = uniformType(type);
      if (m.required && (!have || !(*have == *m.required))) {
        issues.error("uniform-type", what + " is " + typeName(type) + "; RetroArch requires " +
                                         glslTypeName(*m.required) + " for " +
                                         (m.shown == "parameter" ? "a parameter" : m.shown));
      }
      if (m.texture) {
        checkTextureRef(*m.texture, what, context, issues);
        if (m.fromAlias) warnLaterAlias(*m.texture, what, context, issues);
      }
      auto [it, fresh] = bySemantic.emplace(m.key, Placed{name, b.stage->name, offset, size});
      if (!fresh && it->second.offset != offset)
        issues.error("semantic-offset-mismatch", what + " is at offset " + std::to_string(offset) + ", but '" +
                                                     it->second.name + "' (" + it->second.stage + " stage), the same " +
                                                     m.key + ", is at offset " + std::to_string(it->second.offset) +
                                                     "; RetroArch writes one value at one offset");
      if (fresh) {
        for (const Placed& p : placed)
          if (p.name != name && offset < p.offset + p.size && p.offset < offset + size)
            issues.error("block-overlap", what + " (offset " + std::to_string(offset) + ", " + std::to_string(size) +
                                              " bytes) overlaps '" + p.name + "' (" + p.stage + " stage, offset " +
                                              std::to_string(p.offset) + "); both stages share one " + kind);
        placed.push_back({name, b.stage->name, offset, size});
        summary.uniforms.push_back({name, kind, offset, m.shown});
      }
    }
    if (!unusedUnknown.empty()) {
      std::string list;
      for (size_t k = 0; k < unusedUnknown.size() && k < 4; ++k) list += (k ? ", " : "") + unusedUnknown[k];
      if (unusedUnknown.size() > 4) list += ", ...";
      issues.warning("uniform-unused-unknown", std::string(b.stage->name) + " stage: " +
                                                   std::to_string(unusedUnknown.size()) + " " + kind +
                                                   " member(s) that mean nothing to RetroArch (" + list +
                                                   "); it ignores them only because the stage does not use them");
    }
  }
}

void checkBlocks(const StageReflection& v, const StageReflection& f, const PassContext& context,
                 InterfaceSummary& summary, std::set<unsigned>& bindings, Issues& issues) {
  std::vector<Block> ubos, pushes;
  std::optional<unsigned> uboBinding;
  for (const StageReflection* s : {&v, &f}) {
    const auto& ub = s->resources.uniform_buffers;
    if (ub.size() > 1)
      issues.error("ubo-count", std::string(s->name) + " stage has " + std::to_string(ub.size()) +
                                    " uniform blocks ('" + ub[0].name + "', '" + ub[1].name +
                                    "'); RetroArch allows one");
    if (!ub.empty()) {
      const Resource& r = ub[0];
      ubos.push_back({s, &r});
      unsigned set = s->compiler.get_decoration(r.id, spv::DecorationDescriptorSet);
      if (set != 0)
        issues.error("descriptor-set", "uniform block '" + r.name + "' (" + s->name + " stage) is in set " +
                                           std::to_string(set) + "; every resource must be in set 0");
      if (!s->compiler.has_decoration(r.id, spv::DecorationBinding))
        issues.error("binding-missing", "uniform block '" + r.name + "' (" + s->name +
                                            " stage) has no layout(binding = N)");
      unsigned binding = s->compiler.get_decoration(r.id, spv::DecorationBinding);
      if (binding >= kMaxBindings)
        issues.error("binding-range", "uniform block '" + r.name + "' uses binding " + std::to_string(binding) +
                                          "; RetroArch's bindings are 0.." + std::to_string(kMaxBindings - 1));
      if (uboBinding && *uboBinding != binding)
        issues.error("ubo-binding-mismatch", "uniform block '" + r.name + "' is at binding " +
                                                 std::to_string(binding) + " in the fragment stage but " +
                                                 std::to_string(*uboBinding) + " in the vertex stage");
      if (!uboBinding) uboBinding = binding;
      summary.ubo.present = true;
      summary.ubo.binding = *uboBinding;
      summary.ubo.size = std::max(summary.ubo.size, s->compiler.get_declared_struct_size(
                                                        s->compiler.get_type(r.base_type_id)));
    }
    const auto& pc = s->resources.push_constant_buffers;
    if (pc.size() > 1)
      issues.error("push-count", std::string(s->name) + " stage has " + std::to_string(pc.size()) +
                                     " push constant blocks; RetroArch allows one");
    if (!pc.empty()) {
      pushes.push_back({s, &pc[0]});
      summary.push.present = true;
      summary.push.size = std::max(summary.push.size, s->compiler.get_declared_struct_size(
                                                          s->compiler.get_type(pc[0].base_type_id)));
    }
  }
  if (summary.push.size > kMaxPushBytes)
    issues.error("push-size", "the push constant block '" + pushes[0].resource->name + "' is " +
                                  std::to_string(summary.push.size) + " bytes; RetroArch allows at most " +
                                  std::to_string(kMaxPushBytes) + " (move members to the UBO)");
  if (uboBinding) bindings.insert(*uboBinding);
  checkMembers(ubos, "ubo", context, summary, issues);
  checkMembers(pushes, "push", context, summary, issues);
}

void checkSamplers(const StageReflection& v, const StageReflection& f, const PassContext& context,
                   InterfaceSummary& summary, std::set<unsigned>& bindings, Issues& issues) {
  for (const Resource& r : v.resources.sampled_images)
    issues.error("vertex-sampler", "sampler '" + r.name + "' is in the vertex stage; RetroArch allows samplers only "
                                                          "in the fragment stage (declare it after #pragma stage "
                                                          "fragment)");
  std::map<std::string, std::string> meanings;  // semantic -> sampler name
  for (const Resource& r : f.resources.sampled_images) {
    std::string what = "sampler '" + r.name + "'";
    const SPIRType& type = f.compiler.get_type(r.type_id);
    if (type.basetype != SPIRType::SampledImage || type.image.dim != spv::Dim2D || type.image.arrayed ||
        type.image.ms || type.image.depth || !type.array.empty())
      issues.error("sampler-type", what + " is not a plain sampler2D (no arrays, shadow, multisample or other "
                                          "dimensions)");
    unsigned set = f.compiler.get_decoration(r.id, spv::DecorationDescriptorSet);
    if (set != 0)
      issues.error("descriptor-set", what + " is in set " + std::to_string(set) + "; every resource must be in set 0");
    bool explicitBinding = f.compiler.has_decoration(r.id, spv::DecorationBinding);
    unsigned binding = f.compiler.get_decoration(r.id, spv::DecorationBinding);
    if (!explicitBinding) issues.error("binding-missing", what + " has no layout(binding = N)");
    else if (binding >= kMaxBindings)
      issues.error("binding-range", what + " uses binding " + std::to_string(binding) + "; RetroArch's bindings are 0.." +
                                        std::to_string(kMaxBindings - 1));
    else if (!bindings.insert(binding).second)
      issues.error("binding-duplicate", what + " uses binding " + std::to_string(binding) +
                                            ", which another resource of this pass already uses");
    std::optional<TextureRef> ref;
    if (context.names) {
      auto it = context.names->textures.find(r.name);
      if (it != context.names->textures.end()) {
        ref = it->second;
        warnLaterAlias(*ref, what, context, issues);
      }
    }
    if (!ref) {
      NameMatch match = matchTextureName(r.name);
      if (!match.problem.empty()) issues.error("semantic-index", what + ": " + match.problem);
      ref = match.ref;
    }
    if (!ref) {
      issues.error("sampler-unknown", what + " has no meaning to RetroArch: not Source, Original, OriginalHistory#, "
                                             "PassOutput#, PassFeedback#, User#, a pass alias (or its Feedback) of "
                                             "passes 0.." + std::to_string(context.pass) +
                                             ", or a lookup texture of the preset");
      summary.samplers.push_back({r.name, binding, "?"});
      continue;
    }
    checkTextureRef(*ref, what, context, issues);
    auto [it, fresh] = meanings.emplace(describe(*ref), r.name);
    if (!fresh)
      issues.error("semantic-duplicate", what + " and sampler '" + it->second + "' both read " + describe(*ref) +
                                             "; RetroArch binds only one of them");
    summary.samplers.push_back({r.name, binding, describe(*ref)});
  }
}

}  // namespace

InterfaceSummary checkInterface(const std::vector<uint32_t>& vertex, const std::vector<uint32_t>& fragment,
                                const PassContext& context, Issues& issues) {
  InterfaceSummary summary;
  try {
    Compiler vc(vertex);
    Compiler fc(fragment);
    StageReflection v{"vertex", vc, vc.get_shader_resources()};
    StageReflection f{"fragment", fc, fc.get_shader_resources()};
    summary.vertexInputs = unsigned(v.resources.stage_inputs.size());
    summary.vertexOutputs = unsigned(v.resources.stage_outputs.size());
    summary.fragmentInputs = unsigned(f.resources.stage_inputs.size());
    summary.fragmentOutputs = unsigned(f.resources.stage_outputs.size());
    checkResourceTypes(v, issues);
    checkResourceTypes(f, issues);
    checkVertexInputs(v, issues);
    checkFragmentOutput(f, context, issues);
    checkVaryings(v, f, issues);
    std::set<unsigned> bindings;
    checkBlocks(v, f, context, summary, bindings, issues);
    checkSamplers(v, f, context, summary, bindings, issues);
  } catch (const std::exception& e) {
    issues.error("reflection", std::string("SPIRV-Cross cannot reflect the SPIR-V: ") + e.what());
  }
  return summary;
}

}  // namespace slang_check
