// What a compile statement compiles: its profile mapped onto cgvk's for the
// state's domain (grammar/profiles.def), and the program source, where the
// statement's arguments are bound by an entry function that calls the
// written one with them (Cg 3.1, "CgFX": the arguments of `compile` bind the
// entry's uniform parameters, in order).
#include <algorithm>
#include <string>

#include "effects/effect.h"
#include "effects/states.h"

namespace cgvk::effects {

namespace {

struct KnownProfile {
  const char* name;
  const char* stage;  // the table's stage, spelled: "Vertex", "Fragment", "Geometry", "Other" (tessellation), ...
  bool cgvk;          // a profile cgvk writes (PROFILE), not one of NVIDIA's (LEGACY_PROFILE)
};

constexpr KnownProfile kProfiles[] = {
#define PROFILE(name, language, stage, summary) {name, #stage, true},
#define LEGACY_PROFILE(name, stage) {name, #stage, false},
#define UNAVAILABLE_PROFILE(name, stage, why) {name, #stage, true},
#include "profiles.def"
#undef PROFILE
#undef LEGACY_PROFILE
#undef UNAVAILABLE_PROFILE
};

// cgvk's SPIR-V profile of each domain, in Domain order; a Vulkan pipeline
// takes SPIR-V whatever the effect's profile was written for.
constexpr const char* kTargets[] = {"spirvv", "spirvf", "spirvg", "spirvtc", "spirvte"};

const KnownProfile* findProfile(std::string_view name) {
  for (const KnownProfile& p : kProfiles)
    if (name == p.name) return &p;
  return nullptr;
}

// Whether a table stage is the domain's: tessellation stages are written
// "Other" in NVIDIA's rows until cgvk names them.
bool stageFits(std::string_view stage, Domain d) {
  switch (d) {
    case Domain::Vertex: return stage == "Vertex";
    case Domain::Fragment: return stage == "Fragment";
    case Domain::Geometry: return stage == "Geometry";
    case Domain::TessControl:
    case Domain::TessEval:
      return stage != "Vertex" && stage != "Fragment" && stage != "Geometry";
  }
  return false;
}

std::string quoted(const std::string& file) {
  std::string s = "\"";
  for (char c : file) {
    if (c == '"' || c == '\\') s += '\\';
    s += c;
  }
  return s + "\"";
}

}  // namespace

const Function* entryFunction(const std::vector<Function>& functions, const CompileStatement& c) {
  const Function* f = nullptr;
  for (const Function& g : functions) {
    if (g.name != c.entry) continue;
    bool qualified = (" " + g.head + " ").find(" " + c.profile + " ") != std::string::npos;
    if (!f || qualified) f = &g;
    if (qualified) break;
  }
  return f;
}

bool resolveProfile(CompileStatement& c, std::string* error) {
  c.targetProfile.clear();
  c.refused.clear();
  if (c.profile != "latest") {
    const KnownProfile* p = findProfile(c.profile);
    if (!p) {
      *error = "unknown profile '" + c.profile + "' in a compile statement";
      return false;
    }
    if (!stageFits(p->stage, c.domain)) {
      *error = "profile '" + c.profile + "' does not compile " + domainName(c.domain) + " programs";
      return false;
    }
  }
  const char* target = kTargets[static_cast<size_t>(c.domain)];
  if (!findProfile(target)) {
    c.refused = std::string("cgvk has no ") + domainName(c.domain) + " profile (" + target + ")";
    return true;
  }
  c.targetProfile = target;
  return true;
}

bool programSource(const EffectResult& effect, size_t index, ProgramSource* out, std::string* error) {
  if (index >= effect.effect.programs.size()) {
    *error = "no compile statement " + std::to_string(index);
    return false;
  }
  const CompileStatement& c = effect.effect.programs[index];
  if (c.targetProfile.empty()) {
    *error = c.refused.empty() ? "profile '" + c.profile + "' cannot be compiled" : c.refused;
    return false;
  }
  const Function* f = entryFunction(effect.functions, c);
  if (!f) {
    *error = "compile of '" + c.entry + "', which the effect does not define";
    return false;
  }
  out->profile = c.targetProfile;
  out->text = effect.programText;
  out->entry = c.entry;
  if (c.arguments.empty()) return true;

  // entry_N(unbound parameters) : SEMANTIC { return entry(names and arguments); }
  std::string params, call;
  size_t bound = 0;
  for (const Function::Param& p : f->params) {
    std::string arg;
    if (p.uniform && bound < c.arguments.size()) {
      arg = "(" + c.arguments[bound++].source + ")";
    } else {
      params += (params.empty() ? "" : ", ") + p.text;
      arg = p.name;
    }
    call += (call.empty() ? "" : ", ") + arg;
  }
  if (bound < c.arguments.size()) {
    *error = "compile of '" + c.entry + "' binds " + std::to_string(c.arguments.size()) +
             " arguments, but it has " + std::to_string(bound) + " uniform parameters";
    return false;
  }
  out->entry = c.entry + "_compiled_" + std::to_string(index);
  bool returnsVoid = f->head == "void" || (f->head.size() > 5 && f->head.substr(f->head.size() - 5) == " void");
  out->text += "\n#line " + std::to_string(c.place.line) + " " + quoted(c.place.file) + "\n" + f->head + " " +
               out->entry + "(" + params + ") " + f->semantic + " { " + (returnsVoid ? "" : "return ") + c.entry +
               "(" + call + "); }\n";
  return true;
}

}  // namespace cgvk::effects
