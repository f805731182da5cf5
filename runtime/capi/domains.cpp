// Domains (Cg 2, Cg 3): the stage of each profile and program, a geometry
// program's primitives and output vertex count, a tessellation program's
// patches, and combined programs (cgCombinePrograms): copies of programs of
// different domains kept under one handle, drawn together by
// cgVKDrawPrograms (draw.cpp).
#include <algorithm>
#include <iterator>

#include "capi/state.h"

namespace cgvk::capi {
namespace {

struct DomainEntry {
  Stage stage;
  CGdomain domain;
  CGenum input, output;  // cgGetProgramInput/Output of a program that is not a geometry or evaluation program
};
constexpr DomainEntry kDomains[] = {
    {Stage::Vertex, CG_VERTEX_DOMAIN, CG_VERTEX, CG_VERTEX},
    {Stage::Fragment, CG_FRAGMENT_DOMAIN, CG_FRAGMENT, CG_FRAGMENT},
    {Stage::Geometry, CG_GEOMETRY_DOMAIN, CG_UNKNOWN, CG_UNKNOWN},
    {Stage::TessControl, CG_TESSELLATION_CONTROL_DOMAIN, CG_PATCH, CG_PATCH},
    {Stage::TessEval, CG_TESSELLATION_EVALUATION_DOMAIN, CG_PATCH, CG_UNKNOWN},
};

// The most programs a combined program holds: one of each domain.
constexpr int kMaxDomains = int(std::size(kDomains));

// The domain of a profile's stage (grammar/profiles.def, through compileProfile).
const DomainEntry* entryOf(CGprofile profile) {
  const cgc::Profile* compiled = compileProfile(profile);
  for (const DomainEntry& e : kDomains)
    if (compiled && e.stage == compiled->stage) return &e;
  return nullptr;
}

struct InputEntry {
  InputPrimitive primitive;
  CGenum cg;
};
constexpr InputEntry kInputs[] = {{InputPrimitive::Point, CG_POINT},
                                  {InputPrimitive::Line, CG_LINE},
                                  {InputPrimitive::LineAdj, CG_LINE_ADJ},
                                  {InputPrimitive::Triangle, CG_TRIANGLE},
                                  {InputPrimitive::TriangleAdj, CG_TRIANGLE_ADJ}};
struct OutputEntry {
  OutputPrimitive primitive;
  CGenum cg;
};
constexpr OutputEntry kOutputs[] = {
    {OutputPrimitive::Point, CG_POINT_OUT}, {OutputPrimitive::Line, CG_LINE_OUT}, {OutputPrimitive::Triangle, CG_TRIANGLE_OUT}};

// A compiled single-domain program, for cgGetProgramInput/Output; nullptr
// for a combined program or one that is not compiled (and fails to).
Program* compiledSingle(CGprogram handle) {
  Program* p = findProgram(handle);
  if (!p || p->isCombined() || !ensureCompiled(*p)) return nullptr;
  return p;
}

// The geometry program behind `handle`, or nullptr with the error recorded.
Program* geometryProgram(CGprogram handle) {
  Program* p = findProgram(handle);
  if (!p) return nullptr;
  if (entryOf(p->profile)->stage != Stage::Geometry) {
    setError(CG_INVALID_PROFILE_ERROR, "the output vertex count is a geometry program's (spirvg, glslg, gp4gp)",
             p->context);
    return nullptr;
  }
  return p;
}

// A domain program: a copy of `src` owned by `combined`, with its values,
// bindings, textures and buffers. Compiles `src`'s source when `src` is not
// compiled; nullptr (the error recorded) when that fails.
Program* addDomain(Program& combined, const Program& src) {
  auto d = std::make_unique<Program>();
  d->context = src.context;
  d->source = src.source;
  d->fileName = src.fileName;
  d->profile = src.profile;
  d->profileName = src.profileName;
  d->entry = src.entry;
  d->args = src.args;
  d->outputVertices = src.outputVertices;
  d->combinedIn = &combined;
  d->handle = registerObject(Kind::Program, d.get());
  Program* raw = d.get();
  combined.domains.push_back(std::move(d));
  if (!src.compiled) {
    if (compileProgram(*raw)) return raw;
    destroyProgram(raw);
    return nullptr;
  }
  raw->result = src.result;
  raw->options = src.options;
  raw->compileOptions = src.compileOptions;
  raw->compiled = true;
  buildParams(*raw);
  raw->values = src.values;
  for (size_t i = 0; i < raw->valueStamps.size(); ++i)
    raw->valueStamps[i] = src.valueStamps[i] ? nextStamp() : 0;
  raw->bindings = src.bindings;
  raw->textures = src.textures;
  raw->buffers = src.buffers;
  return raw;
}

CGprogram combine(int n, const CGprogram* list) {
  if (n <= 1 || n > kMaxDomains) {
    setError(CG_INVALID_DIMENSION_ERROR, "a combined program has 2 to " + std::to_string(kMaxDomains) +
                                             " programs; " + std::to_string(n) + " given");
    return nullptr;
  }
  if (!list) {
    setError(CG_INVALID_PARAMETER_ERROR, "the program list is NULL");
    return nullptr;
  }
  std::vector<Program*> programs;
  for (int i = 0; i < n; ++i) {
    Program* p = findProgram(list[i]);
    if (!p) return nullptr;
    programs.push_back(p);
  }
  Context* ctx = programs[0]->context;
  for (size_t i = 0; i < programs.size(); ++i) {
    const Program& p = *programs[i];
    const std::string which = "program " + std::to_string(i);
    std::string wrong;
    if (p.context != ctx) wrong = which + " belongs to another context than program 0";
    else if (p.isCombined()) wrong = which + " is a combined program: combine the programs it was made of";
    for (size_t j = 0; j < i && wrong.empty(); ++j)
      if (programs[j]->profile == p.profile)
        wrong = "programs " + std::to_string(j) + " and " + std::to_string(i) + " are both " + p.profileName +
                " programs: each must be of a different domain";
    if (!wrong.empty()) {
      setError(CG_INVALID_PARAMETER_ERROR, wrong, ctx);
      return nullptr;
    }
  }
  auto c = std::make_unique<Program>();
  c->context = ctx;
  c->handle = registerObject(Kind::Program, c.get());
  c->compiled = true;
  Program* combined = c.get();
  ctx->programs.push_back(std::move(c));
  for (Program* p : programs)
    if (!addDomain(*combined, *p)) {
      destroyProgram(combined);
      return nullptr;
    }
  return toHandle(combined);
}

}  // namespace
}  // namespace cgvk::capi

using namespace cgvk;
using namespace cgvk::capi;

extern "C" {

CGdomain cgGetProfileDomain(CGprofile profile) {
  const DomainEntry* e = entryOf(profile);
  return e ? e->domain : CG_UNKNOWN_DOMAIN;
}

CGdomain cgGetProgramDomain(CGprogram program) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  return p ? cgGetProfileDomain(p->profile) : CG_UNKNOWN_DOMAIN;
}

CGenum cgGetProgramInput(CGprogram program) {
  Guard g(apiMutex());
  Program* p = compiledSingle(program);
  if (!p) return CG_UNKNOWN;
  if (p->reflection().stage != Stage::Geometry) return entryOf(p->profile)->input;
  for (const InputEntry& e : kInputs)
    if (e.primitive == p->reflection().inputPrimitive) return e.cg;
  return CG_UNKNOWN;
}

CGenum cgGetProgramOutput(CGprogram program) {
  Guard g(apiMutex());
  Program* p = compiledSingle(program);
  if (!p) return CG_UNKNOWN;
  const Reflection& r = p->reflection();
  // An evaluation program: the primitives its tessellator makes.
  if (r.stage == Stage::TessEval)
    return r.pointMode ? CG_POINT_OUT : r.domain == TessDomain::Isolines ? CG_LINE_OUT : CG_TRIANGLE_OUT;
  if (r.stage != Stage::Geometry) return entryOf(p->profile)->output;
  for (const OutputEntry& e : kOutputs)
    if (e.primitive == p->reflection().outputPrimitive) return e.cg;
  return CG_UNKNOWN;
}

void cgSetProgramOutputVertices(CGprogram program, int vertices) {
  Guard g(apiMutex());
  Program* p = geometryProgram(program);
  if (!p) return;
  if (vertices != -1 && (vertices < 1 || uint32_t(vertices) > kMaxGeometryVertices)) {
    setError(CG_INVALID_PARAMETER_ERROR,
             "a geometry program emits 1 to " + std::to_string(kMaxGeometryVertices) + " vertices (or -1: what the "
                 "compiler finds); " + std::to_string(vertices) + " given",
             p->context);
    return;
  }
  const int before = p->outputVertices;
  p->outputVertices = vertices;
  if (p->compiled && before != vertices && !compileProgram(*p)) p->outputVertices = before;
}

int cgGetProgramOutputVertices(CGprogram program) {
  Guard g(apiMutex());
  Program* p = geometryProgram(program);
  return p ? p->outputVertices : -1;
}

CGprogram cgCombinePrograms(int n, const CGprogram* exeList) {
  Guard g(apiMutex());
  return combine(n, exeList);
}

CGprogram cgCombinePrograms2(const CGprogram exe1, const CGprogram exe2) {
  const CGprogram list[] = {exe1, exe2};
  return cgCombinePrograms(2, list);
}

CGprogram cgCombinePrograms3(const CGprogram exe1, const CGprogram exe2, const CGprogram exe3) {
  const CGprogram list[] = {exe1, exe2, exe3};
  return cgCombinePrograms(3, list);
}

CGprogram cgCombinePrograms4(const CGprogram exe1, const CGprogram exe2, const CGprogram exe3, const CGprogram exe4) {
  const CGprogram list[] = {exe1, exe2, exe3, exe4};
  return cgCombinePrograms(4, list);
}

CGprogram cgCombinePrograms5(const CGprogram exe1, const CGprogram exe2, const CGprogram exe3, const CGprogram exe4,
                             const CGprogram exe5) {
  const CGprogram list[] = {exe1, exe2, exe3, exe4, exe5};
  return cgCombinePrograms(5, list);
}

int cgGetNumProgramDomains(CGprogram program) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  if (!p) return 0;
  return p->isCombined() ? int(p->domains.size()) : 1;
}

CGprogram cgGetProgramDomainProgram(CGprogram program, int index) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  if (!p) return nullptr;
  const int count = p->isCombined() ? int(p->domains.size()) : 1;
  if (index < 0 || index >= count) {
    setError(CG_INVALID_PARAMETER_ERROR,
             "domain " + std::to_string(index) + " of a program of " + std::to_string(count) + " domain(s)", p->context);
    return nullptr;
  }
  return p->isCombined() ? toHandle(p->domains[size_t(index)].get()) : program;
}

CGprofile cgGetProgramDomainProfile(CGprogram program, int index) {
  Guard g(apiMutex());
  CGprogram domain = cgGetProgramDomainProgram(program, index);
  Program* p = domain ? findProgram(domain) : nullptr;
  return p ? p->profile : CG_PROFILE_UNKNOWN;
}

}  // extern "C"
