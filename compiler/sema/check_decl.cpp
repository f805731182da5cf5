// Declarations: types, structs, typedefs, globals, functions, the entry point.
#include <algorithm>
#include <functional>
#include <set>

#include "sema/sema_impl.h"
#include "sema/walk.h"

namespace cgvk {

// Largest array the compiler accepts, in elements: far beyond what the
// profiles' register files held, small enough that layouts fit in 32 bits.
// It bounds every type when flattened too (Type::elements: float4 a[256][256]
// is at the limit, a struct array's fields count each), so that nested
// arrays cannot overflow a layout or make one uniform millions of leaves.
constexpr uint32_t kMaxArrayElements = 1u << 16;
// Most members of a struct and most parameters of a function: SPIR-V's
// universal limits (SPIR-V 2.17), 16,383 struct members and 255 parameters.
constexpr size_t kMaxStructMembers = 16383;
constexpr size_t kMaxFunctionParameters = 255;

namespace {

bool withinElementLimit(DiagList& diags, const Type* t, Loc loc) {
  if (t->elements <= kMaxArrayElements) return true;
  diags.report(DiagId::LimitExceeded, loc,
               "type '" + t->name + "' has " + std::to_string(t->elements) + " elements, more than the limit of " +
                   std::to_string(kMaxArrayElements));
  return false;
}

}  // namespace

bool Checker::declare(VarDecl* v) {
  auto& scope = scopes_.back();
  auto [it, inserted] = scope.emplace(v->name, v);
  if (!inserted) {
    size_t d = diags_.report(DiagId::Redefinition, v->loc, "redefinition of '" + std::string(v->name) + "'",
                             static_cast<uint32_t>(v->name.size()));
    diags_.note(d, it->second->loc, "'" + std::string(v->name) + "' was declared here");
    return false;
  }
  return true;
}

VarDecl* Checker::lookup(std::string_view name) const {
  for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s) {
    auto it = s->find(name);
    if (it != s->end()) return it->second;
  }
  return nullptr;
}

bool Checker::evalArraySize(Expr* e, uint32_t* out) {
  ExprPtr holder;  // checkExpr may replace the node; dims are owned elsewhere
  (void)holder;
  if (!e->constant || !e->type || !e->type->isNumeric() || e->type->components() != 1 || e->constValue < 1 ||
      e->constValue != static_cast<double>(static_cast<int64_t>(e->constValue))) {
    diags_.report(DiagId::NonConstantSize, e->loc, "array size must be a positive integer constant", e->length);
    return false;
  }
  if (e->constValue > kMaxArrayElements) {
    diags_.report(DiagId::LimitExceeded, e->loc,
                  "array size " + std::to_string(static_cast<int64_t>(e->constValue)) + " exceeds the limit of " +
                      std::to_string(kMaxArrayElements) + " elements",
                  e->length);
    return false;
  }
  *out = static_cast<uint32_t>(e->constValue);
  return true;
}

const Type* Checker::resolveType(TypeSpec& spec, ExprList* dims, Loc loc) {
  const Type* base = nullptr;
  if (spec.inlineStruct) {
    base = spec.inlineStruct->type ? spec.inlineStruct->type : resolveStruct(spec.inlineStruct);
  } else if (spec.name.size() > 13 && spec.name.substr(0, 12) == "AttribArray<") {
    // A geometry program's per-vertex inputs: an array as long as the
    // primitive has vertices (findGeometryPrimitives); unsized in other
    // programs, which may not use it (checkReachedUses).
    TypeSpec inner;
    inner.loc = spec.loc;
    inner.name = spec.name.substr(12, spec.name.size() - 13);
    const Type* element = resolveType(inner, nullptr, loc);
    base = element->isError() ? element : types_.array(element, attribArrayLength_);
  } else if (auto it = typeNames_.find(spec.name); it != typeNames_.end()) {
    base = it->second;
  } else {
    base = types_.builtin(spec.name);
    if (base && spec.isUnsigned) base = types_.withScalar(base, ScalarKind::UInt);
  }
  if (!base) {
    // Once per place: `Missing a, b;` resolves one spelling per declarator.
    if (undefinedTypesReported_.insert({spec.loc.file, spec.loc.offset}).second)
      diags_.report(DiagId::UndefinedType, spec.loc, "undefined type '" + std::string(spec.name) + "'",
                    static_cast<uint32_t>(std::max<size_t>(1, spec.name.size())));
    spec.resolved = types_.error();
    return types_.error();
  }
  spec.resolved = base;
  if (!dims || dims->empty()) return base;
  if (base->kind == TypeKind::Void) {
    diags_.report(DiagId::IncompatibleTypes, loc, "array of 'void': an array element needs a value type");
    return types_.error();
  }
  // float a[3][2] is an array of 3 arrays of 2: apply sizes innermost first.
  for (auto d = dims->rbegin(); d != dims->rend(); ++d) {
    if (!*d) {  // unsized: the caller sizes it from the initializer
      base = types_.array(base, 0);
      continue;
    }
    checkExpr(*d);
    uint32_t n = 0;
    if (!evalArraySize(d->get(), &n)) return types_.error();
    base = types_.array(base, n);
    if (!withinElementLimit(diags_, base, (*d)->loc)) return types_.error();
  }
  return base;
}

const Type* Checker::resolveStruct(StructDecl* s) {
  std::vector<const Type*> fields;
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (auto& f : s->fields) {
    f->type = resolveType(f->typeSpec, &f->arrayDims, f->loc);
    if (f->type->kind == TypeKind::Void) {
      diags_.report(DiagId::IncompatibleTypes, f->loc, "member '" + std::string(f->name) + "' declared void",
                    static_cast<uint32_t>(f->name.size()));
      f->type = types_.error();
    }
    if (!seen.emplace(f->name).second)
      diags_.report(DiagId::Redefinition, f->loc, "duplicate member '" + std::string(f->name) + "' in struct '" + s->name + "'",
                    static_cast<uint32_t>(f->name.size()));
    fields.push_back(f->type);
    names.emplace_back(f->name);
  }
  std::string name = s->name.empty() ? "<anonymous struct>" : s->name;
  if (s->fields.size() > kMaxStructMembers)
    diags_.report(DiagId::LimitExceeded, s->loc,
                  "struct '" + name + "' has more than the limit of " + std::to_string(kMaxStructMembers) + " members");
  s->type = types_.structType(s, name, std::move(fields), std::move(names));
  if (!withinElementLimit(diags_, s->type, s->loc)) s->type = types_.error();
  if (!s->name.empty()) {
    if (typeNames_.count(s->name))
      diags_.report(DiagId::Redefinition, s->loc, "redefinition of type '" + s->name + "'",
                    static_cast<uint32_t>(s->name.size()));
    typeNames_[s->name] = s->type;
  }
  return s->type;
}

namespace {

// Sizes `t[]` from an initializer list's length (or a GLSL array constructor's).
const Type* sizeFromInit(TypeTable& types, const Type* t, const Expr* init) {
  if (t->kind != TypeKind::Array || t->arraySize != 0 || !init) return t;
  if (init->kind != ExprKind::InitList && !(init->kind == ExprKind::Call && init->arrayCtor)) return t;
  return types.array(t->element, static_cast<uint32_t>(init->operands.size()));
}

}  // namespace

void Checker::checkVarDecl(VarDecl* v) {
  v->id = nextId_++;
  v->type = resolveType(v->typeSpec, &v->arrayDims, v->loc);
  if (v->poisoned) v->type = types_.error();  // its initializer was a syntax error: already reported
  v->type = sizeFromInit(types_, v->type, v->init.get());
  if (!withinElementLimit(diags_, v->type, v->loc)) v->type = types_.error();
  if (v->type->kind == TypeKind::Array && v->type->arraySize == 0) {
    diags_.report(DiagId::NonConstantSize, v->loc, "array '" + std::string(v->name) + "' has no size and no initializer list",
                  static_cast<uint32_t>(v->name.size()));
    v->type = types_.error();
  }
  if (v->type->kind == TypeKind::Void) {
    diags_.report(DiagId::IncompatibleTypes, v->loc, "variable '" + std::string(v->name) + "' declared void",
                  static_cast<uint32_t>(v->name.size()));
    v->type = types_.error();
  }
  if (v->init) {
    checkInit(v->init, v->type);
  } else if (v->isConst && !v->isParam && !v->isUniform && !v->isGlobal) {
    diags_.report(DiagId::IncompatibleTypes, v->loc, "const variable '" + std::string(v->name) + "' needs an initializer",
                  static_cast<uint32_t>(v->name.size()));
  }
  // A const with a constant initializer folds like a literal (array sizes, constant indices).
  if (v->isConst && v->init && v->init->constant) {
    v->isConstant = true;
    v->constValue = v->init->constValue;
  }
}

void Checker::checkInit(ExprPtr& init, const Type* t) {
  if (init->kind != ExprKind::InitList) {
    checkExpr(init);
    init = convert(std::move(init), t, "an initializer");
    return;
  }
  Expr* list = init.get();
  list->type = t;
  auto wrong = [&](const std::string& why) {
    diags_.report(DiagId::BadConstructor, list->loc, "initializer list for '" + t->name + "' " + why, 1);
  };
  switch (t->kind) {
    case TypeKind::Array:
      // `float3 v[2] = {1, 2, 3, 4, 5, 6}`: scalars for every component, as cgc took them.
      if (list->operands.size() != t->arraySize && t->element->isNumeric() &&
          list->operands.size() == static_cast<size_t>(t->arraySize) * t->element->components()) {
        ExprList flat = std::move(list->operands);
        list->operands.clear();
        uint32_t per = t->element->components();
        for (uint32_t i = 0; i < t->arraySize; ++i) {
          auto group = tu_.makeExpr(ExprKind::InitList, flat[i * per]->loc);
          for (uint32_t j = 0; j < per; ++j) group->operands.push_back(std::move(flat[i * per + j]));
          list->operands.push_back(std::move(group));
        }
      }
      if (list->operands.size() != t->arraySize) return wrong("needs " + std::to_string(t->arraySize) + " elements");
      for (auto& e : list->operands) checkInit(e, t->element);
      return;
    case TypeKind::Struct:
      if (list->operands.size() != t->fields.size())
        return wrong("needs " + std::to_string(t->fields.size()) + " members");
      for (size_t i = 0; i < t->fields.size(); ++i) checkInit(list->operands[i], t->fields[i]);
      return;
    case TypeKind::Vector:
    case TypeKind::Scalar:
    case TypeKind::Matrix: {
      // { 1, 2, 3 } for a float3: scalars (or rows for a matrix), row-major.
      uint32_t count = 0;
      for (auto& e : list->operands) {
        if (e->kind == ExprKind::InitList) {
          const Type* row = t->kind == TypeKind::Matrix ? types_.vector(t->scalar, t->cols) : types_.scalar(t->scalar);
          checkInit(e, row);
          count += row->components();
          continue;
        }
        checkExpr(e);
        if (e->type->isError()) continue;
        count += e->type->components();
        const Type* to = types_.withScalar(e->type, t->scalar);  // before `e` is moved
        e = convert(std::move(e), to, "an initializer");
      }
      if (count != t->components())
        wrong("needs " + std::to_string(t->components()) + " components, got " + std::to_string(count));
      return;
    }
    default:
      return wrong("is not allowed");
  }
}

void Checker::declareGlobal(VarDecl* v) {
  checkVarDecl(v);
  // Non-static globals are uniform (Cg 3.1 specification, "Uniform inputs");
  // a global const with an initializer is a constant, as cgc treats it.
  if (!v->isStatic && !(v->isConst && v->init)) v->isUniform = true;
  if (v->type->kind == TypeKind::Sampler) v->isUniform = true;
  declare(v);
}

std::string Checker::signatureText(const FunctionDecl* f) const {
  std::string s = f->name + "(";
  for (size_t i = 0; i < f->params.size(); ++i) {
    if (i) s += ", ";
    const VarDecl* p = f->params[i].get();
    if (p->dir == ParamDir::Out) s += "out ";
    if (p->dir == ParamDir::InOut) s += "inout ";
    s += p->type ? p->type->name : p->typeSpec.name;
  }
  return s + ")";
}

// A parameter's default (Cg 3.1, "Syntax For Parameters In Function
// Definitions": `= <default>`, an expression that resolves to a constant at
// compile time), checked in the global scope where the calls will evaluate
// it: it may name constants, not variables or the other parameters.
void Checker::checkDefault(FunctionDecl* f, VarDecl* p) {
  if (!p->init || p->type->isError()) return;
  if (p->dir != ParamDir::In || p->type->kind == TypeKind::Sampler) {
    diags_.report(DiagId::IncompatibleTypes, p->init->loc,
                  std::string(p->dir != ParamDir::In ? "an out or inout" : "a sampler") + " parameter ('" +
                      std::string(p->name) + "' of '" + f->name + "') cannot have a default",
                  p->init->length);
    p->init.reset();
    return;
  }
  checkInit(p->init, p->type);
  const Expr* variable = nullptr;
  forEachExpr(p->init.get(), [&](const Expr* e) {
    if (e->kind == ExprKind::Name && e->var && !e->var->isConstant && !e->var->isConst && !variable) variable = e;
    return !variable;
  });
  if (variable && !p->isUniform)
    diags_.report(DiagId::NonConstantDefault, variable->loc,
                  "the default of parameter '" + std::string(p->name) + "' of '" + f->name + "' reads '" +
                      std::string(variable->name) + "', which is not a compile-time constant",
                  variable->length);
}

namespace {

// The stage a word before a function's return type names: a profile of
// grammar/profiles.def, a wildcard (Cg 3.1: `vs` matches any vertex profile,
// `ps` any fragment one, `vs_1`, `vs_2`, `ps_1`, `ps_2` the DirectX
// generations), or an attribute of a geometry or tessellation program.
enum class WordStage { Vertex, Fragment, Geometry, TessControl, TessEval, Unknown };
struct ProfileWord {
  std::string_view word;
  WordStage stage;
  int specificity;  // 2 a profile, 1 a wildcard
};
constexpr ProfileWord kProfileWords[] = {
#define PROFILE(name, language, stage, help) {name, WordStage::stage, 2},
#define LEGACY_PROFILE(name, stage) {name, WordStage::stage, 2},
#define UNAVAILABLE_PROFILE(name, stage, why) {name, WordStage::stage, 2},
#include "profiles.def"
#undef PROFILE
#undef LEGACY_PROFILE
#undef UNAVAILABLE_PROFILE
    {"vs", WordStage::Vertex, 1},   {"vs_1", WordStage::Vertex, 1},   {"vs_2", WordStage::Vertex, 1},
    {"ps", WordStage::Fragment, 1}, {"ps_1", WordStage::Fragment, 1}, {"ps_2", WordStage::Fragment, 1},
};
// gp4gp's primitive qualifiers and gp5's tessellation attributes: the
// function is another stage's program.
bool isStageAttribute(std::string_view w) {
  static constexpr std::string_view kWords[] = {
      "POINT",  "LINE",    "LINE_ADJ",    "TRIANGLE",      "TRIANGLE_ADJ",      "POINT_OUT",          "LINE_OUT",
      "TRIANGLE_OUT",      "QUADS",       "TRIANGLES",     "LINES",             "ISOLINES",           "SPACE_EQUAL",
      "SPACE_FRACTIONAL_ODD", "SPACE_FRACTIONAL_EVEN", "ORDER_CW", "ORDER_CCW", "POINT_MODE"};
  for (std::string_view k : kWords)
    if (w == k) return true;
  return w.size() > 6 && w.substr(0, 6) == "PATCH_";
}
// gp4gp's primitive words: the function is a geometry program's.
bool isPrimitiveWord(std::string_view w) {
  static constexpr std::string_view kWords[] = {"POINT",        "LINE",      "LINE_ADJ", "TRIANGLE",
                                                "TRIANGLE_ADJ", "POINT_OUT", "LINE_OUT", "TRIANGLE_OUT"};
  for (std::string_view k : kWords)
    if (w == k) return true;
  return false;
}

}  // namespace

// How well a function's profile words fit this compile (Cg 3.1, function
// matching rule 6): -1 another stage's (not this program's), 0 none (an
// open-profile function), 1 a wildcard of this stage, 2 a profile of it.
// An unknown word is C1010, as an unknown type there was.
int Checker::profileFit(FunctionDecl* f, bool report) {
  int fit = 0;
  const bool tessellation = opts_.stage == Stage::TessControl || opts_.stage == Stage::TessEval;
  for (std::string_view w : f->prefixes) {
    if (isStageAttribute(w)) {
      if (opts_.stage == Stage::Geometry && isPrimitiveWord(w)) continue;
      // Which words a control program may have is checked on its entry (check_tessellation.cpp).
      if (tessellation && !isPrimitiveWord(w)) continue;
      return -1;
    }
    const ProfileWord* found = nullptr;
    for (const ProfileWord& p : kProfileWords)
      if (p.word == w) found = &p;
    if (!found) {
      if (!report) return 0;
      diags_.report(DiagId::UndefinedType, f->prefixLoc,
                    "'" + std::string(w) + "' before function '" + f->name +
                        "' is neither a profile nor a geometry or tessellation attribute",
                    static_cast<uint32_t>(w.size()));
      return 0;
    }
    bool mine = (found->stage == WordStage::Vertex && opts_.stage == Stage::Vertex) ||
                (found->stage == WordStage::Fragment && opts_.stage == Stage::Fragment) ||
                (found->stage == WordStage::Geometry && opts_.stage == Stage::Geometry) ||
                (found->stage == WordStage::TessControl && opts_.stage == Stage::TessControl) ||
                (found->stage == WordStage::TessEval && opts_.stage == Stage::TessEval);
    if (!mine) return -1;
    fit = std::max(fit, found->specificity);
  }
  return fit;
}

void Checker::declareFunction(FunctionDecl* f) {
  f->id = nextId_++;
  f->type = resolveType(f->returnType, nullptr, f->loc);
  // `half(x)` and `float3(v)` construct values: a function of that name
  // could never be called.
  if (types_.builtin(f->name))
    diags_.report(DiagId::Redefinition, f->loc, "function '" + f->name + "' has the name of a built-in type",
                  static_cast<uint32_t>(f->name.size()));
  if (f->params.size() > kMaxFunctionParameters)
    diags_.report(DiagId::LimitExceeded, f->loc,
                  "function '" + f->name + "' has " + std::to_string(f->params.size()) +
                      " parameters, more than the limit of " + std::to_string(kMaxFunctionParameters),
                  static_cast<uint32_t>(f->name.size()));
  for (auto& p : f->params) {
    p->isParam = true;
    p->id = nextId_++;
    p->type = resolveType(p->typeSpec, &p->arrayDims, p->loc);
    if (p->type->kind == TypeKind::Void) {
      diags_.report(DiagId::IncompatibleTypes, p->loc, "parameter '" + std::string(p->name) + "' declared void",
                    static_cast<uint32_t>(p->name.size()));
      p->type = types_.error();
    }
    checkDefault(f, p.get());
  }
  auto sameSignature = [](const FunctionDecl* a, const FunctionDecl* b) {
    if (a->params.size() != b->params.size()) return false;
    for (size_t i = 0; i < a->params.size(); ++i)
      if (a->params[i]->type != b->params[i]->type || a->params[i]->dir != b->params[i]->dir) return false;
    return true;
  };
  auto& overloads = functions_[f->name];
  for (FunctionDecl* other : overloads) {
    if (!sameSignature(other, f)) continue;
    // The most specific profile wins (rule 6): a function for this profile
    // over a wildcard over an open-profile one.
    if (other->body && f->body && fits_[other] != fits_[f]) {
      f->mangled = signatureText(f);
      if (fits_[f] > fits_[other]) *std::find(overloads.begin(), overloads.end(), other) = f;
      return;
    }
    if (other->body && f->body) {
      size_t d = diags_.report(DiagId::Redefinition, f->loc, "redefinition of function '" + signatureText(f) + "'",
                               static_cast<uint32_t>(f->name.size()));
      diags_.note(d, other->loc, "previous definition is here");
      return;
    }
    if (other->type != f->type)
      diags_.report(DiagId::Redefinition, f->loc, "'" + f->name + "' redeclared with a different return type",
                    static_cast<uint32_t>(f->name.size()));
    // A prototype and its definition are one function: calls bind to the definition.
    FunctionDecl* def = f->body ? f : other;
    FunctionDecl* proto = f->body ? other : f;
    proto->definition = def;
    // Defaults given on either declaration serve the definition's calls;
    // given on both they must not differ in being given (C++'s rule).
    for (size_t i = 0; i < def->params.size(); ++i) {
      VarDecl* a = def->params[i].get();
      VarDecl* b = proto->params[i].get();
      if (a->init && b->init) {
        size_t d = diags_.report(DiagId::Redefinition, f->params[i]->init->loc,
                                 "default of parameter '" + std::string(f->params[i]->name) + "' of '" + f->name +
                                     "' given again",
                                 f->params[i]->init->length);
        diags_.note(d, other->params[i]->init->loc, "first given here");
      } else if (b->init && !a->init) {
        a->init = std::move(b->init);
      }
    }
    if (f->body) *std::find(overloads.begin(), overloads.end(), other) = f;
    f->mangled = signatureText(f);
    return;
  }
  f->mangled = signatureText(f);
  overloads.push_back(f);
}

void Checker::checkFunctionBody(FunctionDecl* f) {
  if (!f->body) return;
  current_ = f;
  sawReturnValue_ = false;
  push();
  for (auto& p : f->params) declare(p.get());  // defaults were checked with the declaration
  checkStmt(f->body.get());
  pop();
  if (!f->hasSyntaxErrors) checkOutputsWritten(f);
  if (f->type->kind != TypeKind::Void && !f->type->isError() && !sawReturnValue_ && !f->hasSyntaxErrors)
    diags_.report(DiagId::NoReturn, f->loc, "function '" + f->name + "' has no return statement",
                  static_cast<uint32_t>(f->name.size()));
  current_ = nullptr;
}

void Checker::checkRecursion() {
  // Cg has no recursion (no call stack on the profiles): find any cycle.
  std::map<FunctionDecl*, int> state;  // 0 new, 1 on the path, 2 done
  // Functions are visited in source order; the error points at the call
  // that closes the cycle.
  std::function<bool(FunctionDecl*)> visit = [&](FunctionDecl* f) -> bool {
    state[f] = 1;
    for (const Call& c : calls_[f]) {
      FunctionDecl* g = c.callee->definition ? c.callee->definition : c.callee;  // through a prototype
      if (state[g] == 1) {
        std::string how = g == f ? "'" + f->name + "' calls itself"
                                 : "'" + g->name + "' calls itself through '" + f->name + "'";
        size_t d = diags_.report(DiagId::Recursion, c.loc, "recursive call: " + how + "; Cg has no recursion",
                                 static_cast<uint32_t>(g->name.size()));
        diags_.note(d, g->loc, "'" + g->name + "' is defined here");
        return true;
      }
      if (state[g] == 0 && visit(g)) return true;
    }
    state[f] = 2;
    return false;
  };
  for (auto& f : tu_.functions)
    if (f->body && state[f.get()] == 0 && visit(f.get())) return;
}

// cgc checked beyond syntax only what the compiled entry uses: a file may
// hold another stage's programs, or helpers with errors no program calls
// (libretro's crt-royale reads an undeclared uniform in a function none of
// its passes call; the Cg Toolkit's gs_simple.cg and tess_simple.cg keep
// their geometry and tessellation programs beside the vertex and fragment
// ones). The semantic errors in the bodies of functions the entry does not
// reach become warnings naming the function; syntax errors and errors in a
// function's declaration (its name, parameters, defaults) stay errors.
namespace {

// The function a declaration's calls reach: its definition.
FunctionDecl* defined(FunctionDecl* f) { return f->definition ? f->definition : f; }

}  // namespace

std::optional<std::set<FunctionDecl*>> Checker::reachedFromEntry() {
  if (!opts_.checkEntry) return std::nullopt;
  auto it = functions_.find(opts_.entry);
  if (it == functions_.end()) return std::nullopt;
  FunctionDecl* entry = nullptr;
  for (FunctionDecl* f : it->second)
    if (f->body) {
      if (entry) return std::nullopt;  // overloaded: reported later
      entry = f;
    }
  if (!entry) return std::nullopt;
  std::set<FunctionDecl*> reached;
  std::vector<FunctionDecl*> pending;
  auto reach = [&](FunctionDecl* f) {
    f = defined(f);
    if (reached.insert(f).second) pending.push_back(f);
  };
  reach(entry);
  for (TopLevel& top : tu_.order)  // static initializers run before the entry
    if (top.kind == TopLevel::Kind::Var)
      forEachExpr(top.var->init.get(), [&](const Expr* e) {
        if (e->kind == ExprKind::Call && e->callKind == CallKind::Function && e->callee) reach(e->callee);
        return true;
      });
  while (!pending.empty()) {
    FunctionDecl* f = pending.back();
    pending.pop_back();
    for (const Call& c : calls_[f]) reach(c.callee);
  }
  return reached;
}

void Checker::demoteUnreached() {
  const std::optional<std::set<FunctionDecl*>> reached = reachedFromEntry();
  for (const AttribIndex& a : attribIndexes_)
    if (!reached || reached->count(defined(a.function)) || reached->count(a.function))
      diags_.report(DiagId::BadIndex, a.loc, a.message, 1);
  if (!reached) return;
  for (const FunctionDiags& d : functionDiags_) {
    if (reached->count(defined(d.function)) || reached->count(d.function)) continue;
    diags_.demoteErrors(d.begin, d.end,
                        " (in '" + d.function->name + "', which entry '" + opts_.entry +
                            "' does not use: cgc reported only what the entry uses)");
  }
}

void Checker::checkDefinitions() {
  std::set<FunctionDecl*> reported;
  for (auto& [f, callees] : calls_)
    for (const Call& c : callees)
      if (FunctionDecl* g = c.callee; !g->body && !g->definition && reported.insert(g).second)
        diags_.report(DiagId::UndefinedFunction, g->loc, "function '" + g->mangled + "' is called but never defined",
                      static_cast<uint32_t>(g->name.size()));
}

std::unique_ptr<EntryInterface> Checker::run() {
  push();  // the global scope
  if (opts_.stage == Stage::Geometry && opts_.checkEntry) findGeometryPrimitives();
  if ((opts_.stage == Stage::TessControl || opts_.stage == Stage::TessEval) && opts_.checkEntry)
    findTessellationWords();
  for (TopLevel& top : tu_.order) {
    if (diags_.full()) break;
    switch (top.kind) {
      case TopLevel::Kind::Struct:
        if (!top.structDecl->type) resolveStruct(top.structDecl);
        break;
      case TopLevel::Kind::Typedef: {
        TypedefDecl* t = top.typedefDecl;
        t->type = resolveType(t->typeSpec, &t->arrayDims, t->loc);
        typeNames_[t->name] = t->type;
        break;
      }
      case TopLevel::Kind::Var:
        declareGlobal(top.var);
        break;
      case TopLevel::Kind::Function: {
        // A function for another stage's profile is simply not this program's.
        int fit = profileFit(top.function);
        if (fit < 0) break;
        fits_[top.function] = fit;
        declareFunction(top.function);  // a bad signature is an error wherever it is
        size_t begin = diags_.all().size();
        checkFunctionBody(top.function);
        functionDiags_.push_back({top.function, begin, diags_.all().size()});
        break;
      }
    }
  }
  checkRecursion();
  checkDefinitions();
  demoteUnreached();
  if (diags_.hasErrors()) return nullptr;
  if (!opts_.checkEntry) return std::make_unique<EntryInterface>();

  FunctionDecl* entry = nullptr;
  auto it = functions_.find(opts_.entry);
  if (it != functions_.end())
    for (FunctionDecl* f : it->second)
      if (f->body) {
        if (entry) {
          diags_.report(DiagId::AmbiguousOverload, f->loc, "entry point '" + opts_.entry + "' is overloaded",
                        static_cast<uint32_t>(f->name.size()));
          return nullptr;
        }
        entry = f;
      }
  if (!entry) {
    std::string defined;
    for (auto& [name, fs] : functions_)
      for (FunctionDecl* f : fs)
        if (f->body) defined += (defined.empty() ? "" : ", ") + name;
    diags_.report(DiagId::NoEntry, Loc{1, 0}, "entry point '" + opts_.entry + "' not found" +
                                              (defined.empty() ? "" : "; the file defines: " + defined));
    return nullptr;
  }
  size_t errorsBefore = diags_.errorCount();
  std::unique_ptr<EntryInterface> iface = buildInterface(entry);
  if (iface && opts_.stage == Stage::Geometry) finishGeometry(entry, *iface);
  if (iface && (opts_.stage == Stage::TessControl || opts_.stage == Stage::TessEval)) finishTessellation(entry, *iface);
  checkReachedUses(entry);
  if (diags_.errorCount() > errorsBefore) return nullptr;
  return iface;
}

std::unique_ptr<EntryInterface> check(TranslationUnit& tu, TypeTable& types, const SemaOptions& options,
                                      DiagList& diags) {
  return Checker(tu, types, options, diags).run();
}

}  // namespace cgvk
