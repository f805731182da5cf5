// The abstract syntax tree of a Cg program, with source places.
//
// The parser builds it; semantic analysis (sema/) fills in the fields marked
// "sema" (types, resolved names and calls, implicit conversions) and lowering
// (lower/) reads them. Nodes are owned by unique_ptrs from their parents;
// expressions and statements live in the translation unit's NodeArena.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "source/source.h"
#include "syntax/node_arena.h"
#include "lex/token.h"

namespace cgvk {

struct Type;  // sema/types.h
struct FunctionDecl;
struct VarDecl;
struct StructDecl;

// ---- Types as written -------------------------------------------------------

struct Expr;
using ExprPtr = std::unique_ptr<Expr, NodeDelete>;
using ExprList = std::pmr::vector<ExprPtr>;  // in the node arena

// A type as spelled: a name (float4, Light, sampler2D) or an inline struct.
struct TypeSpec {
  Loc loc;
  std::string_view name;       // "float4", "Light" (in the node arena); empty for an inline struct
  StructDecl* inlineStruct = nullptr;  // `struct { ... } x;` (owned by the translation unit)
  bool isUnsigned = false;     // `unsigned int`
  const Type* resolved = nullptr;  // sema
};

static_assert(std::is_trivially_destructible_v<TypeSpec>, "freed with the node arena");
using TypeSpecPtr = std::unique_ptr<TypeSpec, NodeDelete>;  // in the node arena

// ---- Expressions ------------------------------------------------------------

// The elements a swizzle selects, at most four (sema keeps to that).
struct Swizzle {
  uint8_t count = 0;
  uint8_t at[4] = {};
  size_t size() const { return count; }
  bool empty() const { return count == 0; }
  uint32_t operator[](size_t i) const { return at[i]; }
  void push_back(uint32_t i) { at[count++] = static_cast<uint8_t>(i); }
  const uint8_t* begin() const { return at; }
  const uint8_t* end() const { return at + count; }
};

enum class ExprKind : uint8_t {
  IntLit, FloatLit, BoolLit,
  Name,        // a variable
  Unary,       // -x, !x, ~x, +x
  PreIncDec,   // ++x, --x
  PostIncDec,  // x++, x--
  Binary,      // x op y
  Assign,      // x = y, x op= y
  Conditional, // c ? a : b
  Comma,       // a, b
  Call,        // f(args), float4(args) (constructor), when callee names a type
  Cast,        // (float3)x
  Member,      // s.member, v.xyz (swizzle), m._m00_m11 (matrix swizzle)
  Index,       // a[i]
  InitList,    // { a, b, c } in an initializer
  Convert,     // sema: an implicit conversion of `operand` to `type`; with isLValue, an
               // out argument's place seen as its parameter's type (both ways)
};

enum class BuiltinFn : uint16_t;  // sema/builtins.h

// What a call resolved to (sema).
enum class CallKind : uint8_t { Unresolved, Function, Builtin, Constructor };
// What a member access resolved to (sema).
enum class MemberKind : uint8_t { Unresolved, Field, Swizzle, MatrixSwizzle };

struct Expr {
  // Small fields first, packed into 32 bytes: an Expr is made per node, so
  // padding between them would cost memory in proportion to the program.
  ExprKind kind;
  char suffix = 0;        // 'f', 'h', 'x', 'd' on a float literal, 'u' on an unsigned integer one, 0 if none
  bool boolValue = false;
  bool arrayCtor = false;  // Call: GLSL's `float[N](...)`, an array of castType
  Tok op = Tok::Eof;       // Unary, IncDec, Binary, Assign ops
  bool isLValue = false;                          // sema
  CallKind callKind = CallKind::Unresolved;       // sema
  Loc loc;
  uint32_t length = 1;  // characters covered on the first line, for carets

  // sema (the other small ones)
  int fieldIndex = -1;               // Member of a struct
  MemberKind memberKind = MemberKind::Unresolved;
  uint8_t texForm = 0;               // Texture calls: TexForm
  bool texShadow = false;            // Texture calls: a depth-compare form
  bool texOffset = false;            // Texture calls: the last argument is a texel offset
  bool constant = false;             // a compile-time constant (for array sizes)
  uint16_t builtin = 0;              // Call of a standard-library function (BuiltinFn)

  // Literals
  double floatValue = 0;
  int64_t intValue = 0;

  // Name, Member (field or swizzle text), Call (callee name); in the node arena
  std::string_view name;

  ExprList operands;  // children in source order
  TypeSpecPtr castType;           // Cast; Call of a constructor written as a type; else null
  ExprPtr arraySize;              // Call with arrayCtor: its N, null when written `float[](...)`

  // sema
  const Type* type = nullptr;
  VarDecl* var = nullptr;            // Name
  FunctionDecl* callee = nullptr;    // Call of a user function
  Swizzle swizzle;                   // Swizzle: component indices; MatrixSwizzle: row*4+col
  double constValue = 0;             // with `constant`

  Expr(ExprKind k, Loc l, NodeArena* arena) : kind(k), loc(l), operands(arena) {}
  // Everything it owns is in the arena (see NodeDelete).
  static constexpr bool kFreedWithArena = true;
};

// ---- Statements -------------------------------------------------------------

struct Stmt;
using StmtPtr = std::unique_ptr<Stmt, NodeDelete>;

enum class StmtKind : uint8_t {
  Block, Decl, Expr, If, For, While, DoWhile, Break, Continue, Return, Discard, Empty,
};

using VarDeclPtr = std::unique_ptr<VarDecl, NodeDelete>;  // in the node arena

struct Stmt {
  StmtKind kind;
  Loc loc;
  std::pmr::vector<StmtPtr> body;     // Block statements; For: [init] (in the node arena)
  std::pmr::vector<VarDeclPtr> decls;  // Decl (in the node arena)
  ExprPtr expr;                     // Expr, Return value, If/While/DoWhile/For condition
  ExprPtr step;                     // For increment
  StmtPtr then;                     // If then; loops: body
  StmtPtr otherwise;                // If else
  StmtPtr init;                     // For init (a Decl or Expr statement)

  Stmt(StmtKind k, Loc l, NodeArena* arena) : kind(k), loc(l), body(arena), decls(arena) {}
  // Everything it owns is in the arena (see NodeDelete).
  static constexpr bool kFreedWithArena = true;
};

// ---- Declarations -----------------------------------------------------------

enum class ParamDir : uint8_t { In, Out, InOut };

// A semantic as written after ':' (POSITION, TEXCOORD1, COLOR, register(...)).
// How a varying is interpolated (Cg 3.1: the qualifiers `flat`,
// `noperspective`, `centroid` and HLSL's `nointerpolation`, or the semantic
// suffixes `TEXCOORD0.FLAT`, `.NOPERSPECTIVE`, `.CENTROID`).
enum class Interpolation : uint8_t { Default, Flat, NoPerspective, Centroid };

struct SemanticSpec {
  Loc loc;
  std::string_view text;  // as written (in the node arena); canonicalised by sema
  Interpolation interpolation = Interpolation::Default;  // a suffix `.FLAT`, ...
  std::string_view suffix;  // the suffix as written, for messages; empty if none
  int64_t index = -1;       // `BUFFER[2]`: the index, read as an integer literal; -1 if none
  bool present() const { return !text.empty(); }
};

struct VarDecl {
  Loc loc;
  std::string_view name;  // in the node arena
  TypeSpec typeSpec;
  ExprList arrayDims;  // `float a[3][2]`: sizes outermost first
  SemanticSpec semantic;
  ExprPtr init;
  bool isUniform = false;
  bool isVarying = false;
  bool isConst = false;
  bool isStatic = false;
  bool isExtern = false;
  bool isPrecise = false;    // `precise`: its value is computed without contraction
  // Declared by a named uniform block (`uniform Lights { ... } lights :
  // BUFFER[1];`): the block's name, empty otherwise.
  std::string_view uniformBlock;
  Interpolation interpolation = Interpolation::Default;  // `flat`, ... as a qualifier
  ParamDir dir = ParamDir::In;
  bool dirWritten = false;   // `in`, `out` or `inout` was written
  bool isParam = false;
  bool isGlobal = false;
  bool isField = false;
  // Its declaration had a syntax error the parser recovered from (a broken
  // initializer): sema gives it the error type, so that its uses, poisoned,
  // report nothing more (as clang does).
  bool poisoned = false;

  // sema
  const Type* type = nullptr;
  bool referenced = false;
  bool written = false;
  bool isConstant = false;  // a const with a constant initializer
  bool shadowSampler = false;  // a sampler used with depth-compare lookups
  double constValue = 0;
  uint32_t id = 0;  // unique per compile, for lowering maps

  explicit VarDecl(NodeArena* arena) : arrayDims(arena) {}
  // Everything it owns is in the arena (see NodeDelete).
  static constexpr bool kFreedWithArena = true;
};

struct StructDecl {
  Loc loc;
  std::string name;  // empty for an anonymous struct
  std::vector<VarDeclPtr> fields;
  const Type* type = nullptr;  // sema
};

struct FunctionDecl {
  Loc loc;
  std::string name;
  TypeSpec returnType;
  SemanticSpec semantic;  // on the result: `float4 f(...) : POSITION`
  std::vector<VarDeclPtr> params;
  StmtPtr body;           // null for a prototype
  // Words written before the return type: a profile (`vs`, `arbvp1`,
  // `gp5tcp`) and a stage's attributes (`TRIANGLE`, `PATCH_16`) (Cg 3.1,
  // "Overloading Of Functions By Profile"; the gp4gp and gp5 profile pages).
  std::vector<std::string_view> prefixes;
  Loc prefixLoc;
  bool isInline = false;
  bool hasSyntaxErrors = false;  // its body lost statements to syntax errors

  // sema
  const Type* type = nullptr;  // return type
  FunctionDecl* definition = nullptr;  // for prototypes: the body-bearing declaration
  std::string mangled;     // unique name among overloads
  uint32_t id = 0;
};

struct TypedefDecl {
  Loc loc;
  std::string name;
  TypeSpec typeSpec;
  ExprList arrayDims;
  const Type* type = nullptr;  // sema

  explicit TypedefDecl(NodeArena* arena) : arrayDims(arena) {}
};

// A top-level declaration, in source order.
struct TopLevel {
  enum class Kind : uint8_t { Var, Function, Struct, Typedef } kind;
  VarDecl* var = nullptr;
  FunctionDecl* function = nullptr;
  StructDecl* structDecl = nullptr;
  TypedefDecl* typedefDecl = nullptr;
};

struct TranslationUnit {
  // First, so that it is destroyed last: every node below lives in it.
  NodeArena nodes;
  ExprPtr makeExpr(ExprKind k, Loc l) { return ExprPtr(nodes.make<Expr>(k, l, &nodes)); }
  StmtPtr makeStmt(StmtKind k, Loc l) { return StmtPtr(nodes.make<Stmt>(k, l, &nodes)); }
  TypeSpecPtr makeTypeSpec() { return TypeSpecPtr(nodes.make<TypeSpec>()); }
  VarDeclPtr makeVarDecl() { return VarDeclPtr(nodes.make<VarDecl>(&nodes)); }

  std::vector<VarDeclPtr> globals;
  std::vector<std::unique_ptr<FunctionDecl>> functions;
  std::vector<std::unique_ptr<StructDecl>> structs;
  std::vector<std::unique_ptr<TypedefDecl>> typedefs;
  std::vector<TopLevel> order;
  // The semantics written on emitVertex's arguments (`emitVertex(p :
  // POSITION, c)`, gp4gp), by call: one per argument up to the last that
  // has one, empty (not present()) for an argument without.
  std::unordered_map<const Expr*, std::vector<SemanticSpec>> argumentSemantics;
};

// Prints the tree as indented text, one node a line (golden tests). A checked
// tree's expression types are printed with `typeName` where it is given
// (sema's printedTypeName): the syntax layer does not know sema's types.
using TypeNamer = std::string (*)(const Type& type);
std::string printAst(const TranslationUnit& tu, const SourceManager& sm, TypeNamer typeName = nullptr);

}  // namespace cgvk
