// The checker's shared state; rules are split by area: check_decl.cpp
// (declarations, functions, the entry), check_stmt.cpp, check_flow.cpp (out
// parameters written on every path), check_expr.cpp, check_call.cpp (calls,
// overloads, the standard library, constructors), check_texture.cpp (the
// texture functions), conversions.cpp, interface.cpp (semantics and the
// uniform block), check_stage.cpp (what the entry reaches: stage rules).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "sema/builtins.h"
#include "sema/sema.h"

namespace cgvk {

// Whether `v` is declared AttribArray<T> (a geometry program's per-vertex input).
bool isAttribArray(const VarDecl* v);

// The emitVertex calls `f` runs at least and at most (sema/emit_count.cpp);
// `most` is UINT64_MAX where a loop of unknown trips emits.
struct EmitCount {
  uint64_t least = 0, most = 0;
};
EmitCount countEmits(const FunctionDecl* f);

// Cost of an implicit conversion, for overload ranking; kNoConversion if none.
constexpr int kNoConversion = 1 << 20;

class Checker {
 public:
  Checker(TranslationUnit& tu, TypeTable& types, const SemaOptions& options, DiagList& diags)
      : tu_(tu), types_(types), opts_(options), diags_(diags) {}
  std::unique_ptr<EntryInterface> run();

  // ---- conversions.cpp
  int conversionCost(const Type* from, const Type* to) const;
  // Wraps `e` in a Convert to `to`; reports C1020/C7011 for `what` when needed.
  ExprPtr convert(ExprPtr e, const Type* to, const char* what);
  bool explicitlyConverts(const Type* from, const Type* to);
  const Type* commonType(const Type* a, const Type* b, Loc loc, bool* truncated);
  static int scalarRank(ScalarKind k);

 private:
  // ---- check_decl.cpp
  const Type* resolveType(TypeSpec& spec, ExprList* dims, Loc loc);
  const Type* resolveStruct(StructDecl* s);
  void declareGlobal(VarDecl* v);
  void declareFunction(FunctionDecl* f);
  int profileFit(FunctionDecl* f, bool report = true);
  std::map<const FunctionDecl*, int> fits_;  // profileFit of each declared function
  void checkFunctionBody(FunctionDecl* f);
  void checkVarDecl(VarDecl* v);
  void checkInit(ExprPtr& init, const Type* t);
  void checkRecursion();
  void checkDefinitions();
  bool evalArraySize(Expr* e, uint32_t* out);
  std::string signatureText(const FunctionDecl* f) const;

  // ---- check_stmt.cpp
  void checkStmt(Stmt* s);
  void checkCondition(ExprPtr& e, const char* what);
  void warnUnused();
  void checkOutputsWritten(FunctionDecl* f);  // check_flow.cpp

  // ---- check_expr.cpp
  // Checks an expression in place (it may be replaced by a converted node).
  void checkExpr(ExprPtr& e);
  void checkName(Expr* e);
  void checkUnary(ExprPtr& e);
  void checkIncDec(Expr* e);
  void checkBinary(ExprPtr& e);
  void checkAssign(ExprPtr& e);
  void checkConditional(ExprPtr& e);
  void checkMember(Expr* e);
  void checkIndex(Expr* e);
  void checkCast(ExprPtr& e);
  void requireLValue(Expr* e, const char* what);
  void markWritten(Expr* e);
  void foldConstant(Expr* e);

  // ---- check_call.cpp
  void checkCall(ExprPtr& e);
  void checkConstructor(Expr* e, const Type* t);
  void checkArrayConstructor(Expr* e, const Type* element);
  bool resolveBuiltin(Expr* e);
  bool resolveMul(Expr* e);
  void checkBitRange(const Expr* e);
  bool resolveTexture(Expr* e);
  bool resolvePrecisionTexture(ExprPtr& ep);
  bool resolveGlslShadow(Expr* e);
  bool resolveTextureAs(Expr* e, std::string_view name);  // check_texture.cpp
  bool instantiate(const BuiltinInfo& b, Expr* e, std::vector<const Type*>* params, const Type** result, int* cost);
  int matchRank(const Type* arg, const VarDecl* param);
  void checkDefault(FunctionDecl* f, VarDecl* p);
  void resolveUserCall(Expr* e, std::vector<FunctionDecl*>& candidates);
  void applyArguments(Expr* e, const std::vector<const Type*>& params, const std::vector<bool>& outParams);

  // ---- interface.cpp
  std::unique_ptr<EntryInterface> buildInterface(FunctionDecl* entry);

  // ---- check_stage.cpp
  // The user's errors in what the entry reaches: stage-only functions and
  // statements, forms cgvk lacks.
  void checkReachedUses(FunctionDecl* entry);
  void checkReachedCall(const Expr* e);
  void checkSamplerValue(const Expr* target, const Expr* value);  // target null: a local's initializer

  // ---- check_geometry.cpp
  // The entry's primitives (the words before it, else -po), which give
  // AttribArray its length; emitVertex and restartStrip; the outputs the
  // calls the entry reaches write, and the vertices it emits.
  void findGeometryPrimitives();
  bool resolveGeometryCall(Expr* e);
  void finishGeometry(FunctionDecl* entry, EntryInterface& iface);
  void checkGeometryParameters(FunctionDecl* entry, const EntryInterface& iface);
  void placeEmittedOutputs(const std::set<const FunctionDecl*>& reached, EntryInterface& iface);
  std::optional<InputPrimitive> geometryInput_;
  OutputPrimitive geometryOutput_ = OutputPrimitive::Triangle;
  uint32_t attribArrayLength_ = 0;  // 0 outside geometry programs: AttribArray stays unsized
  struct EmitArg {
    std::string semantic;  // as written, or the argument's variable's
    Loc loc;
    uint32_t length = 1;
    Interpolation interpolation = Interpolation::Default;  // TEXCOORD0.FLAT, or the variable's `flat`
  };
  struct EmitCall {
    Expr* call;
    FunctionDecl* function;
    std::vector<EmitArg> args;
  };
  std::vector<EmitCall> emitCalls_;  // in check order

  // ---- check_tessellation.cpp
  // The entry's patch words (PATCH_n, the domain, spacing, winding, point
  // mode: before it, else -po), which give AttribArray its length; its
  // parameters and outputs.
  FunctionDecl* stageEntry();  // the entry function this compile's profile picks, or null
  void findTessellationWords();
  void finishTessellation(FunctionDecl* entry, EntryInterface& iface);
  struct TessWords {
    uint32_t patch = 0;
    std::optional<TessDomain> domain;
    TessSpacing spacing = TessSpacing::Equal;
    TessOrder order = TessOrder::Cw;
    bool pointMode = false;
  };
  std::optional<TessWords> tessWords_;

  // ---- scopes
  void push() { scopes_.emplace_back(); }
  void pop() { scopes_.pop_back(); }
  bool declare(VarDecl* v);
  VarDecl* lookup(std::string_view name) const;

  TranslationUnit& tu_;
  TypeTable& types_;
  const SemaOptions& opts_;
  DiagList& diags_;
  std::vector<std::unordered_map<std::string_view, VarDecl*>> scopes_;  // keys: the VarDecls' names
  std::map<std::string, std::vector<FunctionDecl*>, std::less<>> functions_;
  std::map<std::string, const Type*, std::less<>> typeNames_;  // structs and typedefs
  FunctionDecl* current_ = nullptr;
  int loopDepth_ = 0;
  bool sawReturnValue_ = false;
  uint32_t nextId_ = 1;
  struct Call {
    FunctionDecl* callee;
    Loc loc;
  };
  std::map<FunctionDecl*, std::vector<Call>> calls_;  // call graph, for recursion
  // The diagnostics each function's body gave, [begin, end).
  struct FunctionDiags {
    FunctionDecl* function;
    size_t begin, end;
  };
  std::vector<FunctionDiags> functionDiags_;
  // A constant index past an AttribArray's length, which is the entry's
  // primitive's: reported only where the entry reaches it (another
  // entry's function may be written for another primitive).
  struct AttribIndex {
    FunctionDecl* function;
    Loc loc;
    std::string message;
  };
  std::vector<AttribIndex> attribIndexes_;
  // The functions the entry reaches; none when there is no single entry.
  std::optional<std::set<FunctionDecl*>> reachedFromEntry();
  void demoteUnreached();
  std::set<std::pair<uint32_t, uint32_t>> undefinedTypesReported_;  // C1010 places (file, offset)
};

}  // namespace cgvk
