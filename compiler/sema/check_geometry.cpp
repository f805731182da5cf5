// Geometry programs (Cg 3.1, gp4gp and gp5gp): the primitives the words
// before the entry name (`TRIANGLE LINE_OUT void main(...)`), which give
// AttribArray<T> its length; emitVertex(v : SEMANTIC, ...) and
// restartStrip(); the entry's parameters; the outputs that the emitVertex
// calls it reaches write, by semantic; and the vertices it emits.
#include "sema/sema_impl.h"
#include "sema/semantics.h"
#include "sema/walk.h"

namespace cgvk {

bool isAttribArray(const VarDecl* v) { return v->typeSpec.name.substr(0, 12) == "AttribArray<"; }

namespace {

std::optional<InputPrimitive> inputPrimitiveWord(std::string_view w) {
  for (auto p : {InputPrimitive::Point, InputPrimitive::Line, InputPrimitive::LineAdj, InputPrimitive::Triangle,
                 InputPrimitive::TriangleAdj})
    if (w == primitiveName(p)) return p;
  return std::nullopt;
}

std::optional<OutputPrimitive> outputPrimitiveWord(std::string_view w) {
  for (auto p : {OutputPrimitive::Point, OutputPrimitive::Line, OutputPrimitive::Triangle})
    if (w == primitiveName(p)) return p;
  return std::nullopt;
}

// gp4gp: without an output primitive, points make points, lines (with
// adjacency or not) line strips, triangles triangle strips.
OutputPrimitive defaultOutput(InputPrimitive in) {
  switch (in) {
    case InputPrimitive::Point: return OutputPrimitive::Point;
    case InputPrimitive::Line:
    case InputPrimitive::LineAdj: return OutputPrimitive::Line;
    default: return OutputPrimitive::Triangle;
  }
}

// The semantic a value names directly: that of the varying variable it
// names (`float3 v : TEXCOORD1 = ...`, an AttribArray passed whole) or of
// the AttribArray it indexes (`position[i]`).
const SemanticSpec* namedSemantic(const Expr* a) {
  const Expr* b = a->kind == ExprKind::Index ? a->operands[0].get() : a;
  if (b->kind != ExprKind::Name || !b->var || !b->var->semantic.present() || b->var->isUniform) return nullptr;
  if (a != b && !isAttribArray(b->var)) return nullptr;
  return &b->var->semantic;
}

// The semantic an argument of emitVertex carries without one written: the
// one it names, else the one semantic of the varyings it is computed from
// (`position[i] / position[i].w` is POSITION), where they have one alone.
const SemanticSpec* carriedSemantic(const Expr* a) {
  if (const SemanticSpec* s = namedSemantic(a)) return s;
  const SemanticSpec* only = nullptr;
  bool several = false;
  forEachExpr(a, [&](const Expr* e) {
    const SemanticSpec* s = namedSemantic(e);
    if (!s) return true;
    if (only && canonicalSemantic(only->text) != canonicalSemantic(s->text)) several = true;
    if (!only) only = s;
    return false;
  });
  return several ? nullptr : only;
}

bool perPrimitiveBuiltin(const std::string& builtin) { return builtin == "PrimitiveId" || builtin == "InvocationId"; }

}  // namespace

void Checker::findGeometryPrimitives() {
  FunctionDecl* entry = stageEntry();
  if (!entry) return;  // reported with the entry
  std::optional<OutputPrimitive> out = opts_.geometryOutput;
  for (std::string_view w : entry->prefixes) {
    if (auto in = inputPrimitiveWord(w)) geometryInput_ = in;
    if (auto o = outputPrimitiveWord(w)) out = o;
  }
  if (!geometryInput_) geometryInput_ = opts_.geometryInput;
  if (!geometryInput_) {
    diags_.report(DiagId::NoInputPrimitive, entry->loc,
                  "geometry entry '" + entry->name +
                      "' names no input primitive; write POINT, LINE, LINE_ADJ, TRIANGLE or TRIANGLE_ADJ before it "
                      "(or -po TRIANGLE)",
                  static_cast<uint32_t>(entry->name.size()));
    return;
  }
  geometryOutput_ = out ? *out : defaultOutput(*geometryInput_);
  attribArrayLength_ = primitiveVertices(*geometryInput_);
}

// emitVertex(v : SEMANTIC, ...): each argument a value with a semantic;
// restartStrip(): none. Both are statements (void); the stage is checked
// where the entry reaches them (check_stage.cpp), the semantics once the
// outputs are placed (placeEmittedOutputs).
bool Checker::resolveGeometryCall(Expr* e) {
  const bool emit = e->name == "emitVertex";
  if (!emit && e->name != "restartStrip") return false;
  e->type = types_.voidType();
  e->callKind = CallKind::Builtin;
  e->builtin = static_cast<uint16_t>(emit ? BuiltinFn::EmitVertex : BuiltinFn::RestartStrip);
  if (!emit) {
    if (!e->operands.empty())
      diags_.report(DiagId::EmitArguments, e->operands[0]->loc, "restartStrip takes no arguments",
                    e->operands[0]->length);
    return true;
  }
  if (e->operands.empty()) {
    diags_.report(DiagId::EmitArguments, e->loc,
                  "emitVertex needs the vertex's values, each with its semantic: emitVertex(p : POSITION, ...)",
                  e->length);
    return true;
  }
  EmitCall call{e, current_, {}};
  auto written = tu_.argumentSemantics.find(e);
  for (size_t i = 0; i < e->operands.size(); ++i) {
    const Expr* a = e->operands[i].get();
    const SemanticSpec* sem = nullptr;
    const bool carried =
        written == tu_.argumentSemantics.end() || i >= written->second.size() || !written->second[i].present();
    sem = carried ? carriedSemantic(a) : &written->second[i];
    const std::string which = "argument " + std::to_string(i + 1) + " of emitVertex";
    if (!sem) {
      diags_.report(DiagId::EmitArguments, a->loc,
                    which + " has no semantic; write it after the value (emitVertex(v : TEXCOORD0))" +
                        (a->kind == ExprKind::Name || a->kind == ExprKind::Index
                             ? ""
                             : " (it is computed from no varying of one semantic)"),
                    a->length);
      continue;
    }
    const Type* t = a->type;
    if (!t->isNumeric() || t->kind == TypeKind::Matrix || t->components() > 4 || t->scalar == ScalarKind::Bool) {
      diags_.report(DiagId::EmitArguments, a->loc,
                    which + " is of type '" + t->name + "'; a vertex's values are scalars and vectors", a->length);
      continue;
    }
    const std::string canonical = canonicalSemantic(sem->text);
    for (const EmitArg& before : call.args)
      if (canonicalSemantic(before.semantic) == canonical)
        diags_.report(DiagId::EmitArguments, sem->loc, which + " repeats semantic " + canonical,
                      static_cast<uint32_t>(sem->text.size()));
    // The suffix (TEXCOORD0.FLAT), else a carried semantic's variable's qualifier (`flat float4 c : COLOR`).
    Interpolation how = sem->interpolation;
    if (how == Interpolation::Default && carried && a->kind == ExprKind::Name) how = a->var->interpolation;
    call.args.push_back({std::string(sem->text), sem->loc, static_cast<uint32_t>(sem->text.size()), how});
  }
  if (call.args.size() == e->operands.size()) emitCalls_.push_back(std::move(call));
  return true;
}

// A geometry entry's parameters: AttribArray<T> per-vertex inputs, the
// per-primitive built-ins (PRIMITIVEID, INSTANCEID, INVOCATIONID) and
// uniforms. It writes its outputs with emitVertex, not through out
// parameters or a result.
void Checker::checkGeometryParameters(FunctionDecl* entry, const EntryInterface& iface) {
  if (entry->type->kind != TypeKind::Void)
    diags_.report(DiagId::GeometryParameter, entry->loc,
                  "geometry entry '" + entry->name + "' returns '" + entry->type->name +
                      "'; a geometry program's outputs are emitVertex's arguments",
                  static_cast<uint32_t>(entry->name.size()));
  for (const auto& p : entry->params)
    if (p->dir != ParamDir::In && !p->isUniform)
      diags_.report(DiagId::GeometryParameter, p->loc,
                    "parameter '" + std::string(p->name) +
                        "' is an output; a geometry program's outputs are emitVertex's arguments",
                    static_cast<uint32_t>(p->name.size()));
  for (const InterfaceVar& v : iface.inputs) {
    const VarDecl* p = entry->params[size_t(v.param)].get();
    if (v.vertices != 0 && !v.fieldPath.empty())
      diags_.report(DiagId::UnsupportedFeature, v.loc,
                    "'" + std::string(p->name) +
                        "' is an AttribArray of a struct, which is not supported; declare an AttribArray for each "
                        "varying",
                    static_cast<uint32_t>(p->name.size()));
    else if (v.vertices == 0 && !perPrimitiveBuiltin(v.builtin))
      diags_.report(DiagId::GeometryParameter, v.loc,
                    "input '" + v.path + "' (" + v.semantic +
                        ") is one value a vertex; declare it AttribArray<" + v.type->name + ">",
                    static_cast<uint32_t>(p->name.size()));
    else if (v.vertices != 0 && perPrimitiveBuiltin(v.builtin))
      diags_.report(DiagId::GeometryParameter, v.loc,
                    "input '" + v.path + "' (" + v.semantic + ") is one value a primitive, not an AttribArray",
                    static_cast<uint32_t>(p->name.size()));
  }
}

// Each semantic the reached emitVertex calls name is one output, of the
// type of its first emission (a built-in's own type); a later argument of
// another type converts to it, as an assignment would.
void Checker::placeEmittedOutputs(const std::set<const FunctionDecl*>& reached, EntryInterface& iface) {
  const SemanticUse use = SemanticUse::GeometryOut;
  for (EmitCall& call : emitCalls_) {
    if (!reached.count(call.function)) continue;
    std::vector<int>& slots = iface.emitOutputs[call.call];
    for (size_t i = 0; i < call.args.size(); ++i) {
      const EmitArg& a = call.args[i];
      bool known = false;
      auto info = resolveSemantic(a.semantic, use, &known);
      if (!info) {
        if (known)
          diags_.report(DiagId::SemanticStage, a.loc,
                        "semantic '" + a.semantic + "' is not available for " + semanticUseName(use), a.length);
        else
          diags_.report(DiagId::UnknownSemantic, a.loc, "unknown semantic '" + a.semantic + "'", a.length);
        slots.push_back(-1);
        continue;
      }
      int found = -1;
      for (size_t k = 0; k < iface.outputs.size(); ++k)
        if (iface.outputs[k].semantic == info->canonical) found = static_cast<int>(k);
      ExprPtr& arg = call.call->operands[i];
      if (found < 0) {
        InterfaceVar v;
        v.path = info->canonical;
        v.semantic = info->canonical;
        v.location = info->location;
        v.builtin = info->builtin;
        v.type = arg->type;
        if (v.builtin == "Position") v.type = types_.vector(ScalarKind::Float, 4);
        if (v.builtin == "PointSize" || v.builtin == "ClipDistance") v.type = types_.scalar(ScalarKind::Float);
        if (v.builtin == "PrimitiveId" || v.builtin == "Layer" || v.builtin == "ViewportIndex")
          v.type = types_.scalar(ScalarKind::Int);
        v.interpolation = a.interpolation;
        v.loc = a.loc;
        found = static_cast<int>(iface.outputs.size());
        iface.outputs.push_back(std::move(v));
      }
      const InterfaceVar& out = iface.outputs[size_t(found)];
      // A narrower POSITION is padded as a vertex program's is (z 0, w 1).
      const bool padded = out.builtin == "Position" && arg->type->isFloatLike() && arg->type->components() < 4;
      if (!padded && arg->type != out.type) arg = convert(std::move(arg), out.type, "an emitVertex argument");
      slots.push_back(found);
    }
  }
}

void Checker::finishGeometry(FunctionDecl* entry, EntryInterface& iface) {
  if (!geometryInput_) return;  // reported: no input primitive
  iface.inputPrimitive = *geometryInput_;
  iface.outputPrimitive = geometryOutput_;
  iface.invocations = opts_.geometryInvocations;
  checkGeometryParameters(entry, iface);
  // The functions the entry reaches: their emitVertex calls are the program's.
  std::set<const FunctionDecl*> reached = {entry};
  std::vector<FunctionDecl*> pending = {entry};
  while (!pending.empty()) {
    auto it = calls_.find(pending.back());
    pending.pop_back();
    if (it == calls_.end()) continue;
    for (const Call& c : it->second) {
      FunctionDecl* g = c.callee->definition ? c.callee->definition : c.callee;
      if (reached.insert(g).second) pending.push_back(g);
    }
  }
  placeEmittedOutputs(reached, iface);
  const EmitCount n = countEmits(entry);
  const uint32_t limit = opts_.geometryVertices;
  constexpr uint64_t kMost = 1024;  // the largest maxGeometryOutputVertices of Vulkan's drivers
  if (limit != 0 && n.least > limit) {
    diags_.report(DiagId::TooManyVertices, entry->loc,
                  "geometry entry '" + entry->name + "' emits " + std::to_string(n.least) +
                      " vertices, more than its maximum of " + std::to_string(limit) + " (-po Vertices=" +
                      std::to_string(limit) + ")",
                  static_cast<uint32_t>(entry->name.size()));
  } else if (limit == 0 && n.least > kMost) {
    diags_.report(DiagId::TooManyVertices, entry->loc,
                  "geometry entry '" + entry->name + "' emits " + std::to_string(n.least) +
                      " vertices; Vulkan devices emit at most " + std::to_string(kMost) + " an invocation",
                  static_cast<uint32_t>(entry->name.size()));
  }
  // Past what any device emits, the bound found is no better than none.
  if (limit != 0) iface.maxVertices = limit;
  else if (n.most <= kMost) iface.maxVertices = static_cast<uint32_t>(std::max<uint64_t>(n.most, 1));
  else iface.maxVertices = kMaxGeometryVertices;
}

}  // namespace cgvk
