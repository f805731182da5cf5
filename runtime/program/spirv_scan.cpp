// What the runtime reads from SPIR-V modules and the rewrites it makes of
// them, over spirv_words.h's walk. See spirv_scan.h.
#include "program/spirv_scan.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "cgvk/runtime.h"
#include "cgvk/semantics.h"
#include "program/spirv_words.h"
#include "program/varyings.h"

namespace cgvk::program {
namespace {

constexpr SpirvErrors kErrors = {"the program's code is not a SPIR-V module",
                                 "the program's SPIR-V module is truncated or malformed"};

using Decorations = std::map<uint32_t, uint32_t>;  // decoration -> its first operand (0 if none)

// Everything reflectModule and addCapture need, gathered in one walk.
struct Module {
  std::map<uint32_t, std::string> names;
  std::map<std::pair<uint32_t, uint32_t>, std::string> memberNames;
  std::map<uint32_t, Decorations> decorations;
  std::map<std::pair<uint32_t, uint32_t>, Decorations> memberDecorations;
  std::map<uint32_t, std::string> semantics;  // UserSemantic
  std::map<uint32_t, std::vector<uint32_t>> types;  // id -> {opcode, operands after the result id}
  std::map<uint32_t, uint32_t> constants;  // 32-bit OpConstant values
  struct Variable {
    uint32_t id, pointee, storage;
  };
  std::vector<Variable> variables;  // global ones, in module order
  uint32_t model = ~0u, entryId = 0;
  std::string entryName;
  std::set<uint32_t> interface;
  std::map<uint32_t, uint32_t> modes;  // the entry's execution modes -> their first operand (0 if none)
};

Module gather(const std::vector<uint32_t>& w) {
  Module m;
  std::map<uint32_t, uint32_t> pointee;  // pointer type -> pointee
  bool haveEntry = false;
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const uint32_t n = in.count();
    switch (in.op()) {
      case spv::OpEntryPoint:
        if (!haveEntry && n >= 4 &&
            (in.word(1) == spv::ExecutionModelVertex || in.word(1) == spv::ExecutionModelFragment ||
             in.word(1) == spv::ExecutionModelGeometry)) {
          haveEntry = true;
          m.model = in.word(1);
          m.entryId = in.word(2);
          uint32_t first = 0;
          m.entryName = in.string(3, &first);
          for (uint32_t k = first; k < n; ++k) m.interface.insert(in.word(k));
        }
        break;
      case spv::OpExecutionMode:
        if (n >= 3) m.modes[in.word(2)] = n >= 4 ? in.word(3) : 0;  // one entry: cgvk's modules have one
        break;
      case spv::OpName:
        if (n >= 3) m.names[in.word(1)] = in.string(2);
        break;
      case spv::OpMemberName:
        if (n >= 4) m.memberNames[{in.word(1), in.word(2)}] = in.string(3);
        break;
      case spv::OpDecorate:
        if (n >= 3) m.decorations[in.word(1)][in.word(2)] = n >= 4 ? in.word(3) : 0;
        break;
      case spv::OpMemberDecorate:
        if (n >= 4) m.memberDecorations[{in.word(1), in.word(2)}][in.word(3)] = n >= 5 ? in.word(4) : 0;
        break;
      case spv::OpDecorateString:
        if (n >= 4 && in.word(2) == spv::DecorationUserSemantic) m.semantics[in.word(1)] = in.string(3);
        break;
      case spv::OpTypePointer:
        if (n == 4) pointee[in.word(1)] = in.word(3);
        break;
      case spv::OpConstant:
        if (n == 4) m.constants[in.word(2)] = in.word(3);
        break;
      case spv::OpVariable:
        if (n >= 4 && pointee.count(in.word(1))) m.variables.push_back({in.word(2), pointee[in.word(1)], in.word(3)});
        break;
      default:
        if (in.op() >= spv::OpTypeBool && in.op() <= spv::OpTypeStruct && n >= 2) {
          const std::span<const uint32_t> words = in.words();
          std::vector<uint32_t> t{uint32_t(in.op())};
          t.insert(t.end(), words.begin() + 2, words.end());
          m.types[in.word(1)] = std::move(t);
        }
    }
  });
  if (!haveEntry) throw Error("the SPIR-V module has no vertex, fragment or geometry entry point");
  return m;
}

const std::vector<uint32_t>& typeOf(const Module& m, uint32_t id) {
  auto it = m.types.find(id);
  if (it == m.types.end()) throw Error("the SPIR-V module uses type %" + std::to_string(id) + ", which it does not declare");
  return it->second;
}

std::optional<uint32_t> decoration(const Module& m, uint32_t id, uint32_t which) {
  auto it = m.decorations.find(id);
  if (it == m.decorations.end() || !it->second.count(which)) return std::nullopt;
  return it->second.at(which);
}

std::optional<uint32_t> memberDecoration(const Module& m, uint32_t id, uint32_t member, uint32_t which) {
  auto it = m.memberDecorations.find({id, member});
  if (it == m.memberDecorations.end() || !it->second.count(which)) return std::nullopt;
  return it->second.at(which);
}

// A scalar, vector or matrix type as Cg spells it, or nothing for others.
std::optional<ValueType> valueType(const Module& m, uint32_t id) {
  const std::vector<uint32_t>& t = typeOf(m, id);
  ValueType v;
  if (t[0] == spv::OpTypeFloat && t.size() == 2 && t[1] == 32) v.scalar = ScalarKind::Float;
  else if (t[0] == spv::OpTypeInt && t.size() == 3 && t[1] == 32) v.scalar = t[2] ? ScalarKind::Int : ScalarKind::UInt;
  else if (t[0] == spv::OpTypeBool) v.scalar = ScalarKind::Bool;
  else if (t[0] == spv::OpTypeVector && t.size() == 3) {
    std::optional<ValueType> e = valueType(m, t[1]);
    if (!e || e->columns != 1 || e->matrix) return std::nullopt;
    v = *e;
    v.columns = t[2];
  } else if (t[0] == spv::OpTypeMatrix && t.size() == 3) {
    std::optional<ValueType> column = valueType(m, t[1]);
    if (!column || column->matrix) return std::nullopt;
    v = *column;  // each SPIR-V column is one Cg row
    v.rows = t[2];
    v.matrix = true;
  } else {
    return std::nullopt;
  }
  v.name.clear();  // typeName spells the whole shape only without a name
  v.name = typeName(v);
  return v;
}

std::string memberName(const Module& m, uint32_t structId, uint32_t k) {
  auto it = m.memberNames.find({structId, k});
  return it != m.memberNames.end() && !it->second.empty() ? it->second : "_m" + std::to_string(k);
}

// Bytes one element of a leaf covers.
uint32_t leafBytes(const UniformMember& u) {
  const ValueType& t = u.type;
  if (!t.matrix) return 4 * t.columns;
  return u.rowMajor ? (t.rows - 1) * u.matrixStride + 4 * t.columns : (t.columns - 1) * u.matrixStride + 4 * t.rows;
}

// Appends the leaves of a value of type `typeId` at `offset` named `path`;
// `layout` is the struct member that holds it (for its matrix decorations).
void addLeaves(const Module& m, uint32_t typeId, const std::string& path, uint32_t offset,
               std::pair<uint32_t, uint32_t> layout, std::vector<UniformMember>& out) {
  const std::vector<uint32_t>& t = typeOf(m, typeId);
  if (t[0] == spv::OpTypeStruct) {
    for (uint32_t k = 0; k + 1 < t.size(); ++k) {
      std::optional<uint32_t> at = memberDecoration(m, typeId, k, spv::DecorationOffset);
      if (!at) throw Error("uniform '" + path + "': struct member " + std::to_string(k) + " has no Offset");
      addLeaves(m, t[k + 1], (path.empty() ? "" : path + ".") + memberName(m, typeId, k), offset + *at, {typeId, k},
                out);
    }
    return;
  }
  UniformMember u;
  u.path = path;
  u.offset = offset;
  uint32_t elementType = typeId;
  if (t[0] == spv::OpTypeArray) {
    if (!m.constants.count(t[2])) throw Error("uniform '" + path + "' is an array whose length is not a constant");
    std::optional<uint32_t> stride = decoration(m, typeId, spv::DecorationArrayStride);
    if (!stride) throw Error("uniform '" + path + "' is an array without ArrayStride");
    uint32_t length = m.constants.at(t[2]);
    if (typeOf(m, t[1])[0] == spv::OpTypeStruct) {
      for (uint32_t i = 0; i < length; ++i)
        addLeaves(m, t[1], path + "[" + std::to_string(i) + "]", offset + i * *stride, layout, out);
      return;
    }
    u.arraySize = length;
    u.arrayStride = *stride;
    elementType = t[1];
  }
  std::optional<ValueType> v = valueType(m, elementType);
  if (!v) throw Error("uniform '" + path + "' has a type cgvk cannot set (not a number, vector or matrix)");
  u.type = *v;
  if (u.type.matrix) {
    std::optional<uint32_t> stride = memberDecoration(m, layout.first, layout.second, spv::DecorationMatrixStride);
    if (!stride) throw Error("uniform '" + path + "' is a matrix without MatrixStride");
    u.matrixStride = *stride;
    // SPIR-V RowMajor keeps each SPIR-V row, that is each Cg column, together.
    u.rowMajor = !memberDecoration(m, layout.first, layout.second, spv::DecorationRowMajor);
  }
  u.size = u.arraySize ? (u.arraySize - 1) * u.arrayStride + leafBytes(u) : leafBytes(u);
  out.push_back(std::move(u));
}

// The SPIR-V built-ins that are Cg varyings cgvk-run reads or sets, by
// their names in the reflection (SPIR-V 1.6, 3.21); ClipDistance,
// VertexIndex and the others are not.
struct BuiltinName {
  spv::BuiltIn builtin;
  const char* name;
};
constexpr BuiltinName kBuiltinNames[] = {
    {spv::BuiltInPosition, "Position"},       {spv::BuiltInPointSize, "PointSize"},
    {spv::BuiltInFragCoord, "FragCoord"},     {spv::BuiltInFrontFacing, "FrontFacing"},
    {spv::BuiltInFragDepth, "FragDepth"},
};

const char* builtinName(uint32_t b) {
  for (const BuiltinName& n : kBuiltinNames)
    if (b == uint32_t(n.builtin)) return n.name;
  return nullptr;
}

Varying varyingOf(const Module& m, uint32_t typeId, const std::string& name, const std::string& what) {
  std::optional<ValueType> v = valueType(m, typeId);
  if (!v || v->matrix) throw Error(what + " '" + name + "' is not a scalar or vector; cgvk-run --spirv cannot bind it");
  Varying out;
  out.name = name;
  out.type = *v;
  return out;
}

// The entry point's varyings of one storage class, in module order.
std::vector<Varying> varyings(const Module& m, uint32_t storage, Stage stage) {
  std::vector<Varying> list;
  const std::string what = storage == spv::StorageClassInput ? "input" : "output";
  const SemanticUse use = semanticUse(stage, storage == spv::StorageClassOutput);
  for (const Module::Variable& var : m.variables) {
    if (var.storage != storage || !m.interface.count(var.id)) continue;
    auto named = m.names.find(var.id);
    std::string name = named != m.names.end() && !named->second.empty() ? named->second : "_" + std::to_string(var.id);
    const std::vector<uint32_t>& t = typeOf(m, var.pointee);
    if (t[0] == spv::OpTypeStruct) {  // gl_PerVertex: its built-in members
      for (uint32_t k = 0; k + 1 < t.size(); ++k) {
        std::optional<uint32_t> b = memberDecoration(m, var.pointee, k, spv::DecorationBuiltIn);
        if (!b || !builtinName(*b)) continue;
        Varying v = varyingOf(m, t[k + 1], memberName(m, var.pointee, k), what);
        v.builtin = builtinName(*b);
        v.semantic = builtinSemantic(v.builtin, use);
        list.push_back(std::move(v));
      }
      continue;
    }
    std::optional<uint32_t> b = decoration(m, var.id, spv::DecorationBuiltIn);
    if (b && !builtinName(*b)) continue;  // VertexIndex and the like
    // A geometry program's per-vertex input: an array of the primitive's vertices.
    uint32_t valueTypeId = var.pointee, vertices = 0;
    if (use == SemanticUse::GeometryIn && t[0] == spv::OpTypeArray && t.size() == 3 && m.constants.count(t[2])) {
      valueTypeId = t[1];
      vertices = m.constants.at(t[2]);
    }
    Varying v = varyingOf(m, valueTypeId, name, what);
    v.vertices = vertices;
    if (b) {
      v.builtin = builtinName(*b);
      v.semantic = builtinSemantic(v.builtin, use);
    } else {
      std::optional<uint32_t> location = decoration(m, var.id, spv::DecorationLocation);
      if (!location) throw Error(what + " '" + name + "' has neither a Location nor a BuiltIn decoration");
      v.location = int32_t(*location);
      if (use == SemanticUse::FragmentOut) v.semantic = semanticAtLocation(v.location, use);
    }
    if (m.semantics.count(var.id)) v.semantic = canonicalSemantic(m.semantics.at(var.id));
    list.push_back(std::move(v));
  }
  return list;
}

}  // namespace

ModuleFacts scanModule(const std::vector<uint32_t>& words) {
  ModuleFacts facts;
  uint32_t entryId = 0;
  bool haveEntry = false;
  std::vector<uint32_t> xfbIds;
  std::map<uint32_t, int32_t> locationOf;
  std::vector<uint32_t> inputs;
  forEachInstruction(words, kErrors, [&](const Instruction& in) {
    const spv::Op opcode = in.op();
    const uint32_t count = in.count();
    if (opcode == spv::OpDecorate && count >= 4 && in.word(2) == spv::DecorationLocation) {
      locationOf[in.word(1)] = static_cast<int32_t>(in.word(3));
    } else if (opcode == spv::OpVariable && count >= 4 && in.word(3) == spv::StorageClassInput) {
      inputs.push_back(in.word(2));
    } else if (opcode == spv::OpEntryPoint && count >= 4 && !haveEntry && in.word(1) == spv::ExecutionModelVertex) {
      entryId = in.word(2);
      facts.vertexEntry = in.string(3);
      haveEntry = true;
    } else if (opcode == spv::OpExecutionMode && count >= 3 && in.word(2) == spv::ExecutionModeXfb) {
      xfbIds.push_back(in.word(1));
    }
  });
  if (!haveEntry) throw Error("the program's SPIR-V module has no vertex entry point");
  for (uint32_t id : xfbIds) facts.transformFeedback = facts.transformFeedback || id == entryId;
  for (uint32_t id : inputs)
    if (auto l = locationOf.find(id); l != locationOf.end()) facts.inputLocations.insert(l->second);
  return facts;
}

// A Geometry entry's primitives, OutputVertices and Invocations.
void readGeometryModes(const Module& m, Reflection& r) {
  auto has = [&](spv::ExecutionMode mode) { return m.modes.count(uint32_t(mode)) > 0; };
  if (has(spv::ExecutionModeInputPoints)) r.inputPrimitive = InputPrimitive::Point;
  else if (has(spv::ExecutionModeInputLines)) r.inputPrimitive = InputPrimitive::Line;
  else if (has(spv::ExecutionModeInputLinesAdjacency)) r.inputPrimitive = InputPrimitive::LineAdj;
  else if (has(spv::ExecutionModeTriangles)) r.inputPrimitive = InputPrimitive::Triangle;
  else if (has(spv::ExecutionModeInputTrianglesAdjacency)) r.inputPrimitive = InputPrimitive::TriangleAdj;
  else throw Error("the geometry entry point declares no input primitive (InputPoints .. InputTrianglesAdjacency)");
  if (has(spv::ExecutionModeOutputPoints)) r.outputPrimitive = OutputPrimitive::Point;
  else if (has(spv::ExecutionModeOutputLineStrip)) r.outputPrimitive = OutputPrimitive::Line;
  else if (has(spv::ExecutionModeOutputTriangleStrip)) r.outputPrimitive = OutputPrimitive::Triangle;
  else throw Error("the geometry entry point declares no output primitive (OutputPoints, OutputLineStrip, "
                   "OutputTriangleStrip)");
  if (!has(spv::ExecutionModeOutputVertices)) throw Error("the geometry entry point declares no OutputVertices");
  r.maxVertices = m.modes.at(uint32_t(spv::ExecutionModeOutputVertices));
  r.invocations = has(spv::ExecutionModeInvocations) ? m.modes.at(uint32_t(spv::ExecutionModeInvocations)) : 1;
}

Reflection reflectModule(const std::vector<uint32_t>& words) {
  Module m = gather(words);
  Reflection r;
  r.stage = m.model == spv::ExecutionModelVertex     ? Stage::Vertex
            : m.model == spv::ExecutionModelGeometry ? Stage::Geometry
                                                     : Stage::Fragment;
  if (r.stage == Stage::Geometry) readGeometryModes(m, r);
  r.entry = m.entryName;
  r.inputs = varyings(m, spv::StorageClassInput, r.stage);
  r.outputs = varyings(m, spv::StorageClassOutput, r.stage);
  bool haveBlock = false;
  for (const Module::Variable& var : m.variables) {
    auto named = m.names.find(var.id);
    std::string name = named != m.names.end() ? named->second : "";
    if (var.storage == spv::StorageClassPushConstant)
      throw Error("the module has a push-constant block; cgvk-run --spirv supports one uniform block");
    if (var.storage == spv::StorageClassUniformConstant) {
      const std::vector<uint32_t>& t = typeOf(m, var.pointee);
      if (t[0] != spv::OpTypeSampledImage) continue;
      const std::vector<uint32_t>& image = typeOf(m, t[1]);
      static constexpr SamplerDim kDims[] = {SamplerDim::Dim1D, SamplerDim::Dim2D, SamplerDim::Dim3D, SamplerDim::Cube,
                                             SamplerDim::Rect};
      if (image[0] != spv::OpTypeImage || image.size() < 5 || image[2] > 4 ||
          (image[4] && image[2] != spv::Dim1D && image[2] != spv::Dim2D))
        throw Error("sampler '" + name + "' has an image type cgvk cannot bind");
      Sampler s;
      s.path = name;
      s.dim = image[4] ? (image[2] == spv::Dim1D ? SamplerDim::Array1D : SamplerDim::Array2D) : kDims[image[2]];
      s.shadow = image[3] == 1;
      s.set = decoration(m, var.id, spv::DecorationDescriptorSet).value_or(0);
      s.binding = decoration(m, var.id, spv::DecorationBinding).value_or(0);
      r.samplers.push_back(std::move(s));
      continue;
    }
    if (var.storage != spv::StorageClassUniform) continue;
    if (!decoration(m, var.pointee, spv::DecorationBlock))
      throw Error("uniform '" + name + "' is a storage buffer; cgvk-run --spirv supports one uniform block");
    if (haveBlock) throw Error("the module has more than one uniform block; cgvk-run --spirv supports one");
    haveBlock = true;
    r.uniformSet = decoration(m, var.id, spv::DecorationDescriptorSet).value_or(0);
    r.uniformBinding = decoration(m, var.id, spv::DecorationBinding).value_or(0);
    addLeaves(m, var.pointee, "", 0, {0, 0}, r.uniforms);
    for (const Sampler& smp : r.samplers)
      if (smp.set == r.uniformSet && smp.binding == r.uniformBinding)
        throw Error("sampler '" + smp.path + "' and the uniform block share set " + std::to_string(smp.set) +
                    " binding " + std::to_string(smp.binding));
    uint32_t end = 0;
    for (const UniformMember& u : r.uniforms) end = std::max(end, u.offset + u.size);
    r.uniformBlockSize = (end + 15) / 16 * 16;
  }
  return r;
}

std::vector<uint32_t> withoutUserSemantics(const std::vector<uint32_t>& w) {
  bool otherStrings = false;  // decoration strings besides UserSemantic
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (op == spv::OpDecorateString && n >= 3 && in.word(2) != spv::DecorationUserSemantic) otherStrings = true;
    if (op == spv::OpMemberDecorateString && n >= 4 && in.word(3) != spv::DecorationUserSemantic) otherStrings = true;
  });
  std::vector<uint32_t> out(w.begin(), w.begin() + kSpirvHeaderWords);
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (op == spv::OpDecorateString && n >= 3 && in.word(2) == spv::DecorationUserSemantic) return;
    if (op == spv::OpMemberDecorateString && n >= 4 && in.word(3) == spv::DecorationUserSemantic) return;
    if (op == spv::OpExtension && !otherStrings) {
      std::string name = in.string(1);
      if (name == "SPV_GOOGLE_hlsl_functionality1" || name == "SPV_GOOGLE_decorate_string") return;
    }
    appendInstruction(out, in);
  });
  return out;
}

std::vector<uint32_t> relocateVaryings(const std::vector<uint32_t>& words, const std::map<int32_t, int32_t>& inputs,
                                       const std::map<int32_t, int32_t>& outputs) {
  Module m = gather(words);
  std::map<uint32_t, const std::map<int32_t, int32_t>*> movesOf;  // variable -> its storage class's moves
  for (const Module::Variable& var : m.variables)
    if (m.interface.count(var.id) && (var.storage == spv::StorageClassInput || var.storage == spv::StorageClassOutput))
      movesOf[var.id] = var.storage == spv::StorageClassInput ? &inputs : &outputs;
  std::vector<uint32_t> out = words;
  forEachInstruction(words, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (op != spv::OpDecorate || n != 4 || in.word(2) != spv::DecorationLocation || !movesOf.count(in.word(1)))
      return;
    const std::map<int32_t, int32_t>& moves = *movesOf.at(in.word(1));
    auto it = moves.find(int32_t(in.word(3)));
    if (it != moves.end()) out[in.offset() + 3] = uint32_t(it->second);
  });
  return out;
}

std::vector<uint32_t> addCapture(const std::vector<uint32_t>& words, Reflection& reflection) {
  const std::vector<uint32_t> w = withoutUserSemantics(words);
  Module m = gather(w);
  // A geometry module's too: transform feedback captures the last stage
  // before rasterization, each vertex it emits.
  if (m.model != spv::ExecutionModelVertex && m.model != spv::ExecutionModelGeometry)
    throw Error("only a vertex or geometry module's outputs can be captured");
  // Where each output lives: a variable by location or built-in, or a
  // built-in member of the gl_PerVertex block.
  std::map<int32_t, uint32_t> byLocation;
  std::map<std::string, std::pair<uint32_t, int64_t>> byBuiltin;  // -> variable, member (-1: the variable)
  for (const Module::Variable& var : m.variables) {
    if (var.storage != spv::StorageClassOutput || !m.interface.count(var.id)) continue;
    const std::vector<uint32_t>& t = typeOf(m, var.pointee);
    if (t[0] == spv::OpTypeStruct) {
      for (uint32_t k = 0; k + 1 < t.size(); ++k)
        if (auto b = memberDecoration(m, var.pointee, k, spv::DecorationBuiltIn); b && builtinName(*b))
          byBuiltin[builtinName(*b)] = {var.id, k};
    } else if (auto b = decoration(m, var.id, spv::DecorationBuiltIn); b && builtinName(*b)) {
      byBuiltin[builtinName(*b)] = {var.id, -1};
    } else if (auto loc = decoration(m, var.id, spv::DecorationLocation)) {
      byLocation[int32_t(*loc)] = var.id;
    }
  }
  // The new decorations, packed in reflection order.
  std::vector<uint32_t> added;
  auto decorate = [&](uint32_t id, uint32_t which, uint32_t value) {
    added.insert(added.end(), {instructionWord(spv::OpDecorate, 4), id, which, value});
  };
  std::set<uint32_t> buffered;  // variables given XfbBuffer and XfbStride
  std::vector<std::pair<uint32_t, int64_t>> placed;
  uint32_t offset = 0;
  for (Varying& out : reflection.outputs) {
    std::pair<uint32_t, int64_t> where;
    if (!out.builtin.empty() && byBuiltin.count(out.builtin)) where = byBuiltin.at(out.builtin);
    else if (out.builtin.empty() && byLocation.count(out.location)) where = {byLocation.at(out.location), -1};
    else throw Error("output " + describeVarying(out) + " is not among the module's outputs");
    out.captureOffset = offset;
    placed.push_back(where);
    if (where.second < 0) {
      decorate(where.first, spv::DecorationOffset, offset);
    } else {  // a member of the gl_PerVertex block: OpMemberDecorate %struct k Offset
      uint32_t block = 0;
      for (const Module::Variable& var : m.variables)
        if (var.id == where.first) block = var.pointee;
      added.insert(added.end(), {instructionWord(spv::OpMemberDecorate, 5), block, uint32_t(where.second),
                                 spv::DecorationOffset, offset});
    }
    offset += 4 * out.type.components();
  }
  reflection.captureStride = offset;
  for (const auto& [id, member] : placed) {
    if (!buffered.insert(id).second) continue;
    decorate(id, spv::DecorationXfbBuffer, 0);
    decorate(id, spv::DecorationXfbStride, offset);
  }

  bool haveCapability = false;
  std::vector<uint32_t> out(w.begin(), w.begin() + kSpirvHeaderWords);
  bool modeDone = false, decorationsDone = false;
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    const bool preamble = op == spv::OpCapability || op == spv::OpExtension || op == spv::OpExtInstImport ||
                          op == spv::OpMemoryModel || op == spv::OpEntryPoint || op == spv::OpExecutionMode ||
                          op == spv::OpExecutionModeId;
    const bool debugOrAnnotation =
        op == spv::OpSourceContinued || op == spv::OpSource || op == spv::OpSourceExtension || op == spv::OpName ||
        op == spv::OpMemberName || op == spv::OpString || op == spv::OpModuleProcessed ||
        (op >= spv::OpDecorate && op <= spv::OpGroupMemberDecorate) || op == spv::OpDecorateId ||
        op == spv::OpDecorateString || op == spv::OpMemberDecorateString;
    if (!modeDone && !preamble) {  // the entry point's execution modes end here
      if (!haveCapability)
        out.insert(out.begin() + kSpirvHeaderWords,
                   {instructionWord(spv::OpCapability, 2), spv::CapabilityTransformFeedback});
      out.insert(out.end(), {instructionWord(spv::OpExecutionMode, 3), m.entryId, spv::ExecutionModeXfb});
      modeDone = true;
    }
    if (!decorationsDone && !preamble && !debugOrAnnotation) {  // the first type or constant
      out.insert(out.end(), added.begin(), added.end());
      decorationsDone = true;
    }
    if (op == spv::OpCapability && in.word(1) == spv::CapabilityTransformFeedback) haveCapability = true;
    if (op == spv::OpExecutionMode && in.word(1) == m.entryId && in.word(2) == spv::ExecutionModeXfb) return;
    if (op == spv::OpDecorate && n >= 3 &&
        (in.word(2) == spv::DecorationXfbBuffer || in.word(2) == spv::DecorationXfbStride ||
         in.word(2) == spv::DecorationOffset) &&
        buffered.count(in.word(1)))
      return;  // replaced by ours
    appendInstruction(out, in);
  });
  return out;
}

}  // namespace cgvk::program
