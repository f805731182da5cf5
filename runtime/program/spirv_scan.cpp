// A walk over SPIR-V instructions (SPIR-V 1.6 spec, section 2.3, "Physical
// Layout of a SPIR-V Module and Instruction"); opcodes and enumerants from
// section 3. See spirv_scan.h.
#include "program/spirv_scan.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "cgvk/runtime.h"
#include "cgvk/semantics.h"
#include "program/varyings.h"

namespace cgvk::program {
namespace {

constexpr uint32_t kMagic = 0x07230203;
constexpr uint32_t kHeaderWords = 5;

enum : uint32_t {
  kOpSourceContinued = 2, kOpSource = 3, kOpSourceExtension = 4, kOpName = 5, kOpMemberName = 6, kOpString = 7,
  kOpExtension = 10, kOpExtInstImport = 11, kOpMemoryModel = 14, kOpEntryPoint = 15, kOpExecutionMode = 16,
  kOpCapability = 17, kOpTypeBool = 20, kOpTypeInt = 21, kOpTypeFloat = 22, kOpTypeVector = 23, kOpTypeMatrix = 24,
  kOpTypeImage = 25, kOpTypeSampledImage = 27, kOpTypeArray = 28, kOpTypeStruct = 30, kOpTypePointer = 32,
  kOpConstant = 43, kOpVariable = 59, kOpDecorate = 71, kOpMemberDecorate = 72, kOpDecorationGroup = 73,
  kOpGroupDecorate = 74, kOpGroupMemberDecorate = 75, kOpModuleProcessed = 330, kOpDecorateId = 332,
  kOpExecutionModeId = 331, kOpDecorateString = 5632, kOpMemberDecorateString = 5633,
};
enum : uint32_t {
  kDecorationBlock = 2, kDecorationRowMajor = 4, kDecorationArrayStride = 6, kDecorationMatrixStride = 7,
  kDecorationBuiltIn = 11, kDecorationLocation = 30, kDecorationBinding = 33, kDecorationDescriptorSet = 34,
  kDecorationOffset = 35, kDecorationXfbBuffer = 36, kDecorationXfbStride = 37, kDecorationUserSemantic = 5635,
};
enum : uint32_t { kStorageUniformConstant = 0, kStorageInput = 1, kStorageUniform = 2, kStorageOutput = 3,
                  kStoragePushConstant = 9 };
enum : uint32_t { kModelVertex = 0, kModelFragment = 4 };
constexpr uint32_t kExecutionModeXfb = 11;
constexpr uint32_t kCapabilityTransformFeedback = 53;

// A literal string: UTF-8 bytes, NUL-terminated, packed little-endian into
// words from `first` up to `end`.
std::string literalString(const std::vector<uint32_t>& words, size_t first, size_t end) {
  std::string out;
  for (size_t i = first; i < end; ++i) {
    for (int b = 0; b < 4; ++b) {
      char c = static_cast<char>((words[i] >> (8 * b)) & 0xff);
      if (c == '\0') return out;
      out.push_back(c);
    }
  }
  return out;
}

// Calls visit(offset, opcode, wordCount) for each instruction.
template <typename Visit>
void forEach(const std::vector<uint32_t>& w, Visit visit) {
  if (w.size() < kHeaderWords || w[0] != kMagic) throw Error("the program's code is not a SPIR-V module");
  for (size_t at = kHeaderWords; at < w.size();) {
    uint32_t count = w[at] >> 16;
    if (count == 0 || at + count > w.size()) throw Error("the program's SPIR-V module is truncated or malformed");
    visit(at, w[at] & 0xffffu, count);
    at += count;
  }
}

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
};

Module gather(const std::vector<uint32_t>& w) {
  Module m;
  std::map<uint32_t, uint32_t> pointee;  // pointer type -> pointee
  bool haveEntry = false;
  forEach(w, [&](size_t at, uint32_t op, uint32_t n) {
    switch (op) {
      case kOpEntryPoint:
        if (!haveEntry && n >= 4 && (w[at + 1] == kModelVertex || w[at + 1] == kModelFragment)) {
          haveEntry = true;
          m.model = w[at + 1];
          m.entryId = w[at + 2];
          m.entryName = literalString(w, at + 3, at + n);
          size_t first = at + 3 + (m.entryName.size() + 4) / 4;
          for (size_t i = first; i < at + n; ++i) m.interface.insert(w[i]);
        }
        break;
      case kOpName:
        if (n >= 3) m.names[w[at + 1]] = literalString(w, at + 2, at + n);
        break;
      case kOpMemberName:
        if (n >= 4) m.memberNames[{w[at + 1], w[at + 2]}] = literalString(w, at + 3, at + n);
        break;
      case kOpDecorate:
        if (n >= 3) m.decorations[w[at + 1]][w[at + 2]] = n >= 4 ? w[at + 3] : 0;
        break;
      case kOpMemberDecorate:
        if (n >= 4) m.memberDecorations[{w[at + 1], w[at + 2]}][w[at + 3]] = n >= 5 ? w[at + 4] : 0;
        break;
      case kOpDecorateString:
        if (n >= 4 && w[at + 2] == kDecorationUserSemantic) m.semantics[w[at + 1]] = literalString(w, at + 3, at + n);
        break;
      case kOpTypePointer:
        if (n == 4) pointee[w[at + 1]] = w[at + 3];
        break;
      case kOpConstant:
        if (n == 4) m.constants[w[at + 2]] = w[at + 3];
        break;
      case kOpVariable:
        if (n >= 4 && pointee.count(w[at + 1])) m.variables.push_back({w[at + 2], pointee[w[at + 1]], w[at + 3]});
        break;
      default:
        if (op >= kOpTypeBool && op <= kOpTypeStruct && n >= 2) {
          std::vector<uint32_t> t{op};
          t.insert(t.end(), w.begin() + long(at) + 2, w.begin() + long(at + n));
          m.types[w[at + 1]] = std::move(t);
        }
    }
  });
  if (!haveEntry) throw Error("the SPIR-V module has no vertex or fragment entry point");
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
  if (t[0] == kOpTypeFloat && t.size() == 2 && t[1] == 32) v.scalar = ScalarKind::Float;
  else if (t[0] == kOpTypeInt && t.size() == 3 && t[1] == 32) v.scalar = t[2] ? ScalarKind::Int : ScalarKind::UInt;
  else if (t[0] == kOpTypeBool) v.scalar = ScalarKind::Bool;
  else if (t[0] == kOpTypeVector && t.size() == 3) {
    std::optional<ValueType> e = valueType(m, t[1]);
    if (!e || e->columns != 1 || e->matrix) return std::nullopt;
    v = *e;
    v.columns = t[2];
  } else if (t[0] == kOpTypeMatrix && t.size() == 3) {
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
  if (t[0] == kOpTypeStruct) {
    for (uint32_t k = 0; k + 1 < t.size(); ++k) {
      std::optional<uint32_t> at = memberDecoration(m, typeId, k, kDecorationOffset);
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
  if (t[0] == kOpTypeArray) {
    if (!m.constants.count(t[2])) throw Error("uniform '" + path + "' is an array whose length is not a constant");
    std::optional<uint32_t> stride = decoration(m, typeId, kDecorationArrayStride);
    if (!stride) throw Error("uniform '" + path + "' is an array without ArrayStride");
    uint32_t length = m.constants.at(t[2]);
    if (typeOf(m, t[1])[0] == kOpTypeStruct) {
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
    std::optional<uint32_t> stride = memberDecoration(m, layout.first, layout.second, kDecorationMatrixStride);
    if (!stride) throw Error("uniform '" + path + "' is a matrix without MatrixStride");
    u.matrixStride = *stride;
    // SPIR-V RowMajor keeps each SPIR-V row, that is each Cg column, together.
    u.rowMajor = !memberDecoration(m, layout.first, layout.second, kDecorationRowMajor);
  }
  u.size = u.arraySize ? (u.arraySize - 1) * u.arrayStride + leafBytes(u) : leafBytes(u);
  out.push_back(std::move(u));
}

const char* builtinName(uint32_t b) {
  switch (b) {
    case 0: return "Position";
    case 1: return "PointSize";
    case 15: return "FragCoord";
    case 17: return "FrontFacing";
    case 22: return "FragDepth";
    default: return nullptr;  // ClipDistance, VertexIndex, ...: not Cg varyings cgvk-run reads or sets
  }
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
  const std::string what = storage == kStorageInput ? "input" : "output";
  const SemanticUse use = semanticUse(stage, storage == kStorageOutput);
  for (const Module::Variable& var : m.variables) {
    if (var.storage != storage || !m.interface.count(var.id)) continue;
    auto named = m.names.find(var.id);
    std::string name = named != m.names.end() && !named->second.empty() ? named->second : "_" + std::to_string(var.id);
    const std::vector<uint32_t>& t = typeOf(m, var.pointee);
    if (t[0] == kOpTypeStruct) {  // gl_PerVertex: its built-in members
      for (uint32_t k = 0; k + 1 < t.size(); ++k) {
        std::optional<uint32_t> b = memberDecoration(m, var.pointee, k, kDecorationBuiltIn);
        if (!b || !builtinName(*b)) continue;
        Varying v = varyingOf(m, t[k + 1], memberName(m, var.pointee, k), what);
        v.builtin = builtinName(*b);
        v.semantic = builtinSemantic(v.builtin, use);
        list.push_back(std::move(v));
      }
      continue;
    }
    std::optional<uint32_t> b = decoration(m, var.id, kDecorationBuiltIn);
    if (b && !builtinName(*b)) continue;  // VertexIndex and the like
    Varying v = varyingOf(m, var.pointee, name, what);
    if (b) {
      v.builtin = builtinName(*b);
      v.semantic = builtinSemantic(v.builtin, use);
    } else {
      std::optional<uint32_t> location = decoration(m, var.id, kDecorationLocation);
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
  forEach(words, [&](size_t at, uint32_t opcode, uint32_t count) {
    if (opcode == kOpDecorate && count >= 4 && words[at + 2] == kDecorationLocation) {
      locationOf[words[at + 1]] = static_cast<int32_t>(words[at + 3]);
    } else if (opcode == kOpVariable && count >= 4 && words[at + 3] == kStorageInput) {
      inputs.push_back(words[at + 2]);
    } else if (opcode == kOpEntryPoint && count >= 4 && !haveEntry && words[at + 1] == kModelVertex) {
      entryId = words[at + 2];
      facts.vertexEntry = literalString(words, at + 3, at + count);
      haveEntry = true;
    } else if (opcode == kOpExecutionMode && count >= 3 && words[at + 2] == kExecutionModeXfb) {
      xfbIds.push_back(words[at + 1]);
    }
  });
  if (!haveEntry) throw Error("the program's SPIR-V module has no vertex entry point");
  for (uint32_t id : xfbIds) facts.transformFeedback = facts.transformFeedback || id == entryId;
  for (uint32_t id : inputs)
    if (auto l = locationOf.find(id); l != locationOf.end()) facts.inputLocations.insert(l->second);
  return facts;
}

Reflection reflectModule(const std::vector<uint32_t>& words) {
  Module m = gather(words);
  Reflection r;
  r.stage = m.model == kModelVertex ? Stage::Vertex : Stage::Fragment;
  r.entry = m.entryName;
  r.inputs = varyings(m, kStorageInput, r.stage);
  r.outputs = varyings(m, kStorageOutput, r.stage);
  bool haveBlock = false;
  for (const Module::Variable& var : m.variables) {
    auto named = m.names.find(var.id);
    std::string name = named != m.names.end() ? named->second : "";
    if (var.storage == kStoragePushConstant)
      throw Error("the module has a push-constant block; cgvk-run --spirv supports one uniform block");
    if (var.storage == kStorageUniformConstant) {
      const std::vector<uint32_t>& t = typeOf(m, var.pointee);
      if (t[0] != kOpTypeSampledImage) continue;
      const std::vector<uint32_t>& image = typeOf(m, t[1]);
      static constexpr SamplerDim kDims[] = {SamplerDim::Dim1D, SamplerDim::Dim2D, SamplerDim::Dim3D, SamplerDim::Cube,
                                             SamplerDim::Rect};
      if (image[0] != kOpTypeImage || image.size() < 4 || image[2] > 4)
        throw Error("sampler '" + name + "' has an image type cgvk cannot bind");
      Sampler s;
      s.path = name;
      s.dim = kDims[image[2]];
      s.shadow = image[3] == 1;
      s.set = decoration(m, var.id, kDecorationDescriptorSet).value_or(0);
      s.binding = decoration(m, var.id, kDecorationBinding).value_or(0);
      r.samplers.push_back(std::move(s));
      continue;
    }
    if (var.storage != kStorageUniform) continue;
    if (!decoration(m, var.pointee, kDecorationBlock))
      throw Error("uniform '" + name + "' is a storage buffer; cgvk-run --spirv supports one uniform block");
    if (haveBlock) throw Error("the module has more than one uniform block; cgvk-run --spirv supports one");
    haveBlock = true;
    r.uniformSet = decoration(m, var.id, kDecorationDescriptorSet).value_or(0);
    r.uniformBinding = decoration(m, var.id, kDecorationBinding).value_or(0);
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
  forEach(w, [&](size_t at, uint32_t op, uint32_t n) {
    if (op == kOpDecorateString && n >= 3 && w[at + 2] != kDecorationUserSemantic) otherStrings = true;
    if (op == kOpMemberDecorateString && n >= 4 && w[at + 3] != kDecorationUserSemantic) otherStrings = true;
  });
  std::vector<uint32_t> out(w.begin(), w.begin() + kHeaderWords);
  forEach(w, [&](size_t at, uint32_t op, uint32_t n) {
    if (op == kOpDecorateString && n >= 3 && w[at + 2] == kDecorationUserSemantic) return;
    if (op == kOpMemberDecorateString && n >= 4 && w[at + 3] == kDecorationUserSemantic) return;
    if (op == kOpExtension && !otherStrings) {
      std::string name = literalString(w, at + 1, at + n);
      if (name == "SPV_GOOGLE_hlsl_functionality1" || name == "SPV_GOOGLE_decorate_string") return;
    }
    out.insert(out.end(), w.begin() + long(at), w.begin() + long(at + n));
  });
  return out;
}

std::vector<uint32_t> relocateVaryings(const std::vector<uint32_t>& words, const std::map<int32_t, int32_t>& inputs,
                                       const std::map<int32_t, int32_t>& outputs) {
  Module m = gather(words);
  std::map<uint32_t, const std::map<int32_t, int32_t>*> movesOf;  // variable -> its storage class's moves
  for (const Module::Variable& var : m.variables)
    if (m.interface.count(var.id) && (var.storage == kStorageInput || var.storage == kStorageOutput))
      movesOf[var.id] = var.storage == kStorageInput ? &inputs : &outputs;
  std::vector<uint32_t> out = words;
  forEach(words, [&](size_t at, uint32_t op, uint32_t n) {
    if (op != kOpDecorate || n != 4 || words[at + 2] != kDecorationLocation || !movesOf.count(words[at + 1])) return;
    const std::map<int32_t, int32_t>& moves = *movesOf.at(words[at + 1]);
    auto it = moves.find(int32_t(words[at + 3]));
    if (it != moves.end()) out[at + 3] = uint32_t(it->second);
  });
  return out;
}

std::vector<uint32_t> addCapture(const std::vector<uint32_t>& words, Reflection& reflection) {
  const std::vector<uint32_t> w = withoutUserSemantics(words);
  Module m = gather(w);
  if (m.model != kModelVertex) throw Error("only a vertex module's outputs can be captured");
  // Where each output lives: a variable by location or built-in, or a
  // built-in member of the gl_PerVertex block.
  std::map<int32_t, uint32_t> byLocation;
  std::map<std::string, std::pair<uint32_t, int64_t>> byBuiltin;  // -> variable, member (-1: the variable)
  for (const Module::Variable& var : m.variables) {
    if (var.storage != kStorageOutput || !m.interface.count(var.id)) continue;
    const std::vector<uint32_t>& t = typeOf(m, var.pointee);
    if (t[0] == kOpTypeStruct) {
      for (uint32_t k = 0; k + 1 < t.size(); ++k)
        if (auto b = memberDecoration(m, var.pointee, k, kDecorationBuiltIn); b && builtinName(*b))
          byBuiltin[builtinName(*b)] = {var.id, k};
    } else if (auto b = decoration(m, var.id, kDecorationBuiltIn); b && builtinName(*b)) {
      byBuiltin[builtinName(*b)] = {var.id, -1};
    } else if (auto loc = decoration(m, var.id, kDecorationLocation)) {
      byLocation[int32_t(*loc)] = var.id;
    }
  }
  // The new decorations, packed in reflection order.
  std::vector<uint32_t> added;
  auto decorate = [&](uint32_t id, uint32_t which, uint32_t value) {
    added.insert(added.end(), {(4u << 16) | kOpDecorate, id, which, value});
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
      decorate(where.first, kDecorationOffset, offset);
    } else {  // a member of the gl_PerVertex block: OpMemberDecorate %struct k Offset
      uint32_t block = 0;
      for (const Module::Variable& var : m.variables)
        if (var.id == where.first) block = var.pointee;
      added.insert(added.end(), {(5u << 16) | kOpMemberDecorate, block, uint32_t(where.second), kDecorationOffset, offset});
    }
    offset += 4 * out.type.components();
  }
  reflection.captureStride = offset;
  for (const auto& [id, member] : placed) {
    if (!buffered.insert(id).second) continue;
    decorate(id, kDecorationXfbBuffer, 0);
    decorate(id, kDecorationXfbStride, offset);
  }

  bool haveCapability = false;
  std::vector<uint32_t> out(w.begin(), w.begin() + kHeaderWords);
  bool modeDone = false, decorationsDone = false;
  forEach(w, [&](size_t at, uint32_t op, uint32_t n) {
    const bool preamble = op == kOpCapability || op == kOpExtension || op == kOpExtInstImport || op == kOpMemoryModel ||
                          op == kOpEntryPoint || op == kOpExecutionMode || op == kOpExecutionModeId;
    const bool debugOrAnnotation = op == kOpSourceContinued || op == kOpSource || op == kOpSourceExtension ||
                                   op == kOpName || op == kOpMemberName || op == kOpString || op == kOpModuleProcessed ||
                                   (op >= kOpDecorate && op <= kOpGroupMemberDecorate) || op == kOpDecorateId ||
                                   op == kOpDecorateString || op == kOpMemberDecorateString;
    if (!modeDone && !preamble) {  // the entry point's execution modes end here
      if (!haveCapability) out.insert(out.begin() + kHeaderWords, {(2u << 16) | kOpCapability, kCapabilityTransformFeedback});
      out.insert(out.end(), {(3u << 16) | kOpExecutionMode, m.entryId, kExecutionModeXfb});
      modeDone = true;
    }
    if (!decorationsDone && !preamble && !debugOrAnnotation) {  // the first type or constant
      out.insert(out.end(), added.begin(), added.end());
      decorationsDone = true;
    }
    if (op == kOpCapability && w[at + 1] == kCapabilityTransformFeedback) haveCapability = true;
    if (op == kOpExecutionMode && w[at + 1] == m.entryId && w[at + 2] == kExecutionModeXfb) return;
    if (op == kOpDecorate && n >= 3 &&
        (w[at + 2] == kDecorationXfbBuffer || w[at + 2] == kDecorationXfbStride || w[at + 2] == kDecorationOffset) &&
        buffered.count(w[at + 1]))
      return;  // replaced by ours
    out.insert(out.end(), w.begin() + long(at), w.begin() + long(at + n));
  });
  return out;
}

}  // namespace cgvk::program
