// The effect as JSON, cgc -reflect's document for a .cgfx file (docs/cgc.md,
// "Effect reflection").
#include <nlohmann/json.hpp>

#include "effects/effect.h"

namespace cgvk::effects {

namespace {

using Json = nlohmann::ordered_json;

Json scalarJson(const Value& v, const Scalar& s) {
  if (!s.enumerant.empty()) return s.enumerant;
  if (v.type == Value::Type::Bool) return s.number != 0;
  if (v.type == Value::Type::Int) return static_cast<int64_t>(s.number);
  return s.number;
}

// A scalar as itself, a vector as an array, a matrix as an array of rows;
// a string as a string, a reference as {"parameter": name}, NULL as null.
Json valueJson(const Value& v) {
  switch (v.type) {
    case Value::Type::None: return nullptr;
    case Value::Type::Null: return nullptr;
    case Value::Type::String: return v.text;
    case Value::Type::Reference: return Json{{"parameter", v.text}};
    default: break;
  }
  if (v.scalars.size() == 1) return scalarJson(v, v.scalars[0]);
  Json all = Json::array();
  if (v.rows > 1 && v.columns > 0 && v.scalars.size() == size_t{v.rows} * v.columns) {
    for (size_t r = 0; r < v.rows; ++r) {
      Json row = Json::array();
      for (size_t c = 0; c < v.columns; ++c) row.push_back(scalarJson(v, v.scalars[r * v.columns + c]));
      all.push_back(row);
    }
    return all;
  }
  for (const Scalar& s : v.scalars) all.push_back(scalarJson(v, s));
  return all;
}

Json annotationsJson(const std::vector<Annotation>& list) {
  Json a = Json::array();
  for (const Annotation& x : list) a.push_back({{"name", x.name}, {"type", x.type}, {"value", valueJson(x.value)}});
  return a;
}

Json statesJson(const std::vector<StateAssignment>& list) {
  Json a = Json::array();
  for (const StateAssignment& s : list) {
    Json j;
    j["state"] = s.state;
    if (!s.known) j["application"] = true;
    if (s.index) j["index"] = s.index->source;
    j["expression"] = s.expression.source;
    if (!s.programArray.empty()) {
      j["programArray"] = s.programArray;
      j["choices"] = s.choices;
    }
    if (s.program >= 0) j["program"] = s.program;
    else j["value"] = valueJson(s.value);
    j["line"] = s.place.line;
    a.push_back(std::move(j));
  }
  return a;
}

}  // namespace

std::string effectJson(const EffectResult& r, const std::vector<std::string>& reflections,
                       const std::vector<std::string>& errors) {
  const Effect& e = r.effect;
  Json doc;
  Json params = Json::array();
  for (const Parameter& p : e.parameters) {
    Json j;
    j["name"] = p.name;
    j["type"] = p.type;
    j["semantic"] = p.semantic;
    j["annotations"] = annotationsJson(p.annotations);
    j["default"] = p.initializer ? valueJson(p.value) : Json(nullptr);
    if (p.initializer) j["initializer"] = p.initializer->source;
    if (p.type.rfind("sampler", 0) == 0) j["samplerState"] = statesJson(p.samplerStates);
    if (!p.programs.empty()) j["programs"] = p.programs;
    j["line"] = p.place.line;
    params.push_back(std::move(j));
  }
  doc["parameters"] = std::move(params);

  Json programs = Json::array();
  for (size_t k = 0; k < e.programs.size(); ++k) {
    const CompileStatement& c = e.programs[k];
    Json j;
    j["index"] = k;
    j["domain"] = domainName(c.domain);
    j["profile"] = c.profile;
    j["target"] = c.targetProfile.empty() ? Json(nullptr) : Json(c.targetProfile);
    if (!c.options.empty()) j["options"] = c.options;
    j["entry"] = c.entry;
    Json args = Json::array();
    for (const Expr& a : c.arguments) args.push_back(a.source);
    j["arguments"] = std::move(args);
    j["line"] = c.place.line;
    std::string reflection = k < reflections.size() ? reflections[k] : std::string();
    j["reflection"] = reflection.empty() ? Json(nullptr) : Json::parse(reflection, nullptr, false);
    std::string error = k < errors.size() ? errors[k] : std::string();
    if (!error.empty()) j["error"] = error;
    programs.push_back(std::move(j));
  }

  Json techniques = Json::array();
  for (const Technique& t : e.techniques) {
    Json passes = Json::array();
    for (const Pass& p : t.passes) {
      Json progs = Json::array();
      for (const StateAssignment& s : p.states)
        if (s.program >= 0) progs.push_back(programs[static_cast<size_t>(s.program)]);
      passes.push_back({{"name", p.name.empty() ? Json(nullptr) : Json(p.name)},
                        {"annotations", annotationsJson(p.annotations)},
                        {"states", statesJson(p.states)},
                        {"programs", std::move(progs)},
                        {"line", p.place.line}});
    }
    techniques.push_back({{"name", t.name.empty() ? Json(nullptr) : Json(t.name)},
                          {"annotations", annotationsJson(t.annotations)},
                          {"passes", std::move(passes)},
                          {"line", t.place.line}});
  }
  doc["techniques"] = std::move(techniques);
  doc["programs"] = std::move(programs);
  // Strings of the file need not be UTF-8: invalid bytes become U+FFFD, not an exception.
  return doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace cgvk::effects
