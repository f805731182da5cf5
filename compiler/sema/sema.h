// Semantic analysis: names, types, conversions, overloads and Cg's rules,
// written into the AST (Expr::type, Expr::var, implicit Convert nodes...),
// and the entry point's interface (varyings by semantic, the uniform block).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "cgvk/reflection.h"
#include "diag/diag.h"
#include "sema/types.h"
#include "syntax/ast.h"

namespace cgvk {

// A varying of the entry point: a parameter, a member of a connector struct,
// or the result, with its semantic resolved for the stage and direction.
struct InterfaceVar {
  std::string path;            // "oPosition", "IN.position", "return", "return.color"
  const Type* type = nullptr;  // scalar or vector (or a matrix input spanning locations)
  std::string semantic;        // canonical: "POSITION", "TEXCOORD1"
  int32_t location = -1;
  std::string builtin;         // "Position", "FragCoord"... or ""
  bool implicitSemantic = false;  // written without one: given the next free TEXCOORDn
  Interpolation interpolation = Interpolation::Default;  // flat, noperspective, centroid
  int param = -1;              // entry parameter index; -1 for the result (and emitVertex's)
  std::vector<int> fieldPath;  // fields from the parameter (or result) down to this leaf
  uint32_t vertices = 0;       // a geometry program's AttribArray input: one value a vertex, this many
  Loc loc;
};

// One member of the uniform block: a global uniform, a uniform entry
// parameter, or a `uniform` member of a varying connector struct
// (`struct orig { float2 tex_coord : TEXCOORD1; uniform float2 video_size; }`).
struct UniformRoot {
  VarDecl* var = nullptr;      // the global or parameter
  int param = -1;              // entry parameter index, or -1 for a global
  std::vector<int> fieldPath;  // for a uniform member: fields from the parameter down to it
  const Type* type = nullptr;  // var's type, or the member's
  std::string name;            // var's name, or the member's path ("ORIG.video_size")
  uint32_t member = 0;         // index in its block
  uint32_t offset = 0;
  int buffer = -1;             // index in EntryInterface::buffers; -1: the uniform block
};

// One of Cg's buffers: the uniforms bound to BUFFER[n], or a named uniform
// block. Its own uniform block in SPIR-V, in the register layout
// (sema/layout.h).
struct BufferBlock {
  std::string name;            // the block's name, or the first uniform's
  uint32_t index = 0;          // n of BUFFER[n]
  uint32_t binding = 0;
  uint32_t size = 0;           // bytes, a multiple of 16
  uint32_t members = 0;
  std::string_view blockName;  // the named block's, empty for BUFFER[n] uniforms
  Loc loc;
};

struct SamplerBinding {
  std::string path;            // "decal", "IN.texture"
  VarDecl* var = nullptr;      // the sampler variable, or the struct holding it (global or parameter)
  int param = -1;
  std::vector<int> fieldPath;  // for samplers inside structs: fields from var down to the sampler
  const Type* type = nullptr;
  uint32_t binding = 0;
};

struct EntryInterface {
  FunctionDecl* entry = nullptr;
  Stage stage = Stage::Vertex;
  std::vector<InterfaceVar> inputs;
  std::vector<InterfaceVar> outputs;
  std::vector<UniformRoot> uniforms;
  uint32_t blockSize = 0;
  std::vector<BufferBlock> buffers;  // by index n
  std::vector<SamplerBinding> samplers;
  std::vector<UniformMember> uniformLeaves;  // for reflection
  std::vector<VarDecl*> staticGlobals;        // static globals, in declaration order

  // Geometry programs: the primitives, the output vertices and instances
  // (OutputVertices, Invocations), and for each emitVertex call the entry
  // reaches, the output (an index in `outputs`) each argument writes.
  InputPrimitive inputPrimitive = InputPrimitive::Triangle;
  OutputPrimitive outputPrimitive = OutputPrimitive::Triangle;
  uint32_t maxVertices = 0;
  uint32_t invocations = 1;
  std::unordered_map<const Expr*, std::vector<int>> emitOutputs;

  // Tessellation programs: the control points read (PATCH_n) and, of a
  // control program, written; an evaluation program's patch words.
  uint32_t patchVertices = 0;
  uint32_t outputControlPoints = 0;
  TessDomain domain = TessDomain::Triangles;
  TessSpacing spacing = TessSpacing::Equal;
  TessOrder order = TessOrder::Cw;
  bool pointMode = false;
};

struct SemaOptions {
  std::string entry = "main";
  Stage stage = Stage::Vertex;
  bool checkEntry = true;  // false: check the whole file (cgc -noentry)
  // Geometry programs: CompileOptions' geometry fields.
  uint32_t geometryVertices = 0;
  uint32_t geometryInvocations = 1;
  std::optional<InputPrimitive> geometryInput;
  std::optional<OutputPrimitive> geometryOutput;
  // Tessellation programs: CompileOptions' tessellation fields.
  uint32_t tessVertices = 0;
  std::vector<std::string> tessellationWords;
};

// Checks the program; returns the entry interface, or null after errors.
std::unique_ptr<EntryInterface> check(TranslationUnit& tu, TypeTable& types, const SemaOptions& options,
                                      DiagList& diags);

}  // namespace cgvk
