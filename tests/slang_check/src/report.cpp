#include "report.h"

#include <sstream>

namespace slang_check {
namespace {

std::string plural(size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string summaryText(const PassResult& r) {
  const InterfaceSummary& s = r.summary;
  std::string text = "vertex: " + plural(s.vertexInputs, "input", "inputs") + ", " +
                     plural(s.vertexOutputs, "output", "outputs") + "; fragment: " +
                     plural(s.fragmentInputs, "input", "inputs") + ", " +
                     plural(s.fragmentOutputs, "output", "outputs") + "; ";
  text += s.ubo.present ? "ubo " + std::to_string(s.ubo.size) + " bytes at binding " + std::to_string(s.ubo.binding)
                        : std::string("no ubo");
  text += s.push.present ? ", push " + std::to_string(s.push.size) + " bytes" : std::string(", no push");
  text += "; samplers ";
  if (s.samplers.empty()) text += "none";
  for (size_t i = 0; i < s.samplers.size(); ++i)
    text += (i ? ", " : "") + s.samplers[i].name + "@" + std::to_string(s.samplers[i].binding) +
            (s.samplers[i].meaning == s.samplers[i].name ? "" : " (" + s.samplers[i].meaning + ")");
  text += "; format " + r.format;
  if (!r.alias.empty()) text += "; alias " + r.alias;
  return text;
}

void issueLines(std::ostringstream& out, const std::string& who, const Issues& issues, bool quiet) {
  for (const Issue& i : issues.all()) {
    if (i.severity == Severity::Warning) {
      if (!quiet) out << who << ": warning: " << i.message << " [" << i.rule << "]\n";
      continue;
    }
    if (!i.stage.empty()) {
      // glslang's messages, verbatim, under one line that names the stage.
      out << who << ": error: the " << i.stage << " stage does not compile; glslang says: [" << i.rule << "]\n"
          << i.message;
      if (!i.message.empty() && i.message.back() != '\n') out << '\n';
      continue;
    }
    out << who << ": error: " << i.message << " [" << i.rule << "]\n";
  }
}

nlohmann::json issuesJson(const Issues& issues) {
  nlohmann::json list = nlohmann::json::array();
  for (const Issue& i : issues.all()) {
    nlohmann::json j = {{"severity", i.severity == Severity::Error ? "error" : "warning"},
                        {"rule", i.rule},
                        {"message", i.message}};
    if (!i.stage.empty()) j["stage"] = i.stage;
    list.push_back(j);
  }
  return list;
}

}  // namespace

std::string textReport(const CheckResult& result, bool quiet) {
  std::ostringstream out;
  std::string input = result.input.string();
  if (result.status != ReadStatus::Ok) {
    out << input << ": error: " << (result.status == ReadStatus::Unsupported ? "not checked: " : "") << result.why
        << " [input]\n";
    return out.str();
  }
  issueLines(out, input, result.presetIssues, quiet);
  size_t failing = 0;
  for (const PassResult& r : result.passes) {
    std::string who = r.file.string();
    if (r.ok()) {
      if (!quiet) out << who << ": ok (" << summaryText(r) << ")\n";
    } else {
      ++failing;
    }
    issueLines(out, who, r.issues, quiet);
  }
  if (result.isPreset && !quiet) {
    out << input << ": " << plural(result.passes.size(), "pass", "passes") << ", ";
    if (failing == 0 && !result.presetIssues.hasErrors()) out << "all ok\n";
    else out << failing << " failing" << (result.presetIssues.hasErrors() ? ", preset keys failing" : "") << "\n";
  }
  return out.str();
}

nlohmann::json jsonReport(const CheckResult& result) {
  nlohmann::json j;
  j["input"] = result.input.string();
  j["kind"] = result.isPreset ? "preset" : "slang";
  j["exit"] = result.exitCode();
  j["ok"] = result.exitCode() == 0;
  j["status"] = result.status == ReadStatus::Ok ? "ok" : result.status == ReadStatus::Unreadable ? "unreadable"
                                                                                                 : "unsupported";
  if (!result.why.empty()) j["why"] = result.why;
  j["issues"] = issuesJson(result.presetIssues);
  j["passes"] = nlohmann::json::array();
  for (const PassResult& r : result.passes) {
    nlohmann::json p;
    p["index"] = r.index;
    p["file"] = r.file.string();
    p["ok"] = r.ok();
    p["alias"] = r.alias;
    p["format"] = r.format;
    p["compiled"] = r.compiled;
    p["parameters"] = nlohmann::json::array();
    for (const Parameter& q : r.parameters)
      p["parameters"].push_back({{"id", q.id}, {"description", q.description}, {"initial", q.initial},
                                 {"minimum", q.minimum}, {"maximum", q.maximum}, {"step", q.step}});
    if (r.compiled) {
      const InterfaceSummary& s = r.summary;
      p["vertex"] = {{"inputs", s.vertexInputs}, {"outputs", s.vertexOutputs}};
      p["fragment"] = {{"inputs", s.fragmentInputs}, {"outputs", s.fragmentOutputs}};
      p["ubo"] = s.ubo.present ? nlohmann::json{{"size", s.ubo.size}, {"binding", s.ubo.binding}} : nlohmann::json();
      p["push"] = s.push.present ? nlohmann::json{{"size", s.push.size}} : nlohmann::json();
      p["samplers"] = nlohmann::json::array();
      for (const SamplerSummary& t : s.samplers)
        p["samplers"].push_back({{"name", t.name}, {"binding", t.binding}, {"semantic", t.meaning}});
      p["uniforms"] = nlohmann::json::array();
      for (const UniformSummary& u : s.uniforms)
        p["uniforms"].push_back({{"name", u.name}, {"block", u.block}, {"offset", u.offset}, {"semantic", u.meaning}});
    }
    p["issues"] = issuesJson(r.issues);
    j["passes"].push_back(p);
  }
  return j;
}

}  // namespace slang_check
