// Checking one input, a .slangp preset or a lone .slang file (a preset of
// one pass with no lookup textures), pass by pass as RetroArch loads it:
// the preset's keys, each pass's file and pragmas, the parameters and names
// of the whole preset, both stages' compiles and the interface rules.
#pragma once

#include "interface.h"
#include "issues.h"
#include "pragmas.h"
#include "preset.h"
#include "target.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace slang_check {

struct Options {
  Target target = Target::RetroArch1_14;
};

struct PassResult {
  unsigned index = 0;
  std::filesystem::path file;
  std::string alias;       // the preset's aliasN, else the file's #pragma name
  std::string format;      // the render target format RetroArch picks
  std::vector<Parameter> parameters;  // this file's #pragma parameters
  bool compiled = false;   // both stages compiled
  InterfaceSummary summary;  // meaningful when compiled
  Issues issues;
  bool ok() const { return !issues.hasErrors(); }
};

struct CheckResult {
  std::filesystem::path input;
  bool isPreset = false;
  ReadStatus status = ReadStatus::Ok;
  std::string why;      // when the input cannot be read or is not checked
  Issues presetIssues;  // the preset's keys; for a .slang, empty
  std::vector<PassResult> passes;
  // 0: every pass keeps every rule; 1: some rule is broken; 2: the input
  // cannot be read or checked.
  int exitCode() const;
};

CheckResult checkFile(const std::filesystem::path& path, const Options& options);

}  // namespace slang_check
