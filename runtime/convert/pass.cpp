// A pass in a host's format; see pass.h.
//
// The vertex inputs: the host feeds a quad's Position (VertexCoord) and
// TexCoord (and in RetroArch's GL driver every texture's own coordinates
// and LUTTexCoord); every other input the program declares (COLOR0, a
// libretro value passed as a varying, an input nothing feeds) becomes a
// private variable set as cgvk-preset sets the attribute. Uniforms become
// the host's values (host_names.h); one that is neither a libretro value
// nor a parameter keeps its initial value, as a constant.
#include "convert/pass.h"

#include <algorithm>
#include <charconv>


namespace cgvk::convert {
namespace {

using IW = preset::InputBinding::What;

std::string scalarType(ScalarKind k) {
  switch (k) {
    case ScalarKind::Int: return "int";
    case ScalarKind::UInt: return "uint";
    case ScalarKind::Bool: return "bool";
    default: return "float";
  }
}

std::string vectorType(ScalarKind k, uint32_t n) {
  if (n == 1) return scalarType(k);
  const char* prefix = k == ScalarKind::Int ? "ivec" : k == ScalarKind::UInt ? "uvec" : k == ScalarKind::Bool ? "bvec" : "vec";
  return prefix + std::to_string(n);
}

// `expr` (`from` float components) as a value of `to`: extra components
// dropped, missing ones (0, 0, 0, 1) as for a vertex attribute.
std::string fit(const std::string& expr, uint32_t from, const ValueType& to) {
  const uint32_t n = to.components();
  std::string e = expr;
  if (from > n) e = "(" + expr + ")." + std::string("xyzw").substr(0, n);
  else if (from < n) {
    e = "vec" + std::to_string(n) + "(" + expr;
    for (uint32_t i = from; i < n; ++i) e += i == 3 ? ", 1.0" : ", 0.0";
    e += ")";
  }
  if (to.scalar == ScalarKind::Int || to.scalar == ScalarKind::UInt || to.scalar == ScalarKind::Bool)
    e = vectorType(to.scalar, n) + "(" + e + ")";
  return e;
}

std::string literal(double v, ScalarKind k) {
  if (k == ScalarKind::Bool) return v != 0 ? "true" : "false";
  if (k == ScalarKind::Int) return std::to_string(static_cast<int64_t>(v));
  if (k == ScalarKind::UInt) return std::to_string(static_cast<uint64_t>(v)) + "u";
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, static_cast<float>(v));
  std::string s(buf, r.ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

// The constant a uniform nothing sets keeps: its initializer, else zero.
std::string constantOf(const UniformMember& m, uint32_t element) {
  const uint32_t n = m.type.components();
  std::vector<std::string> parts;
  for (uint32_t i = 0; i < n; ++i) {
    size_t at = size_t(element) * n + i;
    parts.push_back(literal(at < m.defaultValue.size() ? m.defaultValue[at] : 0.0, m.type.scalar));
  }
  // A matrix is stored as its rows (the columns of the SPIR-V matrix): GLSL
  // fills a matrix column by column, so the rows go in order.
  std::string type = m.type.matrix ? "mat" + std::to_string(m.type.rows) + "x" + std::to_string(m.type.columns)
                                   : vectorType(m.type.scalar, n);
  if (n == 1) return parts[0];
  std::string s = type + "(";
  for (size_t i = 0; i < parts.size(); ++i) s += (i ? ", " : "") + parts[i];
  return s + ")";
}

struct Stage {
  spirv_tools::HostInterface host;
};

void addValue(std::vector<HostValue>& values, const HostValue& v) {
  for (const HostValue& x : values)
    if (x.name == v.name) return;
  values.push_back(v);
}

const preset::UniformBinding* bindingOf(const preset::PassBindings& b, const std::string& path) {
  for (const auto& u : b.uniforms)
    if (u.member.path == path) return &u;
  return nullptr;
}

// The prologue lines that give a stage's uniforms their values.
void uniformsOf(Format format, const Reflection& r, const spirv_tools::InterfaceUse& use, const preset::PassBindings& b,
                Stage& s, PassText& out) {
  const std::vector<std::string>& read = use.uniformRoots;
  // A leaf is read when its path starts with a member the module reads
  // (a member's own name may hold dots: a connector's "PASSPREV1.video_size").
  auto isRead = [&read](const std::string& path) {
    for (const std::string& root : read)
      if (path.compare(0, root.size(), root) == 0 && (path.size() == root.size() || path[root.size()] == '.' || path[root.size()] == '['))
        return true;
    return false;
  };
  for (const UniformMember& m : r.uniforms) {
    if (!isRead(m.path)) continue;
    const std::string place = "@" + m.path + "@";
    if (const preset::UniformBinding* u = bindingOf(b, m.path)) {
      HostValue v = hostValue(format, *u);
      if (m.arraySize) throw ConvertError("uniform '" + m.path + "' is an array; libretro's values are not");
      if (v.matrix != m.type.matrix || (v.matrix && (m.type.rows != 4 || m.type.columns != 4)))
        throw ConvertError("uniform '" + m.path + "' is a " + m.type.name + "; the host gives it a " + v.type);
      addValue(out.values, v);
      s.host.prologue += place + " = " + (v.matrix ? v.expr : fit(v.expr, v.components, m.type)) + ";\n";
      continue;
    }
    for (uint32_t e = 0; e < std::max(m.arraySize, 1u); ++e)
      s.host.prologue += place + (m.arraySize ? "[" + std::to_string(e) + "]" : "") + " = " + constantOf(m, e) + ";\n";
    out.warnings.push_back("uniform '" + m.path + "' is not a libretro value or a parameter; it is the constant " +
                           constantOf(m, 0) + (m.arraySize ? ", ..." : ""));
  }
}

// The input of that name that the optimized module still reads.
const Varying* inputNamed(const Reflection& r, const std::vector<uint32_t>& used, const std::string& name) {
  for (const Varying& v : r.inputs)
    if (v.name == name && v.location >= 0 && std::find(used.begin(), used.end(), uint32_t(v.location)) != used.end())
      return &v;
  return nullptr;
}

// The vertex inputs: kept under the host's names, or private and set.
void inputsOf(Format format, const Reflection& r, const spirv_tools::InterfaceUse& use, const preset::PassBindings& b,
              Stage& s, PassText& out) {
  const std::vector<uint32_t>& used = use.inputLocations;
  std::vector<std::pair<std::string, uint32_t>> kept;  // host name, its components
  auto keep = [&](const Varying& v, const std::string& name, int32_t location) {
    for (const auto& [n, comps] : kept)
      if (n == name) {  // a second input of the same attribute reads the first
        s.host.prologue += "@in:" + std::to_string(v.location) + "@ = " + fit(name, comps, v.type) + ";\n";
        return;
      }
    kept.emplace_back(name, v.type.components());
    s.host.inputs.push_back({uint32_t(v.location), name, format == Format::Slang ? location : -1});
  };
  const bool slang = format == Format::Slang;
  // The quad's texture coordinates first, so that every other input can read them.
  for (const preset::InputBinding& in : b.inputs) {
    const Varying* v = inputNamed(r, used, in.name);
    if (!v) continue;
    if (in.what == IW::Position) keep(*v, slang ? "Position" : "VertexCoord", 0);
    if (in.what == IW::TexCoord || (slang && in.what == IW::LutTexCoord))
      keep(*v, slang ? "TexCoord" : glslTexCoordName(in.value.ofPass ? nullptr : &in.value.texture), 1);
    if (!slang && in.what == IW::LutTexCoord) keep(*v, "LUTTexCoord", -1);
  }
  for (const preset::InputBinding& in : b.inputs) {
    const Varying* v = inputNamed(r, used, in.name);
    if (!v) continue;
    const std::string place = "@in:" + std::to_string(v->location) + "@ = ";
    switch (in.what) {
      case IW::Color: s.host.prologue += place + fit("vec4(1.0)", 4, v->type) + ";\n"; break;
      case IW::Unbound: s.host.prologue += place + fit("vec4(0.0, 0.0, 0.0, 1.0)", 4, v->type) + ";\n"; break;
      case IW::Constant: {
        HostValue hv = hostValue(format, in.value);
        addValue(out.values, hv);
        s.host.prologue += place + fit(hv.expr, hv.components, v->type) + ";\n";
        break;
      }
      default: break;
    }
  }
}

// The samplers of a stage under the host's names, bindings from 1 in the
// order of `out.samplers` (binding 0 is the slang UBO's).
void samplersOf(Format format, const Reflection& r, const preset::PassBindings& b, Stage& s, PassText& out) {
  for (const Sampler& smp : r.samplers) {
    const preset::SamplerBinding* sb = nullptr;
    for (const auto& x : b.samplers)
      if (x.path == smp.path) sb = &x;
    if (!sb) throw ConvertError("sampler '" + smp.path + "' is bound to nothing");
    if (smp.dim != SamplerDim::Dim2D || smp.shadow)
      throw ConvertError("sampler '" + smp.path + "' is not a sampler2D; the host gives 2D textures only");
    std::string name = samplerName(format, *sb);
    size_t index = 0;
    while (index < out.samplers.size() && out.samplers[index] != name) ++index;
    if (index == out.samplers.size()) out.samplers.push_back(name);
    s.host.samplers.push_back({smp.binding, name, format == Format::Slang ? int32_t(index + 1) : -1});
  }
}

void outputsOf(Format format, const Reflection& r, Stage& s) {
  for (const Varying& o : r.outputs) {
    if (o.location < 0) continue;  // DEPTH
    if (o.location != 0) throw ConvertError("output '" + o.name + "' (" + o.semantic + "): the host reads one colour, COLOR0");
    s.host.outputs.push_back({0, "FragColor", format == Format::Slang ? 0 : -1});
  }
}

std::string glslOf(const CompileResult& c, const spirv_tools::HostInterface& host, const char* stage) {
  std::string text, why;
  if (!spirv_tools::crossCompileForHost(c.spirv, c.reflection, host, &text, &why))
    throw ConvertError(std::string(stage) + ": " + why);
  return text;
}

}  // namespace

PassText convertPass(Format format, const CompileResult& vertex, const CompileResult& fragment,
                     const preset::PassBindings& bindings,
                     std::string (*declare)(const std::vector<HostValue>& values)) {
  PassText out;
  Stage v, f;
  v.host.vulkan = f.host.vulkan = format == Format::Slang;
  v.host.glslVersion = f.host.glslVersion = format == Format::Slang ? 450 : 330;
  // What each optimized stage still reads, worked out once.
  const spirv_tools::InterfaceUse vertexUse = spirv_tools::interfaceUse(vertex.spirv, vertex.reflection);
  const spirv_tools::InterfaceUse fragmentUse = spirv_tools::interfaceUse(fragment.spirv, fragment.reflection);
  inputsOf(format, vertex.reflection, vertexUse, bindings, v, out);
  uniformsOf(format, vertex.reflection, vertexUse, bindings, v, out);
  uniformsOf(format, fragment.reflection, fragmentUse, bindings, f, out);
  samplersOf(format, fragment.reflection, bindings, f, out);
  samplersOf(format, vertex.reflection, bindings, v, out);
  outputsOf(format, fragment.reflection, f);
  v.host.declarations = f.host.declarations = declare(out.values);
  out.vertex = glslOf(vertex, v.host, "main_vertex");
  out.fragment = glslOf(fragment, f.host, "main_fragment");
  return out;
}

}  // namespace cgvk::convert
