// The entry point's interface: varyings by semantic (parameters, connector
// struct members, the result), the uniform block and its std140 layout, and
// the samplers.
#include <algorithm>
#include <cctype>
#include <functional>
#include <map>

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

void addLeaves(const Type* t, const std::string& path, uint32_t offset, bool referenced,
               std::vector<UniformMember>* out) {
  Std140 l = std140Layout(t);
  if (t->kind == TypeKind::Struct) {
    for (size_t i = 0; i < t->fields.size(); ++i)
      if (t->fields[i]->kind != TypeKind::Sampler)
        addLeaves(t->fields[i], path + "." + t->fieldNames[i], offset + l.fieldOffsets[i], referenced, out);
    return;
  }
  if (t->kind == TypeKind::Array && (t->element->kind == TypeKind::Struct || t->element->kind == TypeKind::Array)) {
    for (uint32_t i = 0; i < t->arraySize; ++i)
      addLeaves(t->element, path + "[" + std::to_string(i) + "]", offset + i * l.arrayStride, referenced, out);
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

// TEXCOORD0..7: the indices a varying without a semantic may take.
constexpr uint32_t kImplicitTexcoords = 8;

// Varyings written without a semantic take, in declaration order, the first
// TEXCOORDn (n rows for a matrix) whose locations no written semantic of
// the same direction holds (docs/language.md, "Varyings without a
// semantic"), as cgc bound them to a free texture coordinate; none left is
// C5041 as in cgc.
void assignImplicitSemantics(DiagList& diags, std::vector<InterfaceVar>& vars, SemanticUse use) {
  std::set<int32_t> taken;
  auto span = [](const InterfaceVar& v) { return v.type->kind == TypeKind::Matrix ? v.type->rows : 1u; };
  for (const InterfaceVar& v : vars)
    if (!v.implicitSemantic && v.builtin.empty() && v.location >= 0)
      for (uint32_t r = 0; r < span(v); ++r) taken.insert(v.location + static_cast<int32_t>(r));
  for (InterfaceVar& v : vars) {
    if (!v.implicitSemantic) continue;
    bool placed = false;
    for (uint32_t n = 0; n + span(v) <= kImplicitTexcoords && !placed; ++n) {
      bool known = false;
      auto info = resolveSemantic("TEXCOORD" + std::to_string(n), use, &known);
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
                   "cannot locate a free TEXCOORD for '" + v.path + "', which has no semantic: TEXCOORD0-" +
                       std::to_string(kImplicitTexcoords - 1) + " are all taken",
                   1);
  }
}

}  // namespace

std::unique_ptr<EntryInterface> Checker::buildInterface(FunctionDecl* entry) {
  auto iface = std::make_unique<EntryInterface>();
  iface->entry = entry;
  iface->stage = opts_.stage;
  bool vertex = opts_.stage == Stage::Vertex;
  std::map<std::string, const InterfaceVar*> outputBySemantic;
  size_t errorsBefore = diags_.errorCount();

  // Adds the varying leaves of `t` (a struct connector is flattened).
  // What the entry reads of each parameter: connector members it never
  // reads need no semantic and no uniform place (libretro passes `orig ORIG`
  // for ORIG.texture alone).
  std::vector<Read> reads;
  reads.reserve(entry->params.size());
  collectReads(entry->body.get(), &reads);
  auto isRead = [&](int param, const std::vector<int>& fields) {
    return covers(reads, entry->params[param].get(), fields);
  };
  std::function<void(VarDecl*, int, std::vector<int>, const Type*, const std::string&)> addUniformValue;
  std::function<void(const Type*, const std::string&, const SemanticSpec&, int, std::vector<int>, bool, Loc)> add =
      [&](const Type* t, const std::string& path, const SemanticSpec& sem, int param, std::vector<int> fields,
          bool output, Loc loc) {
        if (t->kind == TypeKind::Struct) {
          const StructDecl* sd = t->decl;
          for (size_t i = 0; i < t->fields.size(); ++i) {
            auto f = fields;
            f.push_back(static_cast<int>(i));
            std::string fieldPath = path + "." + t->fieldNames[i];
            // `uniform` members and samplers of a connector are uniform
            // inputs (libretro's `struct orig { float2 tex_coord; uniform
            // float2 video_size; uniform sampler2D texture; }`): the uniform
            // block and bindings, not varyings. Outputs carry neither.
            if (sd->fields[i]->isUniform || holdsSampler(t->fields[i])) {
              if (!output && param >= 0 && isRead(param, f))
                addUniformValue(entry->params[param].get(), param, f, t->fields[i], fieldPath);
              continue;
            }
            add(t->fields[i], fieldPath, sd->fields[i]->semantic, param, f, output, sd->fields[i]->loc);
          }
          return;
        }
        if (t->kind == TypeKind::Array && !sem.present() && (t->element->isNumeric() || t->element->kind == TypeKind::Struct)) {
          // Elements without a semantic each take a free TEXCOORDn (below).
          for (uint32_t i = 0; i < t->arraySize; ++i) {
            auto f = fields;
            f.push_back(static_cast<int>(i));
            add(t->element, path + "[" + std::to_string(i) + "]", sem, param, f, output, loc);
          }
          return;
        }
        if (t->kind == TypeKind::Array && t->element->isNumeric() && sem.present()) {
          // `out float2 t[2] : TEXCOORD0` occupies TEXCOORD0 and TEXCOORD1:
          // element i takes the semantic's index plus i.
          std::string text(sem.text);
          size_t d = text.size();
          while (d > 0 && std::isdigit(static_cast<unsigned char>(text[d - 1]))) --d;
          // More digits than any semantic has: the first element reports the
          // semantic as unknown, once (and no index is parsed that could overflow).
          if (text.size() - d > 3) {
            fields.push_back(0);
            return add(t->element, path + "[0]", sem, param, fields, output, loc);
          }
          uint32_t first = d < text.size() ? static_cast<uint32_t>(std::stoul(text.substr(d))) : 0;
          for (uint32_t i = 0; i < t->arraySize; ++i) {
            const std::string elementText = text.substr(0, d) + std::to_string(first + i);
            SemanticSpec es = sem;
            es.text = elementText;  // read only during the call below
            auto f = fields;
            f.push_back(static_cast<int>(i));
            add(t->element, path + "[" + std::to_string(i) + "]", es, param, f, output, loc);
          }
          return;
        }
        if (!sem.present() && !output && param >= 0 && !isRead(param, fields)) {
          // A varying input the program never reads needs no semantic (cgc
          // accepted such placeholders, e.g. libretro's `in_vertex VIN`).
          return;
        }
        SemanticUse use = vertex ? (output ? SemanticUse::VertexOut : SemanticUse::VertexIn)
                                 : (output ? SemanticUse::FragmentOut : SemanticUse::FragmentIn);
        if (!sem.present() && use == SemanticUse::FragmentOut) {
          diags_.report(DiagId::MissingSemantic, loc, "output '" + path + "' has no semantic", 1);
          return;
        }
        // Without a semantic, the varying takes the next free TEXCOORDn once
        // every written semantic is known (assignImplicitSemantics).
        SemanticInfo info;
        if (sem.present()) {
          bool known = false;
          auto resolved = resolveSemantic(sem.text, use, &known);
          if (!resolved) {
            if (known)
              diags_.report(DiagId::SemanticStage, sem.loc,
                            "semantic '" + std::string(sem.text) + "' is not available for " + semanticUseName(use),
                            static_cast<uint32_t>(sem.text.size()));
            else if (std::string range = semanticIndexRange(sem.text, use); !range.empty())
              diags_.report(DiagId::UnknownSemantic, sem.loc,
                            "unknown semantic '" + std::string(sem.text) + "': " + semanticUseName(use) + " has " + range,
                            static_cast<uint32_t>(sem.text.size()));
            else
              diags_.report(DiagId::UnknownSemantic, sem.loc, "unknown semantic '" + std::string(sem.text) + "'",
                            static_cast<uint32_t>(sem.text.size()));
            return;
          }
          info = *resolved;
        }
        // A float matrix varying spans one location per row (a float4x4 at
        // TEXCOORD4 takes TEXCOORD4..7), as on NVIDIA's profiles.
        bool matrixOk = t->kind == TypeKind::Matrix && t->isFloatLike() && info.builtin.empty() && t->rows >= 2 &&
                        t->cols >= 2;
        if (!t->isNumeric() || (t->kind == TypeKind::Matrix && !matrixOk) ||
            (t->kind != TypeKind::Matrix && t->components() > 4)) {
          diags_.report(DiagId::UnsupportedFeature, loc,
                        "varying '" + path + "' of type '" + t->name +
                            "' is not supported; use a scalar, a vector or a float matrix with a located semantic",
                        1);
          return;
        }
        if (t->scalar == ScalarKind::Bool && info.builtin != "FrontFacing") {
          diags_.report(DiagId::IncompatibleTypes, loc, "varying '" + path + "' cannot be bool", 1);
          return;
        }
        InterfaceVar v;
        v.path = path;
        v.type = t;
        v.semantic = info.canonical;
        v.location = info.location;
        v.builtin = info.builtin;
        v.implicitSemantic = !sem.present();
        v.param = param;
        v.fieldPath = std::move(fields);
        v.loc = loc;
        if (output) {
          iface->outputs.push_back(std::move(v));
        } else {
          iface->inputs.push_back(std::move(v));
        }
      };

  // A uniform value (a global, a uniform parameter, or a uniform member of a
  // connector): each sampler in it is a binding named by its path, the rest
  // one member of the block. Samplers of a global the program assigns are
  // not inputs: lowering resolves them to the sampler assigned.
  addUniformValue =
      [&](VarDecl* v, int param, std::vector<int> fields, const Type* t, const std::string& name) {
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
          iface->samplers.push_back(std::move(s));
        }
        if (!holdsData(t)) return;
        UniformRoot r;
        r.var = v;
        r.param = param;
        r.fieldPath = std::move(fields);
        r.type = t;
        r.name = name;
        iface->uniforms.push_back(std::move(r));
      };
  auto addUniform = [&](VarDecl* v, int param) { addUniformValue(v, param, {}, v->type, std::string(v->name)); };

  // Global uniforms come first, in declaration order, then uniform parameters.
  for (TopLevel& top : tu_.order) {
    if (top.kind != TopLevel::Kind::Var) continue;
    VarDecl* v = top.var;
    if (v->isUniform) addUniform(v, -1);
    else iface->staticGlobals.push_back(v);
  }
  for (size_t i = 0; i < entry->params.size(); ++i) {
    VarDecl* p = entry->params[i].get();
    int pi = static_cast<int>(i);
    if (p->isUniform || p->type->kind == TypeKind::Sampler) {  // samplers are uniform, `in` or not
      addUniform(p, pi);
      continue;
    }
    if (p->dir != ParamDir::Out) add(p->type, std::string(p->name), p->semantic, pi, {}, false, p->loc);
    if (p->dir != ParamDir::In) add(p->type, std::string(p->name), p->semantic, pi, {}, true, p->loc);
  }
  if (entry->type->kind != TypeKind::Void) add(entry->type, "return", entry->semantic, -1, {}, true, entry->loc);

  assignImplicitSemantics(diags_, iface->inputs, vertex ? SemanticUse::VertexIn : SemanticUse::FragmentIn);
  assignImplicitSemantics(diags_, iface->outputs, vertex ? SemanticUse::VertexOut : SemanticUse::FragmentOut);

  // Locations: inputs of one type at one location (TANGENT and TEXCOORD6
  // alias) share a variable; anything else overlapping, a matrix's rows
  // included, would be two variables at one location, which SPIR-V forbids.
  auto checkLocations = [&](const std::vector<InterfaceVar>& vars, bool output) {
    std::map<int32_t, const InterfaceVar*> at;
    for (const InterfaceVar& v : vars) {
      if (!v.builtin.empty() || v.location < 0) continue;
      int32_t span = v.type->kind == TypeKind::Matrix ? static_cast<int32_t>(v.type->rows) : 1;
      for (int32_t l = v.location; l < v.location + span; ++l) {
        auto [it, inserted] = at.emplace(l, &v);
        const InterfaceVar& w = *it->second;
        if (inserted || (!output && w.location == v.location && w.type == v.type)) continue;
        if (output && w.semantic == v.semantic) break;  // reported below as one semantic twice
        size_t d = diags_.report(DiagId::DuplicateSemantic, v.loc,
                                 std::string(output ? "outputs '" : "inputs '") + w.path + "' (" + w.semantic +
                                     ") and '" + v.path + "' (" + v.semantic + ") overlap at location " +
                                     std::to_string(l),
                                 1);
        diags_.note(d, w.loc, "'" + w.path + "' is declared here");
        break;
      }
    }
  };
  checkLocations(iface->inputs, false);
  checkLocations(iface->outputs, true);

  for (const InterfaceVar& o : iface->outputs) {
    auto [it, inserted] = outputBySemantic.emplace(o.semantic, &o);
    if (!inserted) {
      size_t d = diags_.report(DiagId::DuplicateSemantic, o.loc,
                               "outputs '" + it->second->path + "' and '" + o.path + "' are both bound to " + o.semantic,
                               1);
      diags_.note(d, it->second->loc, "'" + it->second->path + "' is declared here");
    }
  }
  if (vertex && !outputBySemantic.count("POSITION"))
    diags_.report(DiagId::NoPositionOutput, entry->loc,
                  "vertex program '" + entry->name + "' writes no POSITION output", static_cast<uint32_t>(entry->name.size()));

  // The uniform block: std140, members in the order above.
  if (iface->uniforms.size() > kMaxUniforms) {
    diags_.report(DiagId::LimitExceeded, iface->uniforms[kMaxUniforms].var->loc,
                  "the program has " + std::to_string(iface->uniforms.size()) + " uniforms, more than the limit of " +
                      std::to_string(kMaxUniforms));
    return nullptr;
  }
  uint32_t offset = 0;
  for (size_t i = 0; i < iface->uniforms.size(); ++i) {
    UniformRoot& r = iface->uniforms[i];
    Std140 l = std140Layout(r.type);
    offset = (offset + l.align - 1) / l.align * l.align;
    if (offset + l.size > kMaxUniformBlockBytes) {
      diags_.report(DiagId::LimitExceeded, r.var->loc,
                    "uniform '" + r.name + "' ends at byte " + std::to_string(offset + l.size) +
                        " of the uniform block, past the limit of " + std::to_string(kMaxUniformBlockBytes) + " bytes",
                    static_cast<uint32_t>(r.var->name.size()));
      return nullptr;
    }
    r.member = static_cast<uint32_t>(i);
    r.offset = offset;
    size_t first = iface->uniformLeaves.size();
    addLeaves(r.type, r.name, offset, r.var->referenced, &iface->uniformLeaves);
    for (size_t k = first; k < iface->uniformLeaves.size(); ++k) iface->uniformLeaves[k].parameter = r.param;
    std::vector<double> defaults;
    if (r.var->isGlobal && r.var->init && constantComponents(r.var->init.get(), &defaults) &&
        iface->uniformLeaves.size() == first + 1)
      iface->uniformLeaves[first].defaultValue = defaults;
    offset += l.size;
  }
  iface->blockSize = (offset + 15) / 16 * 16;
  if (iface->uniforms.empty()) iface->blockSize = 0;
  for (size_t i = 0; i < iface->samplers.size(); ++i) iface->samplers[i].binding = static_cast<uint32_t>(i + 1);

  if (diags_.errorCount() > errorsBefore) return nullptr;
  return iface;
}

}  // namespace cgvk
