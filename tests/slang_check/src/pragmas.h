// The #pragma lines RetroArch reads from a .slang file's expanded text
// (glslang_parse_meta): name, parameter, format, stage; and the render
// target formats the spec lists.
#pragma once

#include "issues.h"
#include "slang_source.h"
#include "target.h"

#include <optional>
#include <string>
#include <vector>

namespace slang_check {

struct Parameter {
  std::string id;
  std::string description;
  float initial = 0, minimum = 0, maximum = 0, step = 0;
  Origin origin;
};

struct SlangMeta {
  std::optional<std::string> name;
  std::optional<std::string> format;
  std::vector<Parameter> parameters;  // in order, each id once
  bool vertexStage = false;
  bool fragmentStage = false;
};

SlangMeta parsePragmas(const SlangText& text, Target target, Issues& issues);

// The same parameter declared again must agree in every field (RetroArch
// compares description, initial, minimum, maximum and step).
bool sameParameter(const Parameter& a, const Parameter& b);
std::string describeParameter(const Parameter& p);

enum class FormatKind { Float, UInt, SInt };
// The formats of the spec's "#pragma format" list; nothing for other names.
std::optional<FormatKind> formatKind(const std::string& format);

}  // namespace slang_check
