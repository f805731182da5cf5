// cgc's profiles and profile options (-po): what each profile makes, NVIDIA's
// hardware profiles that cgvk refuses (both from grammar/profiles.def), and
// the -po keys as a table.
#include <charconv>

#include "cgc_args/cgc_options.h"

namespace cgvk::cgc {

namespace {

// NVIDIA's hardware and DirectX profiles, which cgvk refuses with a hint
// (grammar/profiles.def).
struct LegacyProfile {
  const char* name;
  Stage stage;
};

constexpr LegacyProfile kLegacyProfiles[] = {
#define PROFILE(name, language, stage, summary)
#define LEGACY_PROFILE(name, stage) {name, Stage::stage},
#define UNAVAILABLE_PROFILE(name, stage, why)
#include "profiles.def"
#undef PROFILE
#undef LEGACY_PROFILE
#undef UNAVAILABLE_PROFILE
};

// Names in the profiles' scheme for programs the cross-compiler cannot write.
struct UnavailableProfile {
  const char* name;
  Stage stage;
  const char* why;
};

constexpr UnavailableProfile kUnavailableProfiles[] = {
#define PROFILE(name, language, stage, summary)
#define LEGACY_PROFILE(name, stage)
#define UNAVAILABLE_PROFILE(name, stage, why) {name, Stage::stage, why},
#include "profiles.def"
#undef PROFILE
#undef LEGACY_PROFILE
#undef UNAVAILABLE_PROFILE
};

// The names of the profiles `pick` accepts, as a sentence lists them:
// "spirvv, glslv, hlslv or mslv" (the table's order).
template <class Pick>
std::string profileNames(Pick pick, const char* last) {
  std::vector<std::string> names;
  for (const Profile& p : profiles())
    if (pick(p)) names.emplace_back(p.name);
  std::string s;
  for (size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? last : ", ") + names[i];
  return s;
}

bool fail(std::string* error, std::string text) {
  *error = std::move(text);
  return false;
}

std::optional<uint32_t> parseNumber(std::string_view s) {
  uint32_t v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

// GLSL: 110..460 desktop; 100, 300es, 310es, 320es (ES 1.00 has no suffix, so "100" alone is ES).
bool glslVersion(Target& t, std::string_view v, std::string* error) {
  bool es = v.size() > 2 && v.substr(v.size() - 2) == "es";
  auto n = parseNumber(es ? v.substr(0, v.size() - 2) : v);
  constexpr uint32_t desktop[] = {110, 120, 130, 140, 150, 330, 400, 410, 420, 430, 440, 450, 460};
  constexpr uint32_t mobile[] = {100, 300, 310, 320};
  if (n && *n == 100) es = true;
  bool ok = false;
  if (n)
    for (uint32_t x : es ? std::vector<uint32_t>(std::begin(mobile), std::end(mobile))
                         : std::vector<uint32_t>(std::begin(desktop), std::end(desktop)))
      ok |= x == *n;
  if (!ok) return fail(error, "-po version=" + std::string(v) + ": GLSL versions are 110..460, 100, 300es, 310es, 320es");
  t.cross.glslVersion = *n;
  t.cross.glslEs = es;
  return true;
}

// HLSL shader model: "50", "5.0" or "5_0".
bool hlslModel(Target& t, std::string_view v, std::string* error) {
  std::string digits;
  for (char c : v)
    if (c != '.' && c != '_') digits += c;
  auto n = parseNumber(digits);
  constexpr uint32_t models[] = {30, 40, 41, 50, 51, 60, 61, 62, 63, 64, 65, 66};
  bool ok = false;
  for (uint32_t m : models) ok |= n && *n == m;
  if (!ok || digits.size() != 2)
    return fail(error, "-po " + std::string(v) + ": HLSL shader models are 30, 40, 41, 50, 51, 60..66 (or 5.0, 5_0)");
  t.cross.hlslShaderModel = *n;
  return true;
}

// Metal: "2.1"; SPIRV-Cross 2021.01 knows 1.0..2.3.
bool mslVersion(Target& t, std::string_view v, std::string* error) {
  size_t dot = v.find('.');
  auto major = parseNumber(v.substr(0, dot));
  auto minor = dot == std::string_view::npos ? std::optional<uint32_t>(0) : parseNumber(v.substr(dot + 1));
  bool ok = major && minor && ((*major == 1 && *minor <= 2) || (*major == 2 && *minor <= 3));
  if (!ok) return fail(error, "-po version=" + std::string(v) + ": Metal versions are 1.0..1.2 and 2.0..2.3");
  t.cross.mslMajor = *major;
  t.cross.mslMinor = *minor;
  return true;
}

bool applyVersion(Target& t, std::string_view v, std::string* error) {
  switch (t.profile->language) {
    case Language::Spirv:
      return fail(error, "-po version= does not apply to " + std::string(t.profile->name) +
                             "; the SPIR-V version follows -po target-env=");
    case Language::Glsl: return glslVersion(t, v, error);
    case Language::Hlsl: return hlslModel(t, v, error);
    case Language::Msl: return mslVersion(t, v, error);
  }
  return false;
}

bool applyShaderModel(Target& t, std::string_view v, std::string* error) {
  if (t.profile->language != Language::Hlsl)
    return fail(error, "-po sm= applies only to " +
                           profileNames([](const Profile& p) { return p.language == Language::Hlsl; }, " and "));
  return hlslModel(t, v, error);
}

bool applyTargetEnv(Target& t, std::string_view v, std::string* error) {
  auto env = spirv_tools::parseTargetEnv(v);
  if (!env) return fail(error, "-po target-env=" + std::string(v) + ": one of vulkan1.0, vulkan1.1, vulkan1.2, vulkan1.3");
  t.env = *env;
  return true;
}

bool applyGeometryCount(Target& t, std::string_view key, std::string_view v, uint32_t low, uint32_t high,
                        uint32_t* out, std::string* error) {
  if (key == "Vertices" && t.profile->stage == Stage::TessControl) {
    // A tessellation control program's output control points.
    auto n = parseNumber(v);
    if (!n || *n < 1 || *n > kMaxPatchVertices)
      return fail(error, "-po Vertices=" + std::string(v) + ": a number from 1 to " + std::to_string(kMaxPatchVertices) +
                             " (the control points a tessellation control program writes)");
    t.tessVertices = *n;
    return true;
  }
  if (t.profile->stage != Stage::Geometry && key == "Vertices")
    return fail(error, "-po Vertices= applies only to geometry and tessellation control profiles (" +
                           profileNames([](const Profile& p) {
                             return p.stage == Stage::Geometry || p.stage == Stage::TessControl;
                           }, " and ") + ")");
  if (t.profile->stage != Stage::Geometry)
    return fail(error, "-po " + std::string(key) + "= applies only to geometry profiles (" +
                           profileNames([](const Profile& p) { return p.stage == Stage::Geometry; }, " and ") + ")");
  auto n = parseNumber(v);
  if (!n || *n < low || *n > high)
    return fail(error, "-po " + std::string(key) + "=" + std::string(v) + ": a number from " + std::to_string(low) +
                           " to " + std::to_string(high));
  *out = *n;
  return true;
}

// Vulkan's maxGeometryOutputVertices is at least 256 and at most 1024 on the drivers there are.
bool applyVertices(Target& t, std::string_view v, std::string* error) {
  return applyGeometryCount(t, "Vertices", v, 1, 1024, &t.geometryVertices, error);
}

bool applyInvocations(Target& t, std::string_view v, std::string* error) {
  return applyGeometryCount(t, "Invocations", v, 1, kMaxGeometryInvocations, &t.geometryInvocations, error);
}

// gp4gp's primitive options (-po TRIANGLE, -po LINE_OUT): words without a value.
bool applyPrimitive(Target& t, std::string_view word, std::string* error) {
  for (auto p : {InputPrimitive::Point, InputPrimitive::Line, InputPrimitive::LineAdj, InputPrimitive::Triangle,
                 InputPrimitive::TriangleAdj})
    if (word == primitiveName(p)) {
      if (t.profile->stage != Stage::Geometry) return fail(error, "-po " + std::string(word) + " applies only to geometry profiles");
      t.geometryInput = p;
      return true;
    }
  for (auto p : {OutputPrimitive::Point, OutputPrimitive::Line, OutputPrimitive::Triangle})
    if (word == primitiveName(p)) {
      if (t.profile->stage != Stage::Geometry) return fail(error, "-po " + std::string(word) + " applies only to geometry profiles");
      t.geometryOutput = p;
      return true;
    }
  return false;
}

// gp5tcp's and gp5tep's words (-po PATCH_16, -po QUADS): kept for sema,
// which reads them as it reads the words before the entry function.
bool applyTessellationWord(Target& t, std::string_view word, std::string* error) {
  static constexpr std::string_view kWords[] = {"QUADS",    "TRIANGLES",  "ISOLINES",
                                                "LINES",    "SPACE_EQUAL", "SPACE_FRACTIONAL_ODD",
                                                "SPACE_FRACTIONAL_EVEN", "ORDER_CW", "ORDER_CCW", "POINT_MODE"};
  bool known = word.substr(0, 6) == "PATCH_" && word.size() > 6;
  const bool patchOnly = known;
  for (std::string_view k : kWords) known = known || word == k;
  if (!known) return false;
  const Stage s = t.profile->stage;
  if (s == Stage::TessEval || (s == Stage::TessControl && patchOnly)) {
    t.tessellationWords.emplace_back(word);
    return true;
  }
  return fail(error, "-po " + std::string(word) + " applies only to tessellation " +
                         (patchOnly ? "profiles (" +
                                          profileNames([](const Profile& p) {
                                            return p.stage == Stage::TessControl || p.stage == Stage::TessEval;
                                          }, " and ") + ")"
                                    : "evaluation profiles (" +
                                          profileNames([](const Profile& p) { return p.stage == Stage::TessEval; },
                                                       " and ") + ")"));
}

struct ProfileOption {
  const char* key;
  bool (*apply)(Target&, std::string_view, std::string*);
};

constexpr ProfileOption kProfileOptions[] = {
    {"version", applyVersion},
    {"sm", applyShaderModel},
    {"shadermodel", applyShaderModel},
    {"target-env", applyTargetEnv},
    {"Vertices", applyVertices},
    {"Invocations", applyInvocations},
};

}  // namespace

const std::vector<Profile>& profiles() {
  static const std::vector<Profile> table = {
#define PROFILE(name, language, stage, summary) {name, Language::language, Stage::stage, summary},
#define LEGACY_PROFILE(name, stage)
#define UNAVAILABLE_PROFILE(name, stage, why)
#include "profiles.def"
#undef PROFILE
#undef LEGACY_PROFILE
#undef UNAVAILABLE_PROFILE
  };
  return table;
}

const Profile* findProfile(std::string_view name) {
  for (const auto& p : profiles())
    if (name == p.name) return &p;
  return nullptr;
}

std::optional<Stage> legacyProfileStage(std::string_view name) {
  for (const LegacyProfile& p : kLegacyProfiles)
    if (name == p.name) return p.stage;
  return std::nullopt;
}

const Profile* profileFor(Language language, Stage stage) {
  for (const auto& p : profiles())
    if (p.language == language && p.stage == stage) return &p;
  return nullptr;
}

std::string profileList() {
  std::string s;
  for (const auto& p : profiles()) s += (s.empty() ? "" : ", ") + std::string(p.name);
  return s;
}

TargetError resolveTarget(const Options& options, Target* target, std::string* error) {
  *target = Target{};
  target->profile = findProfile(options.profileName);
  if (!target->profile) {
    std::string hint;
    for (const auto& l : kLegacyProfiles) {
      if (options.profileName != l.name) continue;
      const Stage stage = l.stage;
      hint = std::string("; for ") + stageName(stage) + " programs use " +
             profileNames([stage](const Profile& p) { return p.stage == stage; }, " or ");
      *error = "profile '" + options.profileName + "' is one of NVIDIA's hardware profiles, which cgvk does not generate" +
               hint + " (supported profiles: " + profileList() + ")";
      return TargetError::UnknownProfile;
    }
    for (const auto& u : kUnavailableProfiles) {
      if (options.profileName != u.name) continue;
      *error = "profile '" + options.profileName + "' is not available: " + u.why + "; for " + stageName(u.stage) +
               " programs use " + profileNames([&u](const Profile& p) { return p.stage == u.stage; }, " or ") +
               " (supported profiles: " + profileList() + ")";
      return TargetError::UnknownProfile;
    }
    *error = "unknown profile '" + options.profileName + "' (supported profiles: " + profileList() + ")";
    return TargetError::UnknownProfile;
  }
  // Each target's default: GLSL 4.50, shader model 5.0, Metal 2.0.
  switch (target->profile->language) {
    case Language::Spirv: break;
    case Language::Glsl: target->cross.target = spirv_tools::CrossTarget::Glsl; break;
    case Language::Hlsl: target->cross.target = spirv_tools::CrossTarget::Hlsl; break;
    case Language::Msl: target->cross.target = spirv_tools::CrossTarget::Msl; break;
  }
  for (const auto& item : options.profileOptions) {
    size_t eq = item.find('=');
    std::string why;
    if (eq == std::string::npos && applyPrimitive(*target, item, &why)) continue;
    if (why.empty() && eq == std::string::npos && applyTessellationWord(*target, item, &why)) continue;
    if (!why.empty()) {
      *error = why;
      return TargetError::BadProfileOption;
    }
    std::string_view key = std::string_view(item).substr(0, eq);
    const ProfileOption* opt = nullptr;
    for (const auto& po : kProfileOptions)
      if (key == po.key) opt = &po;
    if (!opt) {
      *error = "unknown profile option '" + item +
               "' (known: version=, sm=, target-env=; for geometry profiles Vertices=, Invocations=, POINT, LINE, "
               "LINE_ADJ, TRIANGLE, TRIANGLE_ADJ, POINT_OUT, LINE_OUT, TRIANGLE_OUT; for tessellation profiles PATCH_n, "
               "Vertices=, QUADS, TRIANGLES, ISOLINES, SPACE_EQUAL, SPACE_FRACTIONAL_ODD, SPACE_FRACTIONAL_EVEN, "
               "ORDER_CW, ORDER_CCW, POINT_MODE)";
      return TargetError::BadProfileOption;
    }
    if (eq == std::string::npos || eq + 1 == item.size()) {
      *error = "profile option '" + item + "' needs a value (" + std::string(key) + "=...)";
      return TargetError::BadProfileOption;
    }
    if (!opt->apply(*target, std::string_view(item).substr(eq + 1), error)) return TargetError::BadProfileOption;
  }
  return TargetError::None;
}

CompileOptions compileOptions(const Options& options, const Target& target) {
  CompileOptions c;
  c.entry = options.entry;
  c.stage = target.profile ? target.profile->stage : Stage::Vertex;
  c.defines = options.defines;
  c.includeDirs = options.includeDirs;
  c.optimizationLevel = options.optimizationLevel;
  // -Werror is applied by the driver after -nowarn= and -strict, so that a
  // warning switched off by number stays off (tools/cgc/cgc_driver.cpp).
  c.warningsAsErrors = false;
  c.noWarnings = options.noWarnings;
  c.targetEnv = spirv_tools::targetEnvName(target.env);
  c.noEntry = options.noEntry;
  c.geometryVertices = target.geometryVertices;
  c.tessVertices = target.tessVertices;
  c.tessellationWords = target.tessellationWords;
  c.geometryInvocations = target.geometryInvocations;
  c.geometryInput = target.geometryInput;
  c.geometryOutput = target.geometryOutput;
  return c;
}

}  // namespace cgvk::cgc
