#include "sema/builtins.h"

#include <spirv/unified1/GLSL.std.450.h>

#include <string>
#include <unordered_map>

namespace cgvk {

namespace {
constexpr uint32_t GLSLstd450Special = 0;  // GLSLstd450Bad: spelled out by lowering

const BuiltinInfo kTable[] = {
    {BuiltinFn::None, "", "", NONE, 0, 0},
#define BUILTIN(id, name, sig, flags, fop, iop) {BuiltinFn::id, name, sig, flags, GLSLstd450##fop, GLSLstd450##iop},
#include "stdlib.def"
#undef BUILTIN
    {BuiltinFn::Mul, "mul", "", NONE, 0, 0},
    {BuiltinFn::Texture, "", "", NONE, 0, 0},
    {BuiltinFn::EmitVertex, "emitVertex", "", NONE, 0, 0},
    {BuiltinFn::RestartStrip, "restartStrip", "", NONE, 0, 0},
};

BuiltinSignature splitSignature(std::string_view sig) {
  BuiltinSignature out;
  size_t open = sig.find('(');
  if (open == std::string_view::npos) return out;  // Mul and Texture: resolved by hand
  out.result = std::string(sig.substr(0, open));
  std::string_view inner = sig.substr(open + 1, sig.size() - open - 2);
  while (!inner.empty()) {
    size_t comma = inner.find(',');
    out.params.emplace_back(inner.substr(0, comma));
    if (comma == std::string_view::npos) break;
    inner.remove_prefix(comma + 1);
  }
  return out;
}

}  // namespace

const BuiltinInfo& builtinInfo(BuiltinFn fn) { return kTable[static_cast<size_t>(fn)]; }

const BuiltinSignature& builtinSignature(BuiltinFn fn) {
  static const std::vector<BuiltinSignature> kSignatures = [] {
    std::vector<BuiltinSignature> all;
    for (const BuiltinInfo& b : kTable) all.push_back(splitSignature(b.signature));
    return all;
  }();
  return kSignatures[static_cast<size_t>(fn)];
}

const std::vector<const BuiltinInfo*>& builtinsNamed(std::string_view name) {
  static const std::unordered_map<std::string_view, std::vector<const BuiltinInfo*>> kByName = [] {
    std::unordered_map<std::string_view, std::vector<const BuiltinInfo*>> byName;
    for (const BuiltinInfo& b : kTable)
      if (*b.name) byName[b.name].push_back(&b);
    return byName;
  }();
  static const std::vector<const BuiltinInfo*> kNone;
  auto it = kByName.find(name);
  return it == kByName.end() ? kNone : it->second;
}

bool builtinOutParam(BuiltinFn fn, size_t i) {
  const std::vector<std::string>& params = builtinSignature(fn).params;
  return i < params.size() && params[i][0] == '&';
}

bool isBuiltinName(std::string_view name) { return !builtinsNamed(name).empty(); }

const char* glslSpellingNote(std::string_view name) {
  struct Note {
    const char* name;
    const char* note;
  };
  static const Note kNotes[] = {
#define BUILTIN(id, name, sig, flags, fop, iop)
#define GLSL_NAME(name, note) {name, note},
#include "stdlib.def"
#undef GLSL_NAME
#undef BUILTIN
  };
  for (const Note& n : kNotes)
    if (name == n.name) return n.note;
  return "";
}

}  // namespace cgvk
