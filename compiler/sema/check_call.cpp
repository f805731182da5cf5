// Calls: user functions with overloads, the standard library from
// grammar/stdlib.def, mul's shapes, and constructors.
#include <algorithm>

#include "sema/opaque.h"
#include "sema/sema_impl.h"

namespace cgvk {

namespace {

std::string argTypesText(const Expr* e) {
  std::string s = std::string(e->name) + "(";
  for (size_t i = 0; i < e->operands.size(); ++i) s += (i ? ", " : "") + e->operands[i]->type->name;
  return s + ")";
}

// Cg 3.1 standard-library functions cgvk does not implement, and where Cg
// had them: a call names them as such rather than as undefined.
const char* unsupportedStdlib(std::string_view name) {
  static constexpr std::pair<std::string_view, const char*> kMissing[] = {
      {"noise", "Perlin noise; SPIR-V has none"}, {"debug", "fragment profiles' debug output"},
      {"texBUF", "buffer textures"}, {"texBUFsize", "buffer textures"},
  };
  for (const auto& [n, where] : kMissing)
    if (n == name) return where;
  return nullptr;
}

bool isGeneric(const std::string& p) { return p == "T" || p == "V" || p == "N" || p == "&T"; }

}  // namespace

// An out or inout argument whose type is not the parameter's becomes an
// l-value Convert to the parameter's type: the place's value goes in
// converted to `type` (inout) and the parameter's value comes back converted
// to the place's type, as the node's two types say. Overload resolution
// checked that both directions convert; like cgc, neither warns.
void Checker::applyArguments(Expr* e, const std::vector<const Type*>& params, const std::vector<bool>& outParams) {
  for (size_t i = 0; i < params.size() && i < e->operands.size(); ++i) {
    if (outParams[i]) {
      ExprPtr& a = e->operands[i];
      requireLValue(a.get(), "an out parameter");
      markWritten(a.get());
      if (a->type == params[i] || a->type->isError() || !a->isLValue) continue;
      auto c = tu_.makeExpr(ExprKind::Convert, a->loc);
      c->length = a->length;
      c->type = params[i];
      c->isLValue = true;
      c->operands.push_back(std::move(a));
      a = std::move(c);
      continue;
    }
    e->operands[i] = convert(std::move(e->operands[i]), params[i], "a function argument");
  }
}

bool Checker::instantiate(const BuiltinInfo& b, Expr* e, std::vector<const Type*>* params, const Type** result,
                          int* cost) {
  const BuiltinSignature& sig = builtinSignature(b.id);
  const std::vector<std::string>& pats = sig.params;
  if (pats.size() != e->operands.size()) return false;
  // One shape for every generic parameter: the largest among the arguments,
  // scalars smearing; float unless the function takes ints and all are ints.
  const Type* shape = nullptr;
  bool allInt = true;
  const bool bits = b.flags & BITS;
  ScalarKind kindOfBits = ScalarKind::Int;  // the first bitfield's signedness
  for (size_t i = 0; i < pats.size(); ++i) {
    if (!isGeneric(pats[i]) && pats[i] != "Q" && pats[i] != "M" && pats[i] != "I") continue;
    const Type* t = e->operands[i]->type;
    if (!t->isNumeric()) return false;
    if (t->isFloatLike() || t->scalar == ScalarKind::Bool) allInt = false;
    if (bits && t->scalar != ScalarKind::Int && t->scalar != ScalarKind::UInt) return false;
    if (bits && !shape && t->scalar == ScalarKind::UInt) kindOfBits = ScalarKind::UInt;
    if (!shape || shape->isScalarLike()) {
      shape = t;
    } else if (!t->isScalarLike() && t->kind == shape->kind && t->components() < shape->components()) {
      shape = t;  // mixed sizes: the smaller, with a truncation warning at the conversion
    }
  }
  ScalarKind kind = bits ? kindOfBits : (b.flags & INT) && allInt && shape ? ScalarKind::Int : ScalarKind::Float;
  if (shape) {
    if (shape->scalar == ScalarKind::Half || shape->scalar == ScalarKind::Fixed) kind = shape->scalar;
    shape = types_.withScalar(shape, kind);
    if (shape->kind == TypeKind::Vector && shape->cols == 1) shape = types_.scalar(kind);
  }
  auto patternType = [&](const std::string& p, size_t argIndex) -> const Type* {
    if (p == "T" || p == "&T") return shape;
    if (p == "V" || p == "N") return shape && shape->kind != TypeKind::Matrix ? shape : nullptr;
    if (p == "S") return types_.scalar(kind);
    if (p == "B") return shape ? types_.withScalar(shape, ScalarKind::Bool) : nullptr;
    if (p == "I") return shape && shape->kind != TypeKind::Matrix ? types_.withScalar(shape, ScalarKind::Int) : nullptr;
    if (p == "b") return types_.scalar(ScalarKind::Bool);
    if (p == "i") return types_.scalar(ScalarKind::Int);
    if (p == "v") return types_.voidType();
    if (p == "2") return types_.vector(ScalarKind::Float, 2);
    if (p == "3") return types_.vector(ScalarKind::Float, 3);
    if (p == "4") return types_.vector(ScalarKind::Float, 4);
    if (p == "Q") return shape && shape->kind == TypeKind::Matrix && shape->rows == shape->cols ? shape : nullptr;
    if (p == "M") return shape && shape->kind == TypeKind::Matrix ? shape : nullptr;
    if (p == "Mt")
      return shape && shape->kind == TypeKind::Matrix ? types_.matrix(shape->scalar, shape->cols, shape->rows) : nullptr;
    (void)argIndex;
    return nullptr;
  };
  params->clear();
  params->reserve(pats.size());
  *cost = 0;
  for (size_t i = 0; i < pats.size(); ++i) {
    const Type* p = patternType(pats[i], i);
    if (!p) return false;
    int c = conversionCost(e->operands[i]->type, p);
    // An out argument takes the value back too, as for user functions.
    if (pats[i][0] == '&' && c < kNoConversion) c += conversionCost(p, e->operands[i]->type);
    if (c >= kNoConversion) return false;
    *cost += c;
    params->push_back(p);
  }
  *result = patternType(sig.result, 0);
  return *result != nullptr;
}

bool Checker::resolveMul(Expr* e) {
  // mul(M, v): v is a column vector; mul(v, M): a row vector; mul(A, B): the
  // matrix product (Cg 3.1 standard library, "mul").
  if (e->operands.size() != 2) return false;
  const Type* a = e->operands[0]->type;
  const Type* b = e->operands[1]->type;
  if (!a->isNumeric() || !b->isNumeric()) return false;
  ScalarKind k = a->isFloatLike() || b->isFloatLike() ? ScalarKind::Float : ScalarKind::Int;
  auto vec = [&](uint32_t n) { return n == 1 ? types_.scalar(k) : types_.vector(k, n); };
  const Type *pa = nullptr, *pb = nullptr, *r = nullptr;
  bool am = a->kind == TypeKind::Matrix, bm = b->kind == TypeKind::Matrix;
  if (am && bm) {
    if (a->cols != b->rows) return false;
    pa = types_.withScalar(a, k);
    pb = types_.withScalar(b, k);
    r = types_.matrix(k, a->rows, b->cols);
  } else if (am) {
    if (b->components() != a->cols || b->isScalarLike()) return false;
    pa = types_.withScalar(a, k);
    pb = vec(a->cols);
    r = vec(a->rows);
  } else if (bm) {
    if (a->components() != b->rows || a->isScalarLike()) return false;
    pa = vec(b->rows);
    pb = types_.withScalar(b, k);
    r = vec(b->cols);
  } else if (a->isScalarLike() || b->isScalarLike()) {
    pa = types_.withScalar(a, k);
    pb = types_.withScalar(b, k);
    r = a->isScalarLike() ? pb : pa;
  } else {
    if (a->components() != b->components()) return false;
    pa = pb = vec(a->components());
    r = types_.scalar(k);  // mul(v, v) is the inner product
  }
  e->callKind = CallKind::Builtin;
  e->builtin = static_cast<uint16_t>(BuiltinFn::Mul);
  e->type = r;
  e->operands[0] = convert(std::move(e->operands[0]), pa, "mul");
  e->operands[1] = convert(std::move(e->operands[1]), pb, "mul");
  return true;
}

bool Checker::resolveBuiltin(Expr* e) {
  if (e->name == "mul") {
    if (resolveMul(e)) return true;
    diags_.report(DiagId::NoOverload, e->loc, "no compatible overloaded function for '" + argTypesText(e) + "'",
                  e->length);
    e->type = types_.error();
    return true;
  }
  const auto& candidates = builtinsNamed(e->name);
  if (candidates.empty()) return false;
  const BuiltinInfo* best = nullptr;
  std::vector<const Type*> bestParams;
  const Type* bestResult = nullptr;
  int bestCost = kNoConversion;
  bool tie = false;
  std::vector<const Type*> params;  // each candidate's, in one buffer
  for (const BuiltinInfo* b : candidates) {
    const Type* result = nullptr;
    int cost = 0;
    if (!instantiate(*b, e, &params, &result, &cost)) continue;
    if (cost < bestCost) {
      best = b, bestResult = result, bestCost = cost, tie = false;
      bestParams.swap(params);
    } else if (cost == bestCost) {
      tie = true;
    }
  }
  if (!best) {
    const std::vector<std::string>& pats = builtinSignature(candidates[0]->id).params;
    DiagId id = DiagId::NoOverload;
    if (candidates.size() == 1 && e->operands.size() < pats.size()) id = DiagId::TooFewArguments;
    if (candidates.size() == 1 && e->operands.size() > pats.size()) id = DiagId::TooManyArguments;
    std::string msg = id == DiagId::TooFewArguments    ? "too few parameters in call to '" + std::string(e->name) + "'"
                      : id == DiagId::TooManyArguments ? "too many parameters in call to '" + std::string(e->name) + "'"
                                                       : "no compatible overloaded function for '" + argTypesText(e) + "'";
    diags_.report(id, e->loc, msg, e->length);
    e->type = types_.error();
    return true;
  }
  (void)tie;  // equal costs pick the earlier table entry, as the table orders them
  // Fragment-only functions (ddx, ddy, fwidth) are checked once the entry
  // is known (check_stage.cpp): helpers a vertex entry never calls may use them.
  std::vector<bool> outs(bestParams.size());
  for (size_t i = 0; i < outs.size(); ++i) outs[i] = builtinOutParam(best->id, i);
  if (best->flags & GLSL)
    diags_.report(DiagId::GlslSpelling, e->loc,
                  "'" + std::string(e->name) + "' is GLSL; " + glslSpellingNote(e->name), static_cast<uint32_t>(e->name.size()));
  e->callKind = CallKind::Builtin;
  e->builtin = static_cast<uint16_t>(best->id);
  e->type = bestResult;
  applyArguments(e, bestParams, outs);
  if (best->id == BuiltinFn::BitfieldExtract || best->id == BuiltinFn::BitfieldInsert) checkBitRange(e);
  return true;
}

// bitfieldExtract and bitfieldInsert with a constant offset and count: SPIR-V
// leaves the result undefined where the bits run past the value's 32.
void Checker::checkBitRange(const Expr* e) {
  const Expr* offset = e->operands[e->operands.size() - 2].get();
  const Expr* count = e->operands.back().get();
  if (!offset->constant || !count->constant) return;
  const double o = offset->constValue, c = count->constValue;
  if (o >= 0 && c >= 0 && o + c <= 32) return;
  diags_.report(DiagId::BitRange, offset->loc,
                "offset " + std::to_string(int64_t(o)) + " and count " + std::to_string(int64_t(c)) + " of '" +
                    std::string(e->name) + "' leave the value's 32 bits (both must be at least 0 and add up to "
                    "at most 32); the result is undefined",
                offset->length);
}

// How well an argument of type `arg` matches a parameter, in the order of
// the function-matching rules of Cg 3.1 ("Function Overloading", rule 5):
// 0 the same type, 1 a promotion (a wider scalar kind, same shape), 2 another
// implicit conversion, 3 none. An out or inout parameter's value is copied
// back, so it needs the conversion both ways.
int Checker::matchRank(const Type* arg, const VarDecl* param) {
  auto rank = [&](const Type* from, const Type* to) {
    int c = conversionCost(from, to);
    return c == 0 ? 0 : c == 1 ? 1 : c < kNoConversion ? 2 : 3;
  };
  int r = rank(arg, param->type);
  if (param->dir != ParamDir::In) r = std::max(r, rank(param->type, arg));
  return r;
}

// Cg 3.1, "Function Overloading": the candidates with as many parameters as
// the call has arguments, or more when each excess parameter has a default;
// then, argument by argument from the left, only those whose parameter
// matches best (exactly, by promotion, by an implicit conversion); one must
// remain.
void Checker::resolveUserCall(Expr* e, std::vector<FunctionDecl*>& candidates) {
  std::vector<FunctionDecl*> set;
  for (FunctionDecl* f : candidates) {
    if (e->operands.size() > f->params.size()) continue;
    bool optional = true;
    for (size_t i = e->operands.size(); i < f->params.size(); ++i) optional = optional && f->params[i]->init;
    if (optional) set.push_back(f);
  }
  for (size_t i = 0; i < e->operands.size() && !set.empty(); ++i) {
    int best = 3;
    for (FunctionDecl* f : set) best = std::min(best, matchRank(e->operands[i]->type, f->params[i].get()));
    if (best == 3) {
      set.clear();
      break;
    }
    std::erase_if(set, [&](FunctionDecl* f) { return matchRank(e->operands[i]->type, f->params[i].get()) != best; });
  }
  FunctionDecl* best = set.empty() ? nullptr : set[0];
  std::vector<FunctionDecl*> tied(set.begin() + (set.empty() ? 0 : 1), set.end());
  if (!best) {
    if (candidates.size() == 1) {
      FunctionDecl* f = candidates[0];
      size_t required = f->params.size();
      while (required > 0 && f->params[required - 1]->init) --required;
      if (e->operands.size() < required) {
        diags_.report(DiagId::TooFewArguments, e->loc, "too few parameters in call to '" + f->mangled + "'", e->length);
      } else if (e->operands.size() > f->params.size()) {
        diags_.report(DiagId::TooManyArguments, e->loc, "too many parameters in call to '" + f->mangled + "'",
                      e->length);
      } else {
        // The first argument that does not convert, in either direction for
        // an out or inout parameter (its value is copied back).
        bool reported = false;
        for (size_t i = 0; i < e->operands.size() && !reported; ++i) {
          const Type* arg = e->operands[i]->type;
          const Type* param = f->params[i]->type;
          bool in = conversionCost(arg, param) < kNoConversion;
          bool back = f->params[i]->dir == ParamDir::In || conversionCost(param, arg) < kNoConversion;
          if (in && back) continue;
          std::string what = !in ? "cannot convert '" + arg->name + "' to '" + param->name + "'"
                                 : "the " + std::string(f->params[i]->dir == ParamDir::Out ? "out" : "inout") +
                                       " parameter's '" + param->name + "' cannot be converted back to '" +
                                       arg->name + "'";
          diags_.report(DiagId::IncompatibleArgument, e->operands[i]->loc,
                        "incompatible type for parameter " + std::to_string(i + 1) + " of '" + f->mangled +
                            "': " + what,
                        e->operands[i]->length);
          reported = true;
        }
        if (!reported)
          diags_.report(DiagId::NoOverload, e->loc, "no compatible overloaded function for '" + argTypesText(e) + "'",
                        e->length);
      }
    } else {
      size_t d = diags_.report(DiagId::NoOverload, e->loc,
                               "no compatible overloaded function for '" + argTypesText(e) + "'", e->length);
      for (FunctionDecl* f : candidates) diags_.note(d, f->loc, "candidate: " + f->mangled);
    }
    e->type = types_.error();
    return;
  }
  if (!tied.empty()) {
    size_t d = diags_.report(DiagId::AmbiguousOverload, e->loc, "ambiguous call to '" + argTypesText(e) + "'",
                             e->length);
    diags_.note(d, best->loc, "candidate: " + best->mangled);
    for (FunctionDecl* f : tied) diags_.note(d, f->loc, "candidate: " + f->mangled);
  }
  FunctionDecl* target = best->definition ? best->definition : best;
  e->callKind = CallKind::Function;
  e->callee = target;
  e->type = target->type;
  if (current_) calls_[current_].push_back({target, e->loc});
  // Parameters past the arguments take their defaults (lowering evaluates
  // them at the call).
  std::vector<const Type*> params(e->operands.size());
  std::vector<bool> outs(e->operands.size());
  for (size_t i = 0; i < e->operands.size(); ++i) {
    params[i] = best->params[i]->type;
    outs[i] = best->params[i]->dir != ParamDir::In;
  }
  applyArguments(e, params, outs);
}

void Checker::checkConstructor(Expr* e, const Type* t) {
  e->callKind = CallKind::Constructor;
  e->type = t;
  if (t->kind == TypeKind::Struct && !holdsSampler(t)) {
    // A struct's constructor takes its members in order (libretro's
    // `coords = tex_coords(tex, PREV.tex_coord, ...)`), each converted as an
    // initializer would be.
    if (e->operands.size() != t->fields.size()) {
      diags_.report(DiagId::BadConstructor, e->loc,
                    "constructor of '" + t->name + "' needs " + std::to_string(t->fields.size()) + " members, got " +
                        std::to_string(e->operands.size()),
                    e->length);
      e->type = types_.error();
      return;
    }
    for (size_t i = 0; i < e->operands.size(); ++i) {
      if (e->operands[i]->type->isError()) {
        e->type = types_.error();
        return;
      }
      e->operands[i] = convert(std::move(e->operands[i]), t->fields[i], "a constructor");
    }
    return;
  }
  if (!t->isNumeric()) {
    diags_.report(DiagId::BadConstructor, e->loc, "'" + t->name + "' has no constructor", e->length);
    e->type = types_.error();
    return;
  }
  uint32_t total = 0;
  for (auto& a : e->operands) {
    if (a->type->isError()) { e->type = types_.error(); return; }
    if (!a->type->isNumeric()) {
      diags_.report(DiagId::BadConstructor, a->loc, "'" + a->type->name + "' cannot build a '" + t->name + "'",
                    a->length);
      e->type = types_.error();
      return;
    }
    total += a->type->components();
  }
  // float3x3(m) of a larger matrix takes its upper-left corner, as the cast
  // (float3x3)m does (NVIDIA's examples build normal matrices so).
  if (t->kind == TypeKind::Matrix && e->operands.size() == 1) {
    const Type* from = e->operands[0]->type;
    if (from->kind == TypeKind::Matrix && from != t && from->rows >= t->rows && from->cols >= t->cols &&
        total != t->components()) {
      auto c = tu_.makeExpr(ExprKind::Convert, e->operands[0]->loc);
      c->type = t;
      c->length = e->operands[0]->length;
      c->operands.push_back(std::move(e->operands[0]));
      e->operands[0] = std::move(c);
      return;
    }
  }
  // float4(x) smears one scalar; otherwise the components add up exactly.
  bool smear = e->operands.size() == 1 && e->operands[0]->type->components() == 1;
  if (!smear && total != t->components()) {
    diags_.report(DiagId::BadConstructor, e->loc,
                  "constructor of '" + t->name + "' needs " + std::to_string(t->components()) + " components, got " +
                      std::to_string(total),
                  e->length);
    e->type = types_.error();
    return;
  }
  for (auto& a : e->operands) {
    // The target first: the moved-from `a` may be read after the move otherwise
    // (argument order is unspecified; clang moves first).
    const Type* to = types_.withScalar(a->type, t->scalar);
    a = convert(std::move(a), to, "a constructor");
  }
  if (e->operands.size() == 1 && e->operands[0]->constant) {
    e->constant = t->components() == 1;
    e->constValue = e->operands[0]->constValue;
  }
}

void Checker::checkArrayConstructor(Expr* e, const Type* element) {
  e->callKind = CallKind::Constructor;
  uint32_t n = static_cast<uint32_t>(e->operands.size());
  if (e->arraySize) {
    checkExpr(e->arraySize);
    uint32_t size = 0;
    if (e->arraySize->type->isError() || !evalArraySize(e->arraySize.get(), &size)) {
      e->type = types_.error();
      return;
    }
    if (size != n) {
      diags_.report(DiagId::BadConstructor, e->loc,
                    "array constructor of '" + element->name + "[" + std::to_string(size) + "]' needs " +
                        std::to_string(size) + " elements, got " + std::to_string(n),
                    e->length);
      e->type = types_.error();
      return;
    }
  }
  if (n == 0) {
    diags_.report(DiagId::BadConstructor, e->loc, "an array constructor needs at least one element", e->length);
    e->type = types_.error();
    return;
  }
  for (auto& a : e->operands) a = convert(std::move(a), element, "an array constructor");
  e->type = types_.array(element, n);
}

// The fixed-precision texture functions of the fp30/fp40 profiles: `h4tex2D`,
// `f1tex2D`, `x3texCUBEproj`, ... (a precision f, h or x, a size 1-4, then any
// texture function): the lookup, its first N components in float, half or
// fixed (Cg 3.1 standard library; all three are 32-bit floats here).
bool Checker::resolvePrecisionTexture(ExprPtr& ep) {
  Expr* e = ep.get();
  std::string_view n = e->name;
  if (n.size() < 6 || (n[0] != 'f' && n[0] != 'h' && n[0] != 'x') || n[1] < '1' || n[1] > '4' ||
      n.substr(2, 3) != "tex")
    return false;
  if (!resolveTextureAs(e, n.substr(2))) return false;
  if (e->type->isError()) return true;
  if (e->texForm == static_cast<uint8_t>(TexForm::Size)) {
    diags_.report(DiagId::NoOverload, e->loc, "'" + std::string(n) + "': a size query has no precision form",
                  e->length);
    e->type = types_.error();
    return true;
  }
  ScalarKind k = n[0] == 'h' ? ScalarKind::Half : n[0] == 'x' ? ScalarKind::Fixed : ScalarKind::Float;
  uint32_t size = static_cast<uint32_t>(n[1] - '0');
  auto c = tu_.makeExpr(ExprKind::Convert, e->loc);
  c->type = size == 1 ? types_.scalar(k) : types_.vector(k, size);
  c->length = e->length;
  c->operands.push_back(std::move(ep));
  ep = std::move(c);
  return true;
}

// GLSL's depth-compare lookups, accepted with warning CV100 (docs/language.md,
// "GLSL spellings"): shadow1D/shadow2D(s, coordinate with the reference
// after it) are Cg's tex1D/tex2D compare forms, shadow1DProj/shadow2DProj
// its projective ones, and make the sampler a shadow sampler.
bool Checker::resolveGlslShadow(Expr* e) {
  static constexpr std::pair<std::string_view, std::string_view> kShadow[] = {
      {"shadow1D", "tex1D"}, {"shadow2D", "tex2D"}, {"shadow1DProj", "tex1Dproj"}, {"shadow2DProj", "tex2Dproj"}};
  std::string_view cg;
  for (const auto& [glsl, name] : kShadow)
    if (e->name == glsl) cg = name;
  if (cg.empty()) return false;
  diags_.report(DiagId::GlslSpelling, e->loc,
                "'" + std::string(e->name) + "' is GLSL; Cg calls it " + std::string(cg) + " (a depth compare)",
                e->length);
  if (!e->operands.empty() && e->operands[0]->kind == ExprKind::Name && e->operands[0]->var)
    e->operands[0]->var->shadowSampler = true;
  return resolveTextureAs(e, cg);
}

// resolveTexture for a call spelled another way (the precision forms, GLSL's
// names): resolved as `name`, the call keeping its own name for messages.
bool Checker::resolveTextureAs(Expr* e, std::string_view name) {
  std::string_view spelled = e->name;
  e->name = name;
  bool resolved = resolveTexture(e);
  e->name = spelled;
  return resolved;
}

void Checker::checkCall(ExprPtr& ep) {
  Expr* e = ep.get();
  for (auto& a : e->operands) checkExpr(a);
  for (auto& a : e->operands)
    if (a->type->isError()) { e->type = types_.error(); return; }
  if (e->castType && (!e->castType->name.empty() || e->castType->inlineStruct)) {
    const Type* t = resolveType(*e->castType, nullptr, e->loc);
    if (t->isError()) { e->type = t; return; }
    if (e->arrayCtor) return checkArrayConstructor(e, t);
    return checkConstructor(e, t);
  }
  auto it = functions_.find(e->name);
  if (it != functions_.end() && !it->second.empty()) return resolveUserCall(e, it->second);
  if (resolveGeometryCall(e)) return;
  if (resolveTexture(e)) return;
  if (resolvePrecisionTexture(ep)) return;
  if (resolveGlslShadow(e)) return;
  if (resolveBuiltin(e)) return;
  if (lookup(e->name)) {
    diags_.report(DiagId::UndefinedFunction, e->loc, "'" + std::string(e->name) + "' is a variable, not a function", e->length);
  } else if (const char* where = unsupportedStdlib(e->name)) {
    diags_.report(DiagId::UnsupportedFeature, e->loc,
                  "'" + std::string(e->name) + "' is a Cg standard-library function (" + where +
                      ") that cgvk does not support",
                  e->length);
  } else {
    diags_.report(DiagId::UndefinedFunction, e->loc, "call to undefined function '" + std::string(e->name) + "'", e->length);
  }
  e->type = types_.error();
}

}  // namespace cgvk
