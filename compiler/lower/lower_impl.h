// The lowering's shared state; split by area: lower_types.cpp (types,
// constants, conversions), lower_expr.cpp (expressions and l-values),
// lower_builtins.cpp (the standard library), lower_texture.cpp (the texture
// functions), lower_stmt.cpp (statements and functions), lower_inline.cpp
// (calls lowered in place), lower_samplers.cpp (samplers in structs and
// variables), lower_entry.cpp (the entry wrapper for each mode, reflection),
// lower_compute.cpp (the compute batch wrapper).
//
// Representation: a Cg floatRxC is a SPIR-V matrix of R columns, each a
// vecC holding one Cg row, as glslang and DXC represent HLSL matrices. So
// m[i] is column i, mul(M, v) is OpVectorTimesMatrix(v, M), and in the
// uniform block (ColMajor, MatrixStride 16) each Cg row is contiguous.
#pragma once

#include <deque>
#include <functional>
#include <map>
#include <set>
#include <unordered_set>
#include <unordered_map>

#include "sema/builtins.h"
#include "sema/layout.h"
#include "lower/builder.h"
#include "lower/lower.h"

namespace cgvk {

// A place that can be read or written: a pointer plus a final swizzle; or,
// for a variable the program never writes, its value (read-only).
struct LValue {
  uint32_t pointer = 0;              // pointer to `type` (after the access chain)
  uint32_t value = 0;                // instead of `pointer`: the SSA value of type `type`
  const Type* type = nullptr;        // the type at `pointer`
  spv::StorageClass storage = spv::StorageClassFunction;
  bool block = false;                // in a uniform block: layout types, read-only
  BlockLayout layout = BlockLayout::Std140;  // that block's (a Cg buffer's: Registers)
  Swizzle swizzle;                   // component selection on a vector (empty: whole value)
  Swizzle matrixElems;               // matrix swizzle: row*4+col per element
  const Type* resultType = nullptr;  // the type of the selected value
};

// A sampler known at compile time: a variable and the field path down to it.
using SamplerKey = std::pair<const VarDecl*, std::vector<int>>;

// An interface path as a SPIR-V name: "IN.position" -> "IN_position".
std::string varName(const std::string& path);

// A built-in's name (grammar/semantics.def) as SPIR-V's BuiltIn.
spv::BuiltIn builtinOf(const std::string& name);

// The reflection of an entry's varying: its name, semantic, type, location,
// built-in and parameter (the compute form's fields left at their defaults).
Varying reflectVarying(const InterfaceVar& v);

// A sampler dimension's SPIR-V image (grammar/sampler_dims.def).
struct SamplerImage {
  spv::Dim dim;
  bool arrayed;
  uint32_t coords, sizeDims;
};
const SamplerImage& samplerImage(SamplerDim d);

class Lowerer {
 public:
  Lowerer(const TranslationUnit& tu, const EntryInterface& iface, TypeTable& types, const LowerOptions& options,
          DiagList& diags)
      : tu_(tu), iface_(iface), types_(types), opts_(options), diags_(diags), b_(options.spirvVersion) {}
  std::vector<uint32_t> run(Reflection* reflection);

  // ---- lower_types.cpp
  uint32_t typeId(const Type* t);        // value type (Function/Private storage, SSA values)
  uint32_t blockTypeId(const Type* t, BlockLayout layout = BlockLayout::Std140);  // uniform-block layout type
  uint32_t scalarTypeId(ScalarKind k);
  uint32_t ptr(spv::StorageClass sc, uint32_t type) { return b_.typePointer(sc, type); }
  uint32_t constant(const Type* t, double v);  // a scalar smeared over t's shape
  uint32_t constantInit(const Expr* e, const Type* t);  // an initializer of literals alone, or 0
  uint32_t convertValue(uint32_t v, const Type* from, const Type* to);
  uint32_t castValue(uint32_t v, const Type* from, const Type* to);  // explicit casts too
  void decorateInterpolation(uint32_t var, Interpolation how);
  void declareStaticLocal(const VarDecl* v);
  void makeStaticLocals();
  struct StaticLocal {
    LValue place;   // a Private variable
    uint32_t init;  // its initial value, stored again before each vertex
  };
  std::map<const VarDecl*, StaticLocal> staticLocals_;
  // While set, float arithmetic results are decorated NoContraction: the
  // value of a `precise` variable is computed as written (Cg 3.1's precise,
  // GLSL's and SPIR-V's meaning), never fused into an fma.
  bool precise_ = false;
  struct PreciseScope {
    Lowerer* l;
    bool saved;
    PreciseScope(Lowerer* lowerer, bool on) : l(lowerer), saved(lowerer->precise_) { l->precise_ = saved || on; }
    ~PreciseScope() { l->precise_ = saved; }
  };
  uint32_t contracted(uint32_t id);  // decorates id NoContraction under precise_
  uint32_t boolType(const Type* shape);  // bool of shape
  // A float matrix of 2 to 4 rows and columns is a SPIR-V matrix; any other
  // Cg matrix (int, bool, one row or column) is an array of its rows.
  static bool nativeMatrix(const Type* t);
  const Type* rowType(const Type* t);  // the type of m[i]
  // Composite indices of element (r, c): rows of one column are scalars.
  static std::vector<uint32_t> elementIndices(const Type* t, uint32_t r, uint32_t c);
  std::vector<uint32_t> components(uint32_t v, const Type* t);  // scalars, row-major
  uint32_t matrixFromComponents(const Type* t, const std::vector<uint32_t>& parts);

 private:
  // ---- lower_expr.cpp
  uint32_t expr(const Expr* e);
  bool addressable(const Expr* e) const;
  LValue lvalue(const Expr* e);
  uint32_t load(const LValue& lv);
  void store(const LValue& lv, uint32_t value);
  uint32_t loadBlock(uint32_t pointer, const Type* t, BlockLayout layout);
  // A value of t's block layout type as a value of t.
  uint32_t fromBlock(uint32_t v, const Type* t, BlockLayout layout);
  LValue uniformPlace(const UniformRoot& r);  // a uniform's member of its block
  uint32_t binary(Tok op, const Type* operandType, const Type* resultType, uint32_t a, uint32_t b);
  uint32_t signedRemainder(const Type* t, const Type* result, uint32_t a, uint32_t b);
  uint32_t unary(const Expr* e);
  uint32_t incDec(const Expr* e);
  uint32_t assign(const Expr* e);
  uint32_t conditional(const Expr* e);
  uint32_t member(const Expr* e);
  uint32_t index(const Expr* e);
  uint32_t constructor(const Expr* e);
  uint32_t call(const Expr* e);
  // An out or inout argument `a`: the place it names, and the value going in
  // and coming back as the parameter's type (a->type), converted where sema
  // wrapped the place in an l-value Convert (its type differs).
  LValue outPlace(const Expr* a);
  uint32_t loadOut(const Expr* a, const LValue& place);
  void storeOut(const Expr* a, const LValue& place, uint32_t value);
  uint32_t initList(const Expr* e, const Type* t);
  uint32_t perRow(const Type* t, const std::function<uint32_t(const Type* rowType, uint32_t row)>& f);
  // a op b on operands of type t, row by row for matrices; the result has
  // t's type unless `result` says otherwise (comparisons give bools).
  uint32_t componentwise(spv::Op op, const Type* t, uint32_t a, uint32_t b, const Type* result = nullptr);
  uint32_t rowwise(spv::Op op, const Type* t, uint32_t v);  // a unary op, row by row for matrices

  // ---- lower_builtins.cpp
  // A standard-library call: its values (0 for out arguments, which are
  // places), their types, the result's type and the first argument's.
  struct BuiltinCall {
    const Expr* e;
    BuiltinFn fn;
    const Type* t;
    const Type* a0;
    std::vector<uint32_t> args;
    std::vector<const Type*> argTypes;
  };
  uint32_t builtin(const Expr* e);
  // The families lowering spells out (the rest are GLSL.std.450 instructions).
  uint32_t builtinReduce(const BuiltinCall& c);
  uint32_t builtinArith(const BuiltinCall& c);
  uint32_t builtinClassify(const BuiltinCall& c);
  uint32_t builtinWithOuts(const BuiltinCall& c);
  uint32_t builtinMatrix(const BuiltinCall& c);
  uint32_t builtinBits(const BuiltinCall& c);
  uint32_t builtinPacking(const BuiltinCall& c);
  uint32_t builtinFragment(const BuiltinCall& c);
  uint32_t noLowering(const BuiltinCall& c);  // an internal error: sema lets no such call through
  uint32_t glsl(const Type* t, uint32_t inst, const std::vector<uint32_t>& args,
                const std::vector<const Type*>& argTypes);
  uint32_t mul(const Expr* e);
  uint32_t mulByComponents(const Type* a, const Type* b, const Type* result, uint32_t va, uint32_t vb);
  uint32_t samplerTypeId(const Type* t, bool shadow);

  // ---- lower_texture.cpp: one function per kind of lookup
  struct TextureCall {
    const Expr* e = nullptr;
    TexForm form = TexForm::Plain;
    SamplerDim dim = SamplerDim::Dim2D;
    bool rect = false;
    uint32_t n = 2;            // the coordinate's components (RECT: 2)
    bool shadowMap = false;    // a sampler used with depth compares: a depth image
    bool projWithRef = false;  // texNDproj with (s, t, r, q)
    bool shadow = false;       // this lookup compares
    uint32_t si = 0;           // the sampled image
    const Type* ct = nullptr;  // the coordinate's type
    uint32_t c = 0;            // the coordinate (RECT: normalized; a dynamic offset added)
    uint32_t offsetId = 0, offsetMask = 0;  // a constant texel offset
    uint32_t dynamicOffset = 0;             // any other
    uint32_t zero = 0;                      // float 0
    uint32_t v4 = 0;                        // float4, the result's type
  };
  uint32_t texture(const Expr* e);
  uint32_t textureSize(const TextureCall& tc);
  void textureRectCoordinate(TextureCall& tc);
  void textureOffset(TextureCall& tc);
  uint32_t texturePlain(const TextureCall& tc);
  uint32_t textureProj(const TextureCall& tc);
  uint32_t textureLevel(const TextureCall& tc);
  uint32_t textureGrad(const TextureCall& tc);
  uint32_t textureFetch(const TextureCall& tc);
  uint32_t textureSample(const TextureCall& tc, bool proj, uint32_t coord, uint32_t dref, uint32_t mask,
                         std::vector<uint32_t> extra);
  uint32_t texImage(const TextureCall& tc);
  uint32_t texPart(uint32_t v, const Type* vt, const std::vector<uint32_t>& comps);
  uint32_t texVector(const std::vector<uint32_t>& parts);

  // ---- lower_stmt.cpp
  void stmt(const Stmt* s);
  void ifStmt(const Stmt* s);
  void loop(const Stmt* s);
  uint32_t function(const FunctionDecl* f);  // the function's id (lowered on first use)
  void lowerFunction(const FunctionDecl* f, uint32_t id);
  void declareLocal(const VarDecl* v);
  // Whether `v`, a parameter or local, can be its value alone: nothing
  // writes it, and no sampler or array in it needs a place.
  static bool valueOnly(const VarDecl* v);
  void nameValue(uint32_t id, std::string_view name);
  void unreachableMerge(uint32_t merge);
  // `condition` (0: none) and the guard of a loop of a vertex program (loop()).
  uint32_t loopGuard(uint32_t guard, uint32_t condition);
  static constexpr int32_t kMaxVertexLoopIterations = 1 << 15;

  // ---- lower_inline.cpp
  bool inlinable(const FunctionDecl* f);
  // Whether evaluating `e` changes nothing but its value: no assignment or
  // increment of anything but a called function's own locals, no out or
  // inout argument, no static local written.
  bool effectFree(const Expr* e);
  bool effectFree(const FunctionDecl* f);
  size_t expandedSize(const FunctionDecl* f);  // f's body with every call inlined, in AST nodes (saturating)
  LValue paramPlace(const VarDecl* p, uint32_t arg);  // a parameter's place, given its argument
  // Lowers f's body here with `args` (as paramPlace takes them); returns its value (0 for void).
  uint32_t inlineBody(const FunctionDecl* f, const std::vector<uint32_t>& args);

  // ---- lower_samplers.cpp
  bool samplerSource(const Expr* e, SamplerKey* key);
  uint32_t resolveSampler(const SamplerKey& key, Loc loc);
  uint32_t samplerPointer(const Expr* e);           // the UniformConstant pointer a sampler expression names
  void aliasSamplers(const Expr* target, const Expr* source);  // after `target = source` on a local
  void aliasSamplers(const SamplerKey& to, const Expr* source);
  void resolveGlobalSamplers();
  uint32_t blockField(const Type* st, int field);   // a struct field's index in the block form
  uint32_t placeholder(const Type* t);              // the value standing for samplers (an int 0 for each)

  // ---- lower_entry.cpp
  void buildBlock();
  void buildSamplers();
  void entryWrapper(Reflection* refl);
  void graphicsWrapper(Reflection* refl);
  void initStatics();
  uint32_t callEntry(const std::vector<uint32_t>& inValues, std::vector<uint32_t>* outVars);
  std::vector<uint32_t> entryArguments(std::map<int, std::map<std::vector<int>, uint32_t>>& leaves);
  uint32_t assembleInput(const Type* t, int param, std::vector<int>& path,
                         const std::map<std::vector<int>, uint32_t>& leaves);

  const Type* outputStoreType(const InterfaceVar& v);
  uint32_t outputValue(uint32_t value, const Type* from, const std::string& builtin, const Type* storeType);

  // ---- lower_geometry.cpp
  void geometryWrapper(Reflection* refl);
  void geometryOutputs(Reflection* refl);
  uint32_t geometryInput(const InterfaceVar& v);
  uint32_t emitVertex(const Expr* e);  // and restartStrip: builtin() calls it for both
  struct GeometryOutput {
    uint32_t var = 0;             // the Output variable (ClipDistance: the array)
    const Type* storeType = nullptr;
    int32_t clipIndex = -1;       // CLPn: n
  };
  std::vector<GeometryOutput> geometryOutputs_;  // by index in iface_.outputs

  // ---- lower_tessellation.cpp
  void tessControlWrapper(Reflection* refl);
  void tessEvalModes(uint32_t mainId, Reflection* refl);
  uint32_t tessEvalInput(const InterfaceVar& v);
  uint32_t levelVariable(const InterfaceVar& v, spv::StorageClass sc);
  uint32_t patchVariable(const InterfaceVar& v, spv::StorageClass sc, const Type* t);

  // ---- lower_compute.cpp
  struct Stream;
  void computeWrapper(Reflection* refl);
  const Type* streamElement(const Type* t);
  Stream inputStream(const InterfaceVar& v, uint32_t binding);
  Stream outputStream(const InterfaceVar& v, uint32_t binding);
  // Vertex `j` of the invocation, `vertex` its index (clamped to the
  // count), `words` the packed inputs' words for all its vertices.
  std::vector<uint32_t> computeVertex(const std::vector<Stream>& in, const std::vector<Stream>& out, uint32_t vertex,
                                      const std::vector<std::vector<uint32_t>>& words, uint32_t j);
  uint32_t fetchTexel(const Stream& s, uint32_t index);
  std::vector<uint32_t> packOutput(const Stream& s, const std::vector<uint32_t>& values);

  const TranslationUnit& tu_;
  const EntryInterface& iface_;
  TypeTable& types_;
  const LowerOptions& opts_;
  DiagList& diags_;
  ModuleBuilder b_;

  std::unordered_map<const Type*, uint32_t> typeIds_;
  std::unordered_map<const Type*, uint32_t> blockTypeIds_[2];  // by BlockLayout
  std::unordered_map<const VarDecl*, LValue> vars_;           // variables in scope: their places
  std::vector<const VarDecl*> functionVars_;                   // the parameters and locals of currentFn_ in vars_
  std::unordered_set<uint32_t> namedValues_;                    // values named after a variable
  std::unordered_map<const FunctionDecl*, uint32_t> fnIds_;
  std::deque<const FunctionDecl*> pendingFns_;
  std::unordered_map<const FunctionDecl*, size_t> expanded_;  // expandedSize's memo
  std::unordered_map<const FunctionDecl*, bool> effectFree_;  // effectFree's memo
  // The uniform block's variable, then each Cg buffer's (iface_.buffers).
  std::vector<uint32_t> blockVars_;
  std::unordered_map<const VarDecl*, const UniformRoot*> blockMember_;  // global uniforms
  std::unordered_map<const VarDecl*, uint32_t> samplerVars_;
  std::map<SamplerKey, uint32_t> bindingAt_;  // uniform samplers, top-level and in structs: their variables
  std::map<SamplerKey, uint32_t> samplerAt_;  // sampler leaves of parameters, locals and assigned globals
  std::set<const Expr*> unresolvedGlobalSamplers_;  // right-hand sides no uniform sampler stands for
  std::vector<UniformRoot> uniformCopies_;                    // written global uniforms
  std::unordered_set<const VarDecl*> constantStatics_;        // statics their variable's initializer sets
  std::vector<uint32_t> interfaceIds_;                         // entry point interface (Input/Output)
  const FunctionDecl* currentFn_ = nullptr;
  // While a body with returns in tail position is inlined (inlineBody): a
  // return stores its value here (0 for void) and ends its branch at the
  // enclosing if's merge instead of leaving the function.
  struct InlineReturn {
    bool active = false;
    uint32_t pointer = 0;
  } inlineReturn_;
  struct LoopLabels {
    uint32_t merge, cont;
    bool broke;  // a break reaches the merge block
  };
  std::vector<LoopLabels> loops_;
  bool failed_ = false;
};

}  // namespace cgvk
