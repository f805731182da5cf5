#include "checker.h"

#include "compile.h"
#include "slang_source.h"
#include "text.h"

#include <algorithm>

namespace slang_check {
namespace {

// RetroArch's GFX_MAX_PARAMETERS.
constexpr size_t kMaxParameters = 1024;

struct PassWork {
  PresetPass preset;
  SlangText text;
  SlangMeta meta;
  bool read = false;
};

// RetroArch's choice (slang_process): #pragma format, else the preset's
// srgb_framebuffer, else float_framebuffer, else 8-bit UNORM.
std::string renderFormat(const PassWork& w) {
  if (w.meta.format && formatKind(*w.meta.format)) return *w.meta.format;
  if (w.preset.srgbFramebuffer) return "R8G8B8A8_SRGB";
  if (w.preset.floatFramebuffer) return "R16G16B16A16_SFLOAT";
  return "R8G8B8A8_UNORM";
}

// The preset's parameters, as RetroArch gathers them from every pass before
// it compiles any: a parameter declared again (in the same or another file)
// must agree in every field.
std::vector<Parameter> gatherParameters(std::vector<PassWork>& work, std::vector<PassResult>& results) {
  std::vector<Parameter> all;
  for (size_t i = 0; i < work.size(); ++i) {
    for (const Parameter& p : work[i].meta.parameters) {
      auto same = std::find_if(all.begin(), all.end(), [&](const Parameter& q) { return q.id == p.id; });
      if (same == all.end()) {
        if (all.size() == kMaxParameters)
          results[i].issues.error("parameter-limit", "#pragma parameter " + p.id + ": RetroArch holds at most " +
                                                         std::to_string(kMaxParameters) + " parameters a preset");
        else all.push_back(p);
      } else if (!sameParameter(*same, p)) {
        results[i].issues.error("parameter-mismatch", describe(p.origin) + ": #pragma parameter " + p.id + " " +
                                                          describeParameter(p) + " differs from " +
                                                          describeParameter(*same) +
                                                          "; RetroArch requires duplicates to be identical");
      }
    }
  }
  return all;
}

void checkPresetValues(const Preset& preset, const std::vector<Parameter>& declared, Issues& issues) {
  for (const PresetParameterValue& v : preset.parameters) {
    auto p = std::find_if(declared.begin(), declared.end(), [&](const Parameter& q) { return q.id == v.id; });
    if (p == declared.end()) {
      issues.warning("preset-parameter-unknown", "parameters: '" + v.id +
                                                     "' is not a #pragma parameter of any pass; RetroArch ignores it");
      continue;
    }
    if (v.value && (*v.value < p->minimum || *v.value > p->maximum))
      issues.warning("preset-parameter-range", "line " + std::to_string(v.line) + ": " + v.id + " = " +
                                                   describeFloat(*v.value) + " is outside the parameter's range [" +
                                                   describeFloat(p->minimum) + ", " + describeFloat(p->maximum) + "]");
  }
}

// The names a pass sees: the aliases of every pass and the lookup textures
// (the Vulkan and glcore drivers' init_alias registers every pass's alias;
// slang_process, under the other drivers, only those of passes 0..index,
// which interface.cpp warns about). A clash that involves this pass's
// alias as the later of the two (or, at pass 0, two lookup textures) is
// this pass's error: RetroArch fails there.
PresetNames namesFor(const std::vector<PassWork>& work, const Preset& preset, unsigned index, Issues& issues) {
  PresetNames names;
  std::string clash;
  for (unsigned j = 0; j < index; ++j)
    if (!work[j].preset.alias.empty()) names.addAlias(work[j].preset.alias, j, clash);
  for (unsigned t = 0; t < preset.textures.size(); ++t)
    if (!names.addLut(preset.textures[t].id, t, clash) && index == 0)
      issues.error("name-clash", "lookup texture '" + preset.textures[t].id + "': " + clash);
  const std::string& own = work[index].preset.alias;
  if (!own.empty() && !names.addAlias(own, index, clash))
    issues.error("name-clash", "pass " + std::to_string(index) + "'s alias '" + own + "': " + clash +
                                   "; RetroArch stops at a name given twice");
  for (unsigned j = index + 1; j < work.size(); ++j)
    if (!work[j].preset.alias.empty()) names.addAlias(work[j].preset.alias, j, clash);
  return names;
}

// The rule a glslang error breaks, where the spec names it; otherwise
// "compile". The message stays glslang's own.
std::string compileRule(const std::string& log) {
  if (log.find("requires layout(binding=X)") != std::string::npos) return "binding-missing";
  if (log.find("requires location for user input/output") != std::string::npos) return "location-missing";
  if (log.find("ERROR: #version") != std::string::npos) return "version-unsupported";
  return "compile";
}

void compileAndReflect(const PassWork& w, PassContext& context, PassResult& result) {
  CompileResult stages[2];
  bool ok = true;
  for (Stage stage : {Stage::Vertex, Stage::Fragment}) {
    CompileResult& c = stages[stage == Stage::Vertex ? 0 : 1];
    c = compileStage(stageSource(w.text, stage), stage);
    if (!c.ok) {
      result.issues.error(compileRule(c.log), c.log.empty() ? "glslang produced no SPIR-V" : c.log, stageName(stage));
      ok = false;
    } else if (!std::string(trim(c.log)).empty()) {
      result.issues.warning("compile-warning", std::string(stageName(stage)) + " stage: " + std::string(trim(c.log)));
    }
  }
  if (!ok) return;
  result.compiled = true;
  result.summary = checkInterface(stages[0].spirv, stages[1].spirv, context, result.issues);
}

void checkPasses(std::vector<PassWork>& work, const Preset& preset, const Options& options, CheckResult& out) {
  for (PassWork& w : work) {
    PassResult r;
    r.index = w.preset.index;
    r.file = w.preset.shader.empty() ? std::filesystem::path(w.preset.shaderValue) : w.preset.shader;
    if (!w.preset.shaderFound) {
      r.issues.error("preset-missing-file", "not checked: " + w.preset.problem);
    } else {
      w.read = readSlangText(w.preset.shader, options.target, w.text, r.issues);
      if (w.read) {
        w.meta = parsePragmas(w.text, options.target, r.issues);
        r.parameters = w.meta.parameters;
        if (w.preset.alias.empty() && w.meta.name) w.preset.alias = *w.meta.name;
      }
    }
    r.alias = w.preset.alias;
    r.format = renderFormat(w);
    out.passes.push_back(std::move(r));
  }
  std::vector<Parameter> parameters = gatherParameters(work, out.passes);
  checkPresetValues(preset, parameters, out.presetIssues);

  PassContext context;
  context.passCount = unsigned(work.size());
  context.lutCount = unsigned(preset.textures.size());
  context.target = options.target;
  for (const Parameter& p : parameters) context.parameters.insert(p.id);
  for (size_t i = 0; i < work.size(); ++i) {
    PassResult& r = out.passes[i];
    PresetNames names = namesFor(work, preset, unsigned(i), r.issues);
    if (!work[i].read) continue;
    context.pass = unsigned(i);
    context.names = &names;
    context.format = r.format;
    compileAndReflect(work[i], context, r);
  }
}

}  // namespace

int CheckResult::exitCode() const {
  if (status != ReadStatus::Ok) return 2;
  if (presetIssues.hasErrors()) return 1;
  for (const PassResult& p : passes)
    if (!p.ok()) return 1;
  return 0;
}

CheckResult checkFile(const std::filesystem::path& path, const Options& options) {
  static GlslangProcess glslang;
  CheckResult out;
  out.input = path;
  out.isPreset = path.extension() == ".slangp";
  Preset preset;
  if (out.isPreset) {
    PresetRead read = readPreset(path);
    out.status = read.status;
    out.why = read.why;
    out.presetIssues = read.issues;
    if (read.status != ReadStatus::Ok) return out;
    preset = read.preset;
  } else {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec) || !readFile(path)) {
      out.status = ReadStatus::Unreadable;
      out.why = "cannot read " + path.string();
      return out;
    }
    PresetPass only;
    only.shader = path;
    only.shaderValue = path.string();
    only.shaderFound = true;
    preset.path = path;
    preset.passes.push_back(only);
  }
  std::vector<PassWork> work;
  for (const PresetPass& p : preset.passes) work.push_back({p, {}, {}, false});
  checkPasses(work, preset, options, out);
  return out;
}

}  // namespace slang_check
