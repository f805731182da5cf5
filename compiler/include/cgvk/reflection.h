// Reflection: what a compiled program reads and writes, and where.
//
// The runtime builds pipelines and packs uniforms from this alone, so every
// fact a caller needs about the module's interface lives here.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cgvk {

enum class Stage : uint8_t { Vertex, Fragment, Geometry, TessControl, TessEval };

// A tessellation evaluation program's patch (gp5tep's words before its
// entry): the domain the tessellator subdivides, the spacing of its
// vertices and the winding of the triangles it makes.
enum class TessDomain : uint8_t { Quads, Triangles, Isolines };
enum class TessSpacing : uint8_t { Equal, FractionalOdd, FractionalEven };
enum class TessOrder : uint8_t { Cw, Ccw };

// A geometry program's primitives (gp4gp: the words before its entry
// function): what it reads (each AttribArray holds the primitive's vertices:
// 1, 2, 4, 3 or 6) and what it emits (strips of them).
enum class InputPrimitive : uint8_t { Point, Line, LineAdj, Triangle, TriangleAdj };
enum class OutputPrimitive : uint8_t { Point, Line, Triangle };

enum class ScalarKind : uint8_t { Float, Half, Fixed, Int, UInt, Bool };

// A Cg value type: scalar, vector or matrix.
struct ValueType {
  ScalarKind scalar = ScalarKind::Float;
  uint32_t rows = 1;     // matrix rows; 1 for scalars and vectors
  uint32_t columns = 1;  // vector size, or matrix columns
  bool matrix = false;
  std::string name;      // Cg spelling: "float", "float3", "float4x4", "int2"

  uint32_t components() const { return rows * columns; }
};

// A varying input or output of the entry point.
struct Varying {
  std::string name;       // parameter path: "positionA", "IN.position", or "return"
  std::string semantic;   // canonical upper case: "POSITION", "TEXCOORD1", "COLOR0"
  ValueType type;
  int32_t location = -1;  // Vulkan location; -1 for a built-in
  std::string builtin;    // "Position", "PointSize", "FragCoord", "FrontFacing", "FragDepth", "" if none
  int32_t parameter = -1; // the entry parameter it belongs to, in declaration order; -1 for the result
  // A geometry program's per-vertex input (an AttribArray): one value for
  // each vertex of the input primitive, this many; 0 for any other varying.
  uint32_t vertices = 0;
  // Transform-feedback capture (VertexOutputMode::TransformFeedback): byte
  // offset of this output in each captured vertex record.
  uint32_t captureOffset = 0;
  // Compute batch mode (VertexOutputMode::Compute): the binding of this
  // input's uniform texel buffer (R32, R32G32 or R32G32B32A32 of its scalar
  // kind) or this output's storage buffer; each element occupies
  // computeStride bytes. A 3-vector input fetched a texel a vertex
  // (computeTexelWords 3) is R32G32B32 texels (12 bytes a vertex) where the
  // device reads such texel buffers; elsewhere it takes R32G32B32A32 (16),
  // which the module reads the same way. A 3-vector output takes 16 bytes,
  // (x, y, z, 0).
  int32_t computeBinding = -1;
  uint32_t computeStride = 0;
  // Inputs: the words of one texel of the buffer's view. The input's
  // components: a texel a vertex, as above. 4: the words of the
  // invocation's computeVertices vertices, packed, make whole R32G32B32A32
  // texels, which invocation i fetches from texel i * (its words / 4) on;
  // the buffer then holds whole invocations (its last vertices padding).
  uint32_t computeTexelWords = 0;
};

// One leaf of the uniform block (a scalar, vector, matrix, or array of those),
// named by its full path through structs and arrays: "light.eyePosition",
// "lights[1].color", "weights".
struct UniformMember {
  std::string path;
  ValueType type;
  uint32_t offset = 0;       // bytes from the start of the block
  uint32_t size = 0;         // bytes covered, including internal padding
  uint32_t arraySize = 0;    // 0 when not an array
  uint32_t arrayStride = 0;  // bytes between array elements
  uint32_t matrixStride = 0; // bytes between matrix rows (rowMajor) or columns
  bool rowMajor = true;      // each matrix row is contiguous in memory
  bool referenced = true;    // the program reads it
  int32_t parameter = -1;    // the entry parameter it belongs to; -1 for a global uniform
  // The index n of the Cg buffer holding it (`BUFFER[n]`, a named uniform
  // block: Reflection::buffers), its offset counted from that buffer's
  // start; -1 for a member of the uniform block.
  int32_t buffer = -1;
  std::vector<double> defaultValue;  // initializer of a global uniform, if any
  // The OpenGL state the source binds it to (arbvp1's `: state.matrix.mvp`),
  // empty if none: the uniform is settable by this path too.
  std::string semantic;

  // Whether `name` names this leaf: its path or its state semantic.
  bool answersTo(std::string_view name) const { return path == name || (!semantic.empty() && semantic == name); }
};

// A sampler's dimension, grammar/sampler_dims.def's rows in order.
enum class SamplerDim : uint8_t { Dim1D, Dim2D, Dim3D, Cube, Rect, Array1D, Array2D };

struct Sampler {
  std::string path;  // "decal", "IN.texture"
  SamplerDim dim = SamplerDim::Dim2D;
  int32_t parameter = -1;  // the entry parameter it belongs to; -1 for a global sampler
  bool shadow = false;
  uint32_t set = 0;
  uint32_t binding = 0;
};

// One of Cg's buffers: the uniforms bound to BUFFER[n] (`uniform Material m
// : BUFFER[0]`), or a named uniform block (`uniform Lights { ... } lights :
// BUFFER[1];`). Its own uniform block at its set and binding, in the
// register layout of NV_parameter_buffer_object: every scalar, vector and
// matrix row takes 16 bytes.
struct UniformBuffer {
  std::string name;      // the block's name ("Lights"), or its first uniform's ("material")
  uint32_t index = 0;    // n of BUFFER[n]: what cgGetParameterBufferIndex answers
  uint32_t set = 0;
  uint32_t binding = 0;
  uint32_t size = 0;     // bytes, a multiple of 16
};

struct Reflection {
  Stage stage = Stage::Vertex;
  std::string entry;
  std::vector<Varying> inputs;
  std::vector<Varying> outputs;

  // All uniform values live in one std140 uniform block.
  uint32_t uniformSet = 0;
  uint32_t uniformBinding = 0;
  uint32_t uniformBlockSize = 0;  // 0 when the program has no uniform values
  std::vector<UniformMember> uniforms;  // of the uniform block and of the buffers
  std::vector<UniformBuffer> buffers;
  // The buffer of that index (UniformMember::buffer), or null.
  const UniformBuffer* buffer(int32_t index) const {
    for (const UniformBuffer& b : buffers)
      if (int32_t(b.index) == index) return &b;
    return nullptr;
  }

  std::vector<Sampler> samplers;

  // Transform-feedback capture: bytes per captured vertex record.
  uint32_t captureStride = 0;
  // Compute batch mode: workgroup size in x, and the push-constant offset of
  // the vertex count (a uint).
  uint32_t computeLocalSize = 0;
  uint32_t computeCountOffset = 0;
  // Compute batch mode: vertices an invocation runs (invocation i runs
  // vertices i * computeVertices and on), and whether some output is stored
  // as 64-bit words (the device needs shaderInt64). Each output buffer holds
  // the vertex count rounded up to a multiple of computeVertices: the last
  // invocation stores its vertices past the count too (values of no vertex
  // of the run).
  uint32_t computeVertices = 1;
  bool computeInt64 = false;

  // Geometry programs: the primitive read and the strips emitted, the most
  // vertices one invocation emits (OutputVertices) and the instanced
  // invocations of each primitive (Invocations, gp5gp).
  InputPrimitive inputPrimitive = InputPrimitive::Triangle;
  OutputPrimitive outputPrimitive = OutputPrimitive::Triangle;
  uint32_t maxVertices = 0;
  uint32_t invocations = 1;

  // Tessellation programs: the control points of each patch read
  // (PATCH_n), the control points a control program writes (its
  // OutputVertices: PATCH_n or -po Vertices=N), and an evaluation
  // program's domain, spacing, winding and point mode.
  uint32_t patchVertices = 0;
  uint32_t outputControlPoints = 0;
  TessDomain domain = TessDomain::Triangles;
  TessSpacing spacing = TessSpacing::Equal;
  TessOrder order = TessOrder::Cw;
  bool pointMode = false;
};

const char* stageName(Stage stage);
// Cg's words for them: "TRIANGLE", "LINE_ADJ"; "TRIANGLE_OUT".
const char* primitiveName(InputPrimitive p);
const char* primitiveName(OutputPrimitive p);
// Cg's words for them: "QUADS", "TRIANGLES", "ISOLINES"; "SPACE_EQUAL",
// "SPACE_FRACTIONAL_ODD", "SPACE_FRACTIONAL_EVEN"; "ORDER_CW", "ORDER_CCW".
const char* tessWord(TessDomain d);
const char* tessWord(TessSpacing s);
const char* tessWord(TessOrder o);
// The largest PATCH_n (gp5tcp, gp5tep: 1..32; Vulkan's smallest maxTessellationPatchSize).
constexpr uint32_t kMaxPatchVertices = 32;
// The vertices of one input primitive: 1, 2, 4, 3, 6.
uint32_t primitiveVertices(InputPrimitive p);
// The output vertices a geometry program declares when neither -po
// Vertices=N nor a count of its emitVertex calls gives one (NVIDIA: "the
// maximum supported number"): Vulkan's smallest maxGeometryOutputVertices.
constexpr uint32_t kMaxGeometryVertices = 256;
// gp5gp's Invocations=N: Vulkan's smallest maxGeometryShaderInvocations.
constexpr uint32_t kMaxGeometryInvocations = 32;
const char* scalarName(ScalarKind kind);
// The value type Cg spells `name` ("float", "half3", "float4x4", "uint2":
// grammar/types.def); false for any other name (a sampler, a struct, a typo).
bool parseValueType(std::string_view name, ValueType* type);

// The Cg spelling of a type: its name, or for a type without one the
// spelling of its shape ("float3x4", "int2"), as cgc's listing prints it.
std::string typeName(const ValueType& type);

}  // namespace cgvk
