#include "pragmas.h"

#include "text.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>

namespace slang_check {
namespace {

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

struct ParsedParameter {
  std::optional<Parameter> parameter;
  std::string problem;   // why RetroArch rejects the line
  std::string trailing;  // text after the numbers, which RetroArch ignores
};

// The line as RetroArch's sscanf reads it:
//   #pragma parameter %63s "%63[^"]" %f %f %f [%f]
// an identifier of at most 63 characters, a description of 1 to 63
// characters in double quotes, then three or four numbers; with three the
// step is a tenth of (maximum - minimum).
ParsedParameter parseParameterLine(const std::string& line) {
  ParsedParameter out;
  size_t i = std::string("#pragma parameter ").size();
  auto skipSpace = [&] {
    while (i < line.size() && isSpace(line[i])) ++i;
  };
  skipSpace();
  size_t idStart = i;
  while (i < line.size() && !isSpace(line[i])) ++i;
  std::string id = line.substr(idStart, i - idStart);
  if (id.empty()) {
    out.problem = "no parameter name";
    return out;
  }
  if (id.size() > 63) {
    out.problem = "the name '" + id + "' is longer than the 63 characters RetroArch reads";
    return out;
  }
  skipSpace();
  if (i >= line.size() || line[i] != '"') {
    out.problem = "the name '" + id + "' must be followed by a description in double quotes";
    return out;
  }
  size_t close = line.find('"', i + 1);
  if (close == std::string::npos) {
    out.problem = "the description has no closing double quote";
    return out;
  }
  std::string description = line.substr(i + 1, close - i - 1);
  if (description.empty()) {
    out.problem = "the description is empty (RetroArch's sscanf needs at least one character)";
    return out;
  }
  if (description.size() > 63) {
    out.problem = "the description is " + std::to_string(description.size()) +
                  " characters long; RetroArch reads at most 63";
    return out;
  }
  i = close + 1;
  float values[4] = {0, 0, 0, 0};
  int count = 0;
  while (count < 4) {
    const char* start = line.c_str() + i;
    char* end = nullptr;
    float v = std::strtof(start, &end);
    if (end == start) break;
    values[count++] = v;
    i += size_t(end - start);
  }
  if (count < 3) {
    static const char* names[] = {"initial value", "minimum", "maximum"};
    out.problem = std::string("the ") + names[count] + " is missing or not a number (the form is NAME \"DESCRIPTION\" "
                  "INITIAL MINIMUM MAXIMUM [STEP])";
    return out;
  }
  Parameter p;
  p.id = id;
  p.description = description;
  p.initial = values[0];
  p.minimum = values[1];
  p.maximum = values[2];
  p.step = count == 4 ? values[3] : 0.1f * (values[2] - values[1]);
  out.parameter = p;
  out.trailing = std::string(trim(line.substr(i)));
  return out;
}

void checkParameter(const Parameter& p, const Origin& where, Issues& issues) {
  std::string at = describe(where) + ": #pragma parameter " + p.id;
  if (!(p.minimum <= p.maximum)) {
    issues.error("parameter-range", at + ": the minimum " + describeFloat(p.minimum) + " is above the maximum " +
                                        describeFloat(p.maximum));
  } else if (!(p.initial >= p.minimum && p.initial <= p.maximum)) {
    issues.error("parameter-default-range", at + ": the initial value " + describeFloat(p.initial) +
                                                " is outside [" + describeFloat(p.minimum) + ", " +
                                                describeFloat(p.maximum) + "]");
  }
  if (!(p.step > 0) && p.minimum < p.maximum)
    issues.warning("parameter-step", at + ": the step " + describeFloat(p.step) +
                                         " is not positive, so the menu cannot change the value");
  if (!isIdentifier(p.id))
    issues.warning("parameter-name", at + ": the name is not an identifier, so no uniform can carry it");
}

}  // namespace

bool sameParameter(const Parameter& a, const Parameter& b) {
  return a.id == b.id && a.description == b.description && a.initial == b.initial && a.minimum == b.minimum &&
         a.maximum == b.maximum && a.step == b.step;
}

std::string describeParameter(const Parameter& p) {
  return "\"" + p.description + "\" " + describeFloat(p.initial) + " " + describeFloat(p.minimum) + " " +
         describeFloat(p.maximum) + " " + describeFloat(p.step) + " (" + describe(p.origin) + ")";
}

std::optional<FormatKind> formatKind(const std::string& format) {
  // The spec's list (slang-shaders README, "#pragma format"), which is
  // glslang_util's table in RetroArch.
  static const std::map<std::string, FormatKind> formats = {
      {"R8_UNORM", FormatKind::Float},          {"R8_UINT", FormatKind::UInt},
      {"R8_SINT", FormatKind::SInt},            {"R8G8_UNORM", FormatKind::Float},
      {"R8G8_UINT", FormatKind::UInt},          {"R8G8_SINT", FormatKind::SInt},
      {"R8G8B8A8_UNORM", FormatKind::Float},    {"R8G8B8A8_UINT", FormatKind::UInt},
      {"R8G8B8A8_SINT", FormatKind::SInt},      {"R8G8B8A8_SRGB", FormatKind::Float},
      {"A2B10G10R10_UNORM_PACK32", FormatKind::Float}, {"A2B10G10R10_UINT_PACK32", FormatKind::UInt},
      {"R16_UINT", FormatKind::UInt},           {"R16_SINT", FormatKind::SInt},
      {"R16_SFLOAT", FormatKind::Float},        {"R16G16_UINT", FormatKind::UInt},
      {"R16G16_SINT", FormatKind::SInt},        {"R16G16_SFLOAT", FormatKind::Float},
      {"R16G16B16A16_UINT", FormatKind::UInt},  {"R16G16B16A16_SINT", FormatKind::SInt},
      {"R16G16B16A16_SFLOAT", FormatKind::Float}, {"R32_UINT", FormatKind::UInt},
      {"R32_SINT", FormatKind::SInt},           {"R32_SFLOAT", FormatKind::Float},
      {"R32G32_UINT", FormatKind::UInt},        {"R32G32_SINT", FormatKind::SInt},
      {"R32G32_SFLOAT", FormatKind::Float},     {"R32G32B32A32_UINT", FormatKind::UInt},
      {"R32G32B32A32_SINT", FormatKind::SInt},  {"R32G32B32A32_SFLOAT", FormatKind::Float},
  };
  auto it = formats.find(format);
  if (it == formats.end()) return std::nullopt;
  return it->second;
}

SlangMeta parsePragmas(const SlangText& text, Target target, Issues& issues) {
  SlangMeta meta;
  Origin nameAt, formatAt;
  for (size_t n = 0; n < text.lines.size(); ++n) {
    const std::string& line = text.lines[n];
    const Origin& at = text.origins[n];
    if (!startsWith(line, "#pragma")) {
      std::string_view t = trim(line);
      if (startsWith(t, "#pragma ") && at.line != 0)
        issues.warning("pragma-indented", describe(at) + ": RetroArch reads only pragmas at the start of a line; "
                                                         "this one is passed to glslang, which ignores it");
      continue;
    }
    if (startsWith(line, "#pragma name ")) {
      std::string value = line.substr(13);
      value.erase(0, value.find_first_not_of(' '));
      if (meta.name) {
        issues.error("pragma-name-duplicate", describe(at) + ": a second #pragma name (the first is " +
                                                  describe(nameAt) + ")");
        continue;
      }
      meta.name = value;
      nameAt = at;
      if (!isIdentifier(value))
        issues.warning("pragma-name-syntax", describe(at) + ": #pragma name " + quoteText(value) +
                                                 " is not an identifier, so no sampler or uniform can name it");
    } else if (startsWith(line, "#pragma format ")) {
      std::string value = line.substr(15);
      value.erase(0, value.find_first_not_of(' '));
      if (meta.format) {
        issues.error("pragma-format-duplicate", describe(at) + ": a second #pragma format (the first is " +
                                                    describe(formatAt) + ")");
        continue;
      }
      meta.format = value;
      formatAt = at;
      if (!formatKind(value))
        issues.error("pragma-format-unknown", describe(at) + ": #pragma format " + quoteText(value) +
                                                  " is not one of the formats RetroArch knows (R8G8B8A8_UNORM, "
                                                  "R16G16B16A16_SFLOAT, ... in the spec's list)");
    } else if (startsWith(line, "#pragma stage ")) {
      std::string value = line.substr(14);
      if (value == "vertex") meta.vertexStage = true;
      else if (value == "fragment") meta.fragmentStage = true;
      else
        issues.error("pragma-stage-unknown", describe(at) + ": #pragma stage " + quoteText(value) +
                                                 " is neither 'vertex' nor 'fragment'; RetroArch compiles the lines "
                                                 "under it in neither stage");
    } else if (startsWith(line, "#pragma parameter ")) {
      ParsedParameter parsed = parseParameterLine(line);
      if (!parsed.parameter) {
        issues.error("pragma-parameter-syntax", describe(at) + ": invalid #pragma parameter line: " + parsed.problem);
        continue;
      }
      Parameter p = *parsed.parameter;
      p.origin = at;
      if (!parsed.trailing.empty())
        issues.warning("pragma-parameter-trailing", describe(at) + ": RetroArch ignores " + quoteText(parsed.trailing) +
                                                        " after the numbers");
      auto same = std::find_if(meta.parameters.begin(), meta.parameters.end(),
                               [&](const Parameter& q) { return q.id == p.id; });
      if (same != meta.parameters.end()) {
        if (!sameParameter(*same, p))
          issues.error("parameter-mismatch", describe(at) + ": #pragma parameter " + p.id + " " +
                                                 describeParameter(p) + " differs from the earlier " +
                                                 describeParameter(*same) + "; RetroArch requires the same values");
        continue;
      }
      checkParameter(p, at, issues);
      meta.parameters.push_back(p);
    } else if (startsWith(line, "#pragma include_optional")) {
      if (target == Target::RetroArch1_14)
        issues.error("pragma-include-optional", describe(at) + ": #pragma include_optional is newer than RetroArch "
                                                               "1.14, which ignores it (use --retroarch=latest)");
    } else {
      for (const char* known : {"#pragma name", "#pragma format", "#pragma stage", "#pragma parameter"})
        if (startsWith(line, known))
          issues.warning("pragma-unread", describe(at) + ": RetroArch reads '" + std::string(known) +
                                              " ' only with one space after it; this line is ignored");
    }
  }
  if (!meta.vertexStage)
    issues.error("pragma-stage-missing", "no '#pragma stage vertex' line: RetroArch finds no vertex stage");
  if (!meta.fragmentStage)
    issues.error("pragma-stage-missing", "no '#pragma stage fragment' line: RetroArch finds no fragment stage");
  return meta;
}

}  // namespace slang_check
