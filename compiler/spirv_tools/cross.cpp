// Cross-compilation to GLSL, HLSL and MSL through SPIRV-Cross.
//
// SPIRV-Cross reports errors by throwing spirv_cross::CompilerError and
// assumes a well-formed module, so the module is validated first and every
// exception is turned into a message here.
#include <spirv_cross/spirv_glsl.hpp>
#include <spirv_cross/spirv_hlsl.hpp>
#include <spirv_cross/spirv_msl.hpp>

#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "spirv_tools/cross_names.h"
#include "spirv_tools/spirv_tools.h"

namespace cgvk::spirv_tools {

namespace {

// The varyings of a reflection by Vulkan location (built-ins have none).
std::map<uint32_t, const Varying*> byLocation(const std::vector<Varying>& varyings) {
  std::map<uint32_t, const Varying*> m;
  for (const auto& v : varyings)
    if (v.location >= 0) m.emplace(static_cast<uint32_t>(v.location), &v);
  return m;
}

// The varyings that connect the vertex stage to the fragment stage: a
// geometry program's outputs, which the fragment program reads. (Its inputs
// keep SPIRV-Cross's names: GLSL cannot give an input and an output one
// name, and OpenGL links a geometry program's inputs by location where the
// GLSL version has them.)
const std::vector<Varying>& interStageVaryings(const Reflection& r) {
  return r.stage == Stage::Fragment ? r.inputs : r.outputs;
}

bool outputsLink(const Reflection& r) { return r.stage != Stage::Fragment; }

// Whether the module's entry point is a geometry shader.
bool geometryModule(const std::vector<uint32_t>& spirv) {
  for (size_t at = 5; at < spirv.size();) {
    const uint32_t count = spirv[at] >> 16, op = spirv[at] & 0xffff;
    if (count == 0) break;
    if (op == spv::OpEntryPoint && count >= 2) return spirv[at + 1] == spv::ExecutionModelGeometry;
    at += count;
  }
  return false;
}

}  // namespace

// OpenGL links vertex outputs to fragment inputs by name, where Vulkan uses
// locations. Naming each inter-stage varying after its Cg semantic
// (cg_TEXCOORD0) makes glslv and glslf outputs of separately compiled
// programs link as Cg programs connect: by semantic.
void nameVaryingsBySemantic(spirv_cross::Compiler& c, const Reflection& r) {
  auto semantics = byLocation(interStageVaryings(r));
  auto res = c.get_shader_resources();
  const auto& vars = outputsLink(r) ? res.stage_outputs : res.stage_inputs;
  for (const auto& v : vars) {
    if (!c.has_decoration(v.id, spv::DecorationLocation)) continue;
    auto it = semantics.find(c.get_decoration(v.id, spv::DecorationLocation));
    if (it == semantics.end() || it->second->semantic.empty()) continue;
    if (c.get_type(v.type_id).basetype == spirv_cross::SPIRType::Struct) continue;
    c.set_name(v.id, "cg_" + it->second->semantic);
  }
}

void avoidReservedWords(spirv_cross::Compiler& c, const std::vector<uint32_t>& spirv) {
  static const std::set<std::string, std::less<>> reserved = {
#define CGVK_GLSL_RESERVED(word) #word,
#include "spirv_tools/glsl_reserved.def"
#undef CGVK_GLSL_RESERVED
  };
  // The names are the module's OpName and OpMemberName instructions.
  for (size_t at = 5; at < spirv.size();) {
    const uint32_t count = spirv[at] >> 16, op = spirv[at] & 0xffff;
    if (count == 0) break;
    if (op == spv::OpName && count >= 2) {
      const std::string& name = c.get_name(spirv[at + 1]);
      if (reserved.count(name)) c.set_name(spirv[at + 1], name + "_");
    } else if (op == spv::OpMemberName && count >= 3) {
      const std::string& name = c.get_member_name(spirv[at + 1], spirv[at + 2]);
      if (reserved.count(name)) c.set_member_name(spirv[at + 1], spirv[at + 2], name + "_");
    }
    at += count;
  }
}

namespace {

// Replaces the ` : TEXCOORD<location>` semantics SPIRV-Cross gives
// inter-stage varyings with the Cg semantics of `r`, inside the wrapper
// struct SPIRV-Cross declares for them (SPIRV_Cross_Output for vertex
// programs, SPIRV_Cross_Input for fragment programs). SPIRV-Cross 2021 has no
// remap for these (only add_vertex_attribute_remap for vertex inputs).
std::string applyHlslSemantics(const std::string& hlsl, const Reflection& r) {
  auto semantics = byLocation(interStageVaryings(r));
  const std::string structLine =
      outputsLink(r) ? "struct SPIRV_Cross_Output" : "struct SPIRV_Cross_Input";
  std::istringstream in(hlsl);
  std::string out, line;
  bool inStruct = false;
  while (std::getline(in, line)) {
    if (line == structLine) inStruct = true;
    else if (inStruct && line == "};") inStruct = false;
    else if (inStruct) {
      const std::string tag = " : TEXCOORD";
      size_t at = line.rfind(tag);
      if (at != std::string::npos && line.size() > at + tag.size() && line.back() == ';') {
        std::string digits = line.substr(at + tag.size(), line.size() - 1 - at - tag.size());
        bool numeric = !digits.empty() && digits.size() < 4 &&
                       digits.find_first_not_of("0123456789") == std::string::npos;
        if (numeric) {
          auto it = semantics.find(static_cast<uint32_t>(std::stoul(digits)));
          if (it != semantics.end() && !it->second->semantic.empty())
            line = line.substr(0, at) + " : " + it->second->semantic + ";";
        }
      }
    }
    out += line;
    out += '\n';
  }
  return out;
}

// Gives the SPIR-V entry point the Cg entry's name, so that HLSL and Metal
// functions are called what the program called them (the SPIR-V module may
// name its entry "main", which Metal reserves).
void useCgEntryName(spirv_cross::Compiler& c, const Reflection* r) {
  if (!r || r->entry.empty()) return;
  auto entries = c.get_entry_points_and_stages();
  if (entries.size() != 1 || entries[0].name == r->entry) return;
  c.rename_entry_point(entries[0].name, r->entry, entries[0].execution_model);
  c.set_entry_point(r->entry, entries[0].execution_model);
}

std::string compileGlsl(std::vector<uint32_t> spirv, const CrossOptions& o, const Reflection* r) {
  spirv_cross::CompilerGLSL c(spirv);
  auto opts = c.get_common_options();
  opts.version = o.glslVersion;
  opts.es = o.glslEs;
  opts.vulkan_semantics = false;  // plain OpenGL / OpenGL ES GLSL
  // ES 2.0/3.0 and GLSL before 4.10 cannot put locations on varyings.
  opts.separate_shader_objects = false;
  c.set_common_options(opts);
  if (r) nameVaryingsBySemantic(c, *r);
  avoidReservedWords(c, spirv);
  return c.compile();
}

std::string compileHlsl(std::vector<uint32_t> spirv, const CrossOptions& o, const Reflection* r) {
  spirv_cross::CompilerHLSL c(std::move(spirv));
  auto hopts = c.get_hlsl_options();
  hopts.shader_model = o.hlslShaderModel;
  hopts.use_entry_point_name = true;  // keep the Cg entry's name, as cgc's HLSL profiles did
  // Cg's PSIZE output: Direct3D 10 and later have no point size, so SPIRV-Cross
  // refuses the built-in unless told to drop it (shader model 3.0 keeps PSIZE).
  hopts.point_size_compat = true;
  c.set_hlsl_options(hopts);
  useCgEntryName(c, r);
  if (r) {
    // Vertex inputs: POSITION, NORMAL, TEXCOORD1... instead of TEXCOORD<location>.
    if (r->stage == Stage::Vertex)
      for (const auto& in : r->inputs)
        if (in.location >= 0 && !in.semantic.empty())
          c.add_vertex_attribute_remap({static_cast<uint32_t>(in.location), in.semantic});
    // HLSL links stages by semantic, so varyings keep the program's names.
    return applyHlslSemantics(c.compile(), *r);
  }
  return c.compile();
}

std::string compileMsl(std::vector<uint32_t> spirv, const CrossOptions& o, const Reflection* r) {
  spirv_cross::CompilerMSL c(std::move(spirv));
  useCgEntryName(c, r);
  auto mopts = c.get_msl_options();
  mopts.msl_version = spirv_cross::CompilerMSL::Options::make_msl_version(o.mslMajor, o.mslMinor);
  c.set_msl_options(mopts);
  return c.compile();
}

}  // namespace

bool crossCompile(const std::vector<uint32_t>& spirv, const CrossOptions& options, const Reflection* reflection,
                  std::string* text, std::string* message) {
  std::string why;
  // Vulkan 1.3 accepts the modules of every earlier target environment.
  if (!validate(spirv, TargetEnv::Vulkan1_3, &why)) {
    if (message) *message = "cannot cross-compile an invalid module: " + why;
    return false;
  }
  // The geometry stages SPIRV-Cross 2021.01 writes: GLSL's alone.
  if (options.target != CrossTarget::Glsl && geometryModule(spirv)) {
    if (message)
      *message = options.target == CrossTarget::Msl
                     ? "Metal has no geometry stage: a geometry program cannot be written as Metal"
                     : "SPIRV-Cross 2021.01, which cgvk is built with, writes no HLSL geometry shaders";
    return false;
  }
  try {
    std::string out;
    switch (options.target) {
      case CrossTarget::Glsl: out = compileGlsl(spirv, options, reflection); break;
      case CrossTarget::Hlsl: out = compileHlsl(spirv, options, reflection); break;
      case CrossTarget::Msl: out = compileMsl(spirv, options, reflection); break;
    }
    if (text) *text = std::move(out);
    return true;
  } catch (const std::exception& e) {
    if (message) *message = std::string("SPIRV-Cross: ") + e.what();
    return false;
  }
}

}  // namespace cgvk::spirv_tools
