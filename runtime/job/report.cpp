// cgvk-run's output document; see renderOutputs in job.h.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "program/varyings.h"
#include "job/job.h"

namespace cgvk::run {
namespace {

using json = nlohmann::json;

// The shortest decimal that reads back as `f`, as a JSON number: 0.53f
// prints as 0.53, not as the double 0.5299999713897705.
json floatValue(float f) {
  if (std::isnan(f)) return "nan";
  if (std::isinf(f)) return f > 0 ? "inf" : "-inf";
  char text[32];
  for (int precision = 6; precision <= 9; ++precision) {
    std::snprintf(text, sizeof text, "%.*g", precision, double(f));
    if (std::strtof(text, nullptr) == f) break;  // 9 digits always round-trip a float
  }
  return std::strtod(text, nullptr);
}

// One vertex's values: a number for scalars, a list for vectors, a list of
// rows for matrices.
json vertexValue(const Varying& out, const std::vector<float>& floats, const std::vector<int32_t>& ints, size_t first) {
  bool integers = program::isIntegerKind(out.type.scalar);
  auto at = [&](size_t k) -> json {
    if (!integers) return floatValue(floats[first + k]);
    if (out.type.scalar == ScalarKind::UInt) return static_cast<uint32_t>(ints[first + k]);
    return ints[first + k];
  };
  if (out.type.components() == 1) return at(0);
  json v = json::array();
  if (out.type.matrix) {
    for (uint32_t r = 0; r < out.type.rows; ++r) {
      json row = json::array();
      for (uint32_t c = 0; c < out.type.columns; ++c) row.push_back(at(r * out.type.columns + c));
      v.push_back(std::move(row));
    }
  } else {
    for (uint32_t k = 0; k < out.type.components(); ++k) v.push_back(at(k));
  }
  return v;
}

}  // namespace

std::string renderOutputs(const std::string& device, const std::vector<Varying>& outputs, uint32_t count,
                          const OutputReader& read, const std::string& members) {
  std::string text = "{\n  \"device\": " + json(device).dump() + ",\n" + members + "  \"outputs\": [";
  for (size_t i = 0; i < outputs.size(); ++i) {
    const Varying& out = outputs[i];
    std::vector<float> floats;
    std::vector<int32_t> ints;
    if (program::isIntegerKind(out.type.scalar)) ints = read.ints(out);
    else floats = read.floats(out);
    text += i ? ",\n" : "\n";
    text += "    {\"name\": " + json(out.name).dump() + ", \"semantic\": " + json(out.semantic).dump() +
            ", \"type\": " + json(typeName(out.type)).dump() + ", \"values\": [";
    uint32_t comps = out.type.components();
    for (uint32_t v = 0; v < count; ++v) {
      text += v ? ",\n      " : "\n      ";
      text += vertexValue(out, floats, ints, size_t(v) * comps).dump();
    }
    text += count ? "\n    ]}" : "]}";
  }
  text += outputs.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return text;
}

std::string renderOutputs(const VertexProgram& program) {
  // By name: an output's name is unique, its semantic need not be spelled
  // the way findVaryings would pick it first.
  OutputReader read{[&](const Varying& out) { return program.output(out.name); },
                    [&](const Varying& out) { return program.outputInts(out.name); }};
  return renderOutputs(program.device()->info().name, program.reflection().outputs, program.vertexCount(), read);
}

}  // namespace cgvk::run
