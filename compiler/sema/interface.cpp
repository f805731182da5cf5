// The entry point's interface: varyings by semantic (parameters, connector
// struct members, the result), the uniform block and its std140 layout, and
// the samplers.
#include <algorithm>
#include <cctype>
#include <map>
#include <optional>

#include <set>

#include "sema/layout.h"
#include "sema/opaque.h"
#include "sema/sema_impl.h"
#include "sema/semantics.h"
#include "sema/walk.h"

namespace cgvk {

namespace {

// The constant components of an initializer, if it is made of constants.
bool constantComponents(const Expr* e, std::vector<double>* out) {
  if (!e) return false;
  switch (e->kind) {
    case ExprKind::IntLit: out->push_back(static_cast<double>(e->intValue)); return true;
    case ExprKind::FloatLit: out->push_back(e->floatValue); return true;
    case ExprKind::BoolLit: out->push_back(e->boolValue ? 1 : 0); return true;
    case ExprKind::Convert:
      if (e->type->components() != e->operands[0]->type->components()) {
        if (e->operands[0]->type->components() != 1 || !e->operands[0]->constant) return false;
        out->insert(out->end(), e->type->components(), e->operands[0]->constValue);
        return true;
      }
      return constantComponents(e->operands[0].get(), out);
    case ExprKind::Call:
      if (e->callKind != CallKind::Constructor) return false;
      if (e->operands.size() == 1 && e->operands[0]->type->components() == 1 && e->type->components() > 1) {
        std::vector<double> one;
        if (!constantComponents(e->operands[0].get(), &one)) return false;
        out->insert(out->end(), e->type->components(), one[0]);
        return true;
      }
      [[fallthrough]];
    case ExprKind::InitList:
      for (auto& o : e->operands)
        if (!constantComponents(o.get(), out)) return false;
      return true;
    default:
      if (e->constant && e->type && e->type->components() == 1) {
        out->push_back(e->constValue);
        return true;
      }
      return false;
  }
}

// Uniforms of one program: each is a member of the uniform block's struct,
// and SPIR-V allows 16,383 members (SPIR-V 2.17).
constexpr size_t kMaxUniforms = 16383;
// Bytes of the uniform block: Vulkan's maxUniformBufferRange is 65,536 on
// lavapipe and desktop drivers (the specification's minimum is 16,384). The
// bound also keeps the block's leaves few and its offsets far from overflow.
constexpr uint32_t kMaxUniformBlockBytes = 65536;

// Cg's buffers: indexes 0 to 15 (gp5's fourteen and more; each is a
// descriptor of its own).
constexpr uint32_t kMaxBuffers = 16;

void addLeaves(const Type* t, const std::string& path, uint32_t offset, bool referenced,
               std::vector<UniformMember>* out, BlockLayout layout) {
  Std140 l = std140Layout(t, layout);
  if (t->kind == TypeKind::Struct) {
    for (size_t i = 0; i < t->fields.size(); ++i)
      if (t->fields[i]->kind != TypeKind::Sampler)
        addLeaves(t->fields[i], path + "." + t->fieldNames[i], offset + l.fieldOffsets[i], referenced, out, layout);
    return;
  }
  if (t->kind == TypeKind::Array && (t->element->kind == TypeKind::Struct || t->element->kind == TypeKind::Array)) {
    for (uint32_t i = 0; i < t->arraySize; ++i)
      addLeaves(t->element, path + "[" + std::to_string(i) + "]", offset + i * l.arrayStride, referenced, out, layout);
    return;
  }
  UniformMember m;
  m.path = path;
  const Type* leaf = t->kind == TypeKind::Array ? t->element : t;
  m.type = leaf->valueType();
  m.offset = offset;
  m.size = l.size;
  m.arraySize = t->kind == TypeKind::Array ? t->arraySize : 0;
  m.arrayStride = l.arrayStride;
  m.matrixStride = l.matrixStride;
  m.rowMajor = true;
  m.referenced = referenced;
  out->push_back(std::move(m));
}

// A uniform's buffer semantic: BUFFER[n] gives n (the parser read it),
// BUFFER -1 (the lowest index free); nothing for any other semantic.
std::optional<int64_t> bufferSemantic(const SemanticSpec& sem) {
  std::string_view text = sem.text;
  std::string name(text.substr(0, sem.index >= 0 ? text.find('[') : text.size()));
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (name != "BUFFER") return std::nullopt;
  return sem.index;
}

// Whether a sampler of `t` sits in an array (arrays of samplers have no binding scheme here).
bool samplerInArray(const Type* t) {
  if (t->kind == TypeKind::Array) return holdsSampler(t->element);
  if (t->kind == TypeKind::Struct)
    for (const Type* f : t->fields)
      if (samplerInArray(f)) return true;
  return false;
}

// A field path that the entry reads of one of its parameters.
struct Read {
  const VarDecl* param;
  std::vector<int> path;
};

// Whether `reads` holds, for `param`, `path` or a path above it (a read of
// IN.uv covers IN.uv.x; the empty path, a whole use, covers every member).
bool covers(const std::vector<Read>& reads, const VarDecl* param, const std::vector<int>& path) {
  for (const Read& r : reads)
    if (r.param == param && r.path.size() <= path.size() && std::equal(r.path.begin(), r.path.end(), path.begin()))
      return true;
  return false;
}

// The field paths of each parameter that `body` reads: `IN.uv.x` reads IN's
// path {uv}, a whole use of `IN` the empty path (every member). A path
// under one already there (or equal to it) adds nothing and is left out, so
// the list holds at most each parameter's leaves however often they are read.
void collectReads(const Stmt* body, std::vector<Read>* reads) {
  forEachExpr(body, [&](const Expr* e) {
    const Expr* b = e;
    size_t depth = 0;
    while (b->kind == ExprKind::Member && b->memberKind == MemberKind::Field) {
      ++depth;
      b = b->operands[0].get();
    }
    if (b->kind != ExprKind::Name || !b->var) return true;
    if (!b->var->isParam) return false;
    std::vector<int> path(depth);
    for (const Expr* m = e; m != b; m = m->operands[0].get()) path[--depth] = m->fieldIndex;
    if (!covers(*reads, b->var, path)) reads->push_back({b->var, std::move(path)});
    return false;
  });
}

// Varyings written without a semantic take, in declaration order, the first
// TEXCOORDn (n rows for a matrix) whose locations no written semantic of
// the same direction holds (docs/language.md, "Varyings without a
// semantic"), as cgc bound them to a free texture coordinate. Past
// TEXCOORD7, where cgc's profiles had no more (C5041), they take the generic
// ATTR0-15 varyings, which Vulkan has room for.
void assignImplicitSemantics(DiagList& diags, std::vector<InterfaceVar>& vars, SemanticUse use) {
  static const struct {
    const char* base;
    uint32_t count;
  } kImplicit[] = {{"TEXCOORD", 8}, {"ATTR", 16}};
  std::set<int32_t> taken;
  auto span = [](const InterfaceVar& v) { return v.type->kind == TypeKind::Matrix ? v.type->rows : 1u; };
  for (const InterfaceVar& v : vars)
    if (!v.implicitSemantic && v.builtin.empty() && v.location >= 0)
      for (uint32_t r = 0; r < span(v); ++r) taken.insert(v.location + static_cast<int32_t>(r));
  for (InterfaceVar& v : vars) {
    if (!v.implicitSemantic) continue;
    bool placed = false;
    for (const auto& range : kImplicit)
      for (uint32_t n = 0; n + span(v) <= range.count && !placed; ++n) {
        bool known = false;
        auto info = resolveSemantic(range.base + std::to_string(n), use, &known);
        if (!info) break;
        bool free = true;
        for (uint32_t r = 0; r < span(v); ++r) free = free && !taken.count(info->location + static_cast<int32_t>(r));
        if (!free) continue;
        for (uint32_t r = 0; r < span(v); ++r) taken.insert(info->location + static_cast<int32_t>(r));
        v.semantic = info->canonical;
        v.location = info->location;
        placed = true;
      }
    if (!placed)
      diags.report(DiagId::NoResource, v.loc,
                   "cannot locate a free varying for '" + v.path +
                       "', which has no semantic: TEXCOORD0-7 and ATTR0-15 are all taken",
                   1);
  }
}

// Where a varying being walked comes from: its path ("IN.uv"), its semantic
// as written, the entry parameter (-1 for the result) and the fields down
// to it, its direction and where to report.
struct VaryingSite {
  std::string path;
  SemanticSpec semantic;
  int param = -1;
  std::vector<int> fields;
  bool output = false;
  Loc loc;
  // `flat`, `noperspective`, `centroid` on the parameter or a member, or a
  // semantic's suffix (TEXCOORD0.FLAT): the nearest one written applies.
  Interpolation interpolation = Interpolation::Default;
  uint32_t vertices = 0;  // a geometry program's AttribArray: one value a vertex

  // The site of member or element `i`, with its own path, semantic and place.
  VaryingSite below(int i, std::string suffix, SemanticSpec sem, Loc at,
                    Interpolation own = Interpolation::Default) const {
    VaryingSite s = *this;
    s.path += suffix;
    s.semantic = sem;
    s.fields.push_back(i);
    s.loc = at;
    if (own != Interpolation::Default) s.interpolation = own;
    if (sem.interpolation != Interpolation::Default) s.interpolation = sem.interpolation;
    return s;
  }
};

Interpolation interpolationOf(const VarDecl* v) {
  return v->semantic.interpolation != Interpolation::Default ? v->semantic.interpolation : v->interpolation;
}

// Builds one entry's interface: the varyings from its parameters, their
// connector structs and its result; the uniforms (globals, uniform
// parameters, uniform members of connectors) in block order; the samplers.
class InterfaceBuilder {
 public:
  InterfaceBuilder(FunctionDecl* entry, Stage stage, DiagList& diags)
      : entry_(entry), diags_(diags), iface_(std::make_unique<EntryInterface>()) {
    iface_->entry = entry;
    iface_->stage = stage;
    // What the entry reads of each parameter: connector members it never
    // reads need no semantic and no uniform place (libretro passes `orig
    // ORIG` for ORIG.texture alone).
    reads_.reserve(entry->params.size());
    collectReads(entry->body.get(), &reads_);
  }

  // Global uniforms come first, in declaration order, then uniform parameters.
  void addGlobals(const std::vector<TopLevel>& order) {
    for (const TopLevel& top : order) {
      if (top.kind != TopLevel::Kind::Var) continue;
      VarDecl* v = top.var;
      if (v->isUniform) addUniformValue(v, -1, {}, v->type, std::string(v->name));
      else iface_->staticGlobals.push_back(v);
    }
  }

  void addParameters() {
    for (size_t i = 0; i < entry_->params.size(); ++i) {
      VarDecl* p = entry_->params[i].get();
      int pi = static_cast<int>(i);
      if (p->isUniform || p->type->kind == TypeKind::Sampler) {  // samplers are uniform, `in` or not
        addUniformValue(p, pi, {}, p->type, std::string(p->name));
        continue;
      }
      VaryingSite site{std::string(p->name), p->semantic, pi, {}, false, p->loc, interpolationOf(p)};
      if (iface_->stage == Stage::Geometry) {
        // A geometry program's varyings are inputs: an AttribArray is one
        // input of the primitive's vertices; its outputs are emitVertex's
        // (an out parameter is reported with its parameters).
        if (p->dir == ParamDir::Out) continue;
        if (isAttribArray(p) && p->type->kind == TypeKind::Array) {
          site.vertices = p->type->arraySize;
          addVarying(p->type->element, site);
        } else {
          addVarying(p->type, site);
        }
        continue;
      }
      const bool tessellation = iface_->stage == Stage::TessControl || iface_->stage == Stage::TessEval;
      if (tessellation && p->dir == ParamDir::In && isAttribArray(p) && p->type->kind == TypeKind::Array) {
        // The patch's control points: one input of them all.
        site.vertices = p->type->arraySize;
        addVarying(p->type->element, site);
        continue;
      }
      if (p->dir != ParamDir::Out) addVarying(p->type, site);
      site.output = true;
      if (p->dir != ParamDir::In) addVarying(p->type, site);
    }
  }

  void addResult() {
    if (entry_->type->kind != TypeKind::Void && iface_->stage != Stage::Geometry)
      addVarying(entry_->type, {"return", entry_->semantic, -1, {}, true, entry_->loc, entry_->semantic.interpolation});
  }

  // Varyings without a semantic take the TEXCOORDn left free; then no two
  // may share a location, and no two outputs a semantic.
  void placeVaryings() {
    assignImplicitSemantics(diags_, iface_->inputs, semanticUse(iface_->stage, false));
    assignImplicitSemantics(diags_, iface_->outputs, semanticUse(iface_->stage, true));
    checkLocations(iface_->inputs, false);
    checkLocations(iface_->outputs, true);
    checkOutputs();
  }

  // The initializer of a global uniform, or the default of a uniform
  // parameter, is the value until the application sets one: the
  // reflection's `default`, split over the uniform's leaves in order. It must
  // be a compile-time constant (Cg 3.1, "Syntax For Parameters In Function
  // Definitions"): a value computed at run time would otherwise be 0.
  bool setDefaults(const UniformRoot& r, size_t first) {
    std::vector<UniformMember>& leaves = iface_->uniformLeaves;
    auto values = [&](size_t k) { return size_t(std::max<uint32_t>(leaves[k].arraySize, 1)) * leaves[k].type.components(); };
    std::vector<double> defaults;
    size_t total = 0;
    for (size_t k = first; k < leaves.size(); ++k) total += values(k);
    if (!constantComponents(r.var->init.get(), &defaults) || defaults.size() != total) {
      diags_.report(DiagId::NonConstantDefault, r.var->init->loc,
                    std::string(r.var->isGlobal ? "the initializer" : "the default") + " of uniform '" + r.name +
                        "' is not a compile-time constant; set it from the application instead",
                    r.var->init->length);
      return false;
    }
    size_t at = 0;
    for (size_t k = first; k < leaves.size(); ++k) {
      size_t n = values(k);
      leaves[k].defaultValue.assign(defaults.begin() + at, defaults.begin() + at + n);
      at += n;
    }
    return true;
  }

  // The uniform block (std140, members in the order added) and the
  // samplers' bindings; false past a limit or for a default that is not a
  // constant.
  bool placeUniforms();
  bool assignBuffers();
  // Bindings: the uniform block 0, the samplers from 1, then the buffers.
  void placeSamplers() {
    for (size_t i = 0; i < iface_->samplers.size(); ++i) iface_->samplers[i].binding = static_cast<uint32_t>(i + 1);
    for (size_t i = 0; i < iface_->buffers.size(); ++i)
      iface_->buffers[i].binding = static_cast<uint32_t>(iface_->samplers.size() + 1 + i);
  }

  std::unique_ptr<EntryInterface> take() { return std::move(iface_); }

 private:
  bool isRead(int param, const std::vector<int>& fields) const {
    return covers(reads_, entry_->params[param].get(), fields);
  }
  void addVarying(const Type* t, const VaryingSite& site);
  void addConnector(const Type* t, const VaryingSite& site);
  void addArrayElements(const Type* t, const VaryingSite& site);
  void addLeaf(const Type* t, const VaryingSite& site);
  bool resolveSemanticOf(const VaryingSite& site, SemanticUse use, SemanticInfo* info);
  void addUniformValue(VarDecl* v, int param, std::vector<int> fields, const Type* t, const std::string& name);
  void checkLocations(const std::vector<InterfaceVar>& vars, bool output);
  void checkOutputs();

  FunctionDecl* entry_;
  DiagList& diags_;
  std::unique_ptr<EntryInterface> iface_;
  std::vector<Read> reads_;
};

// Adds the varying leaves of `t`: a struct connector is flattened, an array
// takes one semantic an element.
void InterfaceBuilder::addVarying(const Type* t, const VaryingSite& site) {
  if (t->kind == TypeKind::Struct) return addConnector(t, site);
  // The tessellation levels are one array each (`float e[4] : EDGETESS`).
  if (t->kind == TypeKind::Array && site.semantic.present()) {
    const std::string c = canonicalSemantic(site.semantic.text);
    if (c == "EDGETESS" || c == "INNERTESS") return addLeaf(t, site);
  }
  if (t->kind == TypeKind::Array && (site.semantic.present() ? t->element->isNumeric()
                                                             : t->element->isNumeric() || t->element->kind == TypeKind::Struct))
    return addArrayElements(t, site);
  addLeaf(t, site);
}

void InterfaceBuilder::addConnector(const Type* t, const VaryingSite& site) {
  const StructDecl* sd = t->decl;
  for (size_t i = 0; i < t->fields.size(); ++i) {
    const VarDecl* field = sd->fields[i].get();
    VaryingSite member =
        site.below(static_cast<int>(i), "." + t->fieldNames[i], field->semantic, field->loc, field->interpolation);
    // `uniform` members and samplers of a connector are uniform inputs
    // (libretro's `struct orig { float2 tex_coord; uniform float2
    // video_size; uniform sampler2D texture; }`): the uniform block and
    // bindings, not varyings. Outputs carry neither.
    if (field->isUniform || holdsSampler(t->fields[i])) {
      if (!site.output && site.param >= 0 && isRead(site.param, member.fields))
        addUniformValue(entry_->params[site.param].get(), site.param, member.fields, t->fields[i], member.path);
      continue;
    }
    addVarying(t->fields[i], member);
  }
}

// Elements without a semantic each take a free TEXCOORDn (placeVaryings);
// `out float2 t[2] : TEXCOORD0` occupies TEXCOORD0 and TEXCOORD1: element i
// takes the semantic's index plus i.
void InterfaceBuilder::addArrayElements(const Type* t, const VaryingSite& site) {
  auto element = [&](uint32_t i, SemanticSpec sem) {
    addVarying(t->element, site.below(static_cast<int>(i), "[" + std::to_string(i) + "]", sem, site.loc));
  };
  const SemanticSpec& sem = site.semantic;
  if (!sem.present()) {
    for (uint32_t i = 0; i < t->arraySize; ++i) element(i, sem);
    return;
  }
  std::string text(sem.text);
  size_t d = text.size();
  while (d > 0 && std::isdigit(static_cast<unsigned char>(text[d - 1]))) --d;
  // More digits than any semantic has: the first element reports the
  // semantic as unknown, once (and no index is parsed that could overflow).
  if (text.size() - d > 3) return element(0, sem);
  uint32_t first = d < text.size() ? static_cast<uint32_t>(std::stoul(text.substr(d))) : 0;
  for (uint32_t i = 0; i < t->arraySize; ++i) {
    const std::string elementText = text.substr(0, d) + std::to_string(first + i);
    SemanticSpec es = sem;
    es.text = elementText;  // read only during the call below
    element(i, es);
  }
}

// The semantic as written, resolved for the stage and direction; reports
// and returns false when it is unknown there.
bool InterfaceBuilder::resolveSemanticOf(const VaryingSite& site, SemanticUse use, SemanticInfo* info) {
  const SemanticSpec& sem = site.semantic;
  bool known = false;
  auto resolved = resolveSemantic(sem.text, use, &known);
  if (resolved) {
    *info = *resolved;
    return true;
  }
  const auto length = static_cast<uint32_t>(sem.text.size());
  if (known)
    diags_.report(DiagId::SemanticStage, sem.loc,
                  "semantic '" + std::string(sem.text) + "' is not available for " + semanticUseName(use), length);
  else if (std::string range = semanticIndexRange(sem.text, use); !range.empty())
    diags_.report(DiagId::UnknownSemantic, sem.loc,
                  "unknown semantic '" + std::string(sem.text) + "': " + semanticUseName(use) + " has " + range, length);
  else
    diags_.report(DiagId::UnknownSemantic, sem.loc, "unknown semantic '" + std::string(sem.text) + "'", length);
  return false;
}

// One varying: a scalar, a vector or a float matrix with its semantic.
void InterfaceBuilder::addLeaf(const Type* t, const VaryingSite& site) {
  const SemanticSpec& sem = site.semantic;
  const std::string& path = site.path;
  if (!sem.present() && !site.output && site.param >= 0 && !isRead(site.param, site.fields)) {
    // A varying input the program never reads needs no semantic (cgc
    // accepted such placeholders, e.g. libretro's `in_vertex VIN`).
    return;
  }
  SemanticUse use = semanticUse(iface_->stage, site.output);
  if (!sem.present() && use == SemanticUse::FragmentOut) {
    diags_.report(DiagId::MissingSemantic, site.loc, "output '" + path + "' has no semantic", 1);
    return;
  }
  // Without a semantic, the varying takes the next free TEXCOORDn once
  // every written semantic is known (assignImplicitSemantics).
  SemanticInfo info;
  if (sem.present() && !resolveSemanticOf(site, use, &info)) return;
  // A float matrix varying spans one location per row (a float4x4 at
  // TEXCOORD4 takes TEXCOORD4..7), as on NVIDIA's profiles.
  bool matrixOk = t->kind == TypeKind::Matrix && t->isFloatLike() && info.builtin.empty() && t->rows >= 2 &&
                  t->cols >= 2;
  // EDGETESS and INNERTESS: arrays of levels (sema/check_tessellation.cpp checks their shape).
  const bool levels = info.builtin == "TessLevelOuter" || info.builtin == "TessLevelInner";
  if (!levels && (!t->isNumeric() || (t->kind == TypeKind::Matrix && !matrixOk) ||
                  (t->kind != TypeKind::Matrix && t->components() > 4))) {
    diags_.report(DiagId::UnsupportedFeature, site.loc,
                  "varying '" + path + "' of type '" + t->name +
                      "' is not supported; use a scalar, a vector or a float matrix with a located semantic",
                  1);
    return;
  }
  if (t->scalar == ScalarKind::Bool && info.builtin != "FrontFacing") {
    diags_.report(DiagId::IncompatibleTypes, site.loc, "varying '" + path + "' cannot be bool", 1);
    return;
  }
  InterfaceVar v;
  v.path = path;
  v.type = t;
  v.semantic = info.canonical;
  v.location = info.location;
  v.builtin = info.builtin;
  v.implicitSemantic = !sem.present();
  v.interpolation = site.interpolation;
  v.param = site.param;
  v.fieldPath = site.fields;
  v.vertices = site.vertices;
  v.loc = site.loc;
  (site.output ? iface_->outputs : iface_->inputs).push_back(std::move(v));
}

// A uniform value (a global, a uniform parameter, or a uniform member of a
// connector): each sampler in it is a binding named by its path, the rest
// one member of the block. Samplers of a global the program assigns are
// not inputs: lowering resolves them to the sampler assigned.
void InterfaceBuilder::addUniformValue(VarDecl* v, int param, std::vector<int> fields, const Type* t,
                                       const std::string& name) {
  if (samplerInArray(t)) {
    diags_.report(DiagId::UnsupportedFeature, v->loc,
                  "uniform '" + name + "' holds an array of samplers, which is not supported; declare each sampler",
                  static_cast<uint32_t>(v->name.size()));
    return;
  }
  for (const std::vector<int>& leaf : samplerLeaves(t)) {
    if (v->isGlobal && v->written) break;
    SamplerBinding s;
    s.path = name;
    s.type = t;
    for (int f : leaf) {
      s.path += "." + s.type->fieldNames[f];
      s.type = s.type->fields[f];
    }
    s.var = v;
    s.param = param;
    s.fieldPath = fields;
    s.fieldPath.insert(s.fieldPath.end(), leaf.begin(), leaf.end());
    iface_->samplers.push_back(std::move(s));
  }
  if (!holdsData(t)) return;
  UniformRoot r;
  r.var = v;
  r.param = param;
  r.fieldPath = std::move(fields);
  r.type = t;
  r.name = name;
  iface_->uniforms.push_back(std::move(r));
}

// Locations: inputs of one type at one location (TANGENT and TEXCOORD6
// alias) share a variable; anything else overlapping, a matrix's rows
// included, would be two variables at one location, which SPIR-V forbids.
void InterfaceBuilder::checkLocations(const std::vector<InterfaceVar>& vars, bool output) {
  std::map<int32_t, const InterfaceVar*> at;
  for (const InterfaceVar& v : vars) {
    if (!v.builtin.empty() || v.location < 0) continue;
    int32_t span = v.type->kind == TypeKind::Matrix ? static_cast<int32_t>(v.type->rows) : 1;
    for (int32_t l = v.location; l < v.location + span; ++l) {
      auto [it, inserted] = at.emplace(l, &v);
      const InterfaceVar& w = *it->second;
      if (inserted || (!output && w.location == v.location && w.type == v.type)) continue;
      if (output && w.semantic == v.semantic) break;  // reported by checkOutputs as one semantic twice
      size_t d = diags_.report(DiagId::DuplicateSemantic, v.loc,
                               std::string(output ? "outputs '" : "inputs '") + w.path + "' (" + w.semantic +
                                   ") and '" + v.path + "' (" + v.semantic + ") overlap at location " +
                                   std::to_string(l),
                               1);
      diags_.note(d, w.loc, "'" + w.path + "' is declared here");
      break;
    }
  }
}

// Each output semantic once; a vertex program writes POSITION.
void InterfaceBuilder::checkOutputs() {
  std::map<std::string, const InterfaceVar*> bySemantic;
  for (const InterfaceVar& o : iface_->outputs) {
    auto [it, inserted] = bySemantic.emplace(o.semantic, &o);
    if (inserted) continue;
    size_t d = diags_.report(DiagId::DuplicateSemantic, o.loc,
                             "outputs '" + it->second->path + "' and '" + o.path + "' are both bound to " + o.semantic, 1);
    diags_.note(d, it->second->loc, "'" + it->second->path + "' is declared here");
  }
  if (iface_->stage == Stage::Vertex && !bySemantic.count("POSITION"))
    diags_.report(DiagId::NoPositionOutput, entry_->loc,
                  "vertex program '" + entry_->name + "' writes no POSITION output",
                  static_cast<uint32_t>(entry_->name.size()));
}

// Cg's buffers: a uniform whose semantic is BUFFER[n] belongs to buffer n,
// one with BUFFER to the lowest index free; a named uniform block is one
// buffer (its members share it). False after an error.
bool InterfaceBuilder::assignBuffers() {
  std::vector<BufferBlock>& buffers = iface_->buffers;
  std::map<uint32_t, size_t> byIndex;
  std::map<std::string_view, size_t> byBlock;
  std::vector<UniformRoot*> automatic;
  bool ok = true;
  auto bad = [&](const UniformRoot& r, const std::string& message) {
    diags_.report(DiagId::BadBuffer, r.var->loc, message, static_cast<uint32_t>(r.var->name.size()));
    ok = false;
  };
  auto open = [&](uint32_t index, const UniformRoot& r) {
    BufferBlock b;
    b.name = r.var->uniformBlock.empty() ? r.name : std::string(r.var->uniformBlock);
    b.index = index;
    b.blockName = r.var->uniformBlock;
    b.loc = r.var->loc;
    byIndex[index] = buffers.size();
    if (!b.blockName.empty()) byBlock[b.blockName] = buffers.size();
    buffers.push_back(std::move(b));
    return buffers.size() - 1;
  };
  for (UniformRoot& r : iface_->uniforms) {
    if (!r.fieldPath.empty()) continue;  // a connector's uniform member: the uniform block
    std::optional<int64_t> index = bufferSemantic(r.var->semantic);
    if (!index && !r.var->uniformBlock.empty()) {
      if (r.var->semantic.present()) {
        bad(r, "uniform block '" + std::string(r.var->uniformBlock) + "' is bound to '" +
                   std::string(r.var->semantic.text) + "'; a uniform block is a buffer: BUFFER or BUFFER[n]");
        continue;
      }
      index = -1;
    }
    if (!index) continue;
    std::string what = r.var->uniformBlock.empty() ? "uniform '" + r.name + "'"
                                                   : "uniform block '" + std::string(r.var->uniformBlock) + "'";
    if (holdsSampler(r.type)) {
      bad(r, what + " holds a sampler; a buffer holds values only: declare the sampler outside it");
      continue;
    }
    if (*index >= int64_t(kMaxBuffers)) {
      bad(r, what + " is bound to " + std::string(r.var->semantic.text) + "; buffers are numbered 0 to " +
                 std::to_string(kMaxBuffers - 1));
      continue;
    }
    if (*index < 0) {
      automatic.push_back(&r);
      continue;
    }
    auto it = byIndex.find(uint32_t(*index));
    if (it == byIndex.end()) {
      r.buffer = static_cast<int>(open(uint32_t(*index), r));
      continue;
    }
    BufferBlock& b = buffers[it->second];
    if (b.blockName != r.var->uniformBlock) {
      std::string other = b.blockName.empty() ? "uniform '" + b.name + "'" : "uniform block '" + b.name + "'";
      bad(r, what + " and " + other + " are both bound to BUFFER[" + std::to_string(*index) + "]");
      continue;
    }
    r.buffer = static_cast<int>(it->second);
  }
  uint32_t next = 0;
  for (UniformRoot* r : automatic) {
    if (auto b = byBlock.find(r->var->uniformBlock); !r->var->uniformBlock.empty() && b != byBlock.end()) {
      r->buffer = static_cast<int>(b->second);
      continue;
    }
    while (byIndex.count(next)) ++next;
    if (next >= kMaxBuffers) {
      bad(*r, "no buffer index is left for uniform '" + r->name + "': the program binds all " +
                  std::to_string(kMaxBuffers));
      continue;
    }
    r->buffer = static_cast<int>(open(next, *r));
  }
  // By index (byIndex's order): the bindings follow it.
  std::vector<int> place(buffers.size());
  std::vector<BufferBlock> sorted;
  for (const auto& [index, at] : byIndex) {
    place[at] = static_cast<int>(sorted.size());
    sorted.push_back(std::move(buffers[at]));
  }
  buffers = std::move(sorted);
  for (UniformRoot& r : iface_->uniforms)
    if (r.buffer >= 0) r.buffer = place[size_t(r.buffer)];
  return ok;
}

bool InterfaceBuilder::placeUniforms() {
  std::vector<UniformRoot>& uniforms = iface_->uniforms;
  if (uniforms.size() > kMaxUniforms) {
    diags_.report(DiagId::LimitExceeded, uniforms[kMaxUniforms].var->loc,
                  "the program has " + std::to_string(uniforms.size()) + " uniforms, more than the limit of " +
                      std::to_string(kMaxUniforms));
    return false;
  }
  if (!assignBuffers()) return false;
  std::vector<UniformMember>& leaves = iface_->uniformLeaves;
  uint32_t offset = 0, members = 0;  // the uniform block's
  bool constantDefaults = true;
  for (UniformRoot& r : uniforms) {
    BufferBlock* buffer = r.buffer >= 0 ? &iface_->buffers[size_t(r.buffer)] : nullptr;
    BlockLayout layout = buffer ? BlockLayout::Registers : BlockLayout::Std140;
    uint32_t& end = buffer ? buffer->size : offset;
    Std140 l = std140Layout(r.type, layout);
    end = (end + l.align - 1) / l.align * l.align;
    if (end + l.size > kMaxUniformBlockBytes) {
      diags_.report(DiagId::LimitExceeded, r.var->loc,
                    "uniform '" + r.name + "' ends at byte " + std::to_string(end + l.size) + " of " +
                        (buffer ? "buffer " + std::to_string(buffer->index) : std::string("the uniform block")) +
                        ", past the limit of " + std::to_string(kMaxUniformBlockBytes) + " bytes",
                    static_cast<uint32_t>(r.var->name.size()));
      return false;
    }
    r.member = buffer ? buffer->members++ : members++;
    r.offset = end;
    size_t first = leaves.size();
    addLeaves(r.type, r.name, end, r.var->referenced, &leaves, layout);
    for (size_t k = first; k < leaves.size(); ++k) {
      leaves[k].parameter = r.param;
      if (buffer) leaves[k].buffer = static_cast<int32_t>(buffer->index);
    }
    if (r.var->init && !setDefaults(r, first)) constantDefaults = false;
    // `uniform float4x4 m : state.matrix.mvp`: the state path names the uniform too.
    std::string_view sem = r.var->semantic.text;
    if (r.fieldPath.empty() && leaves.size() == first + 1 && sem.size() > 6 && sem.substr(0, 6) == "state.")
      leaves[first].semantic = std::string(sem);
    end += l.size;
  }
  iface_->blockSize = members == 0 ? 0 : (offset + 15) / 16 * 16;
  for (BufferBlock& b : iface_->buffers) b.size = (b.size + 15) / 16 * 16;
  return constantDefaults;
}

}  // namespace

std::unique_ptr<EntryInterface> Checker::buildInterface(FunctionDecl* entry) {
  size_t errorsBefore = diags_.errorCount();
  InterfaceBuilder b(entry, opts_.stage, diags_);
  b.addGlobals(tu_.order);
  b.addParameters();
  b.addResult();
  b.placeVaryings();
  if (!b.placeUniforms()) return nullptr;
  b.placeSamplers();
  if (diags_.errorCount() > errorsBefore) return nullptr;
  return b.take();
}

}  // namespace cgvk
