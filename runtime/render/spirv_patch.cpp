// SPIR-V rewrites over program/spirv_words.h's walk; see spirv_patch.h.
#include "render/spirv_patch.h"

#include <algorithm>
#include <bit>
#include <map>
#include <set>

#include "cgvk/runtime.h"
#include "program/spirv_words.h"

namespace cgvk::render {
namespace {

using program::appendInstruction;
using program::forEachInstruction;
using program::Instruction;
using program::instructionWord;

constexpr program::SpirvErrors kErrors = {"internal error: not a SPIR-V module",
                                          "internal error: malformed SPIR-V module"};

}  // namespace

std::vector<uint32_t> remapClipDepth(const std::vector<uint32_t>& w) {
  uint32_t position = 0, floatType = 0;
  std::set<uint32_t> positions;  // every variable decorated Position: a geometry module's input array too
  std::map<uint32_t, uint32_t> pointee;  // pointer type -> pointee type
  std::map<uint32_t, uint32_t> varType;  // variable -> pointer type
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (op == spv::OpDecorate && n >= 4 && in.word(2) == spv::DecorationBuiltIn && in.word(3) == spv::BuiltInPosition)
      positions.insert(in.word(1));
    if (op == spv::OpMemberDecorate && n >= 5 && in.word(3) == spv::DecorationBuiltIn &&
        in.word(4) == spv::BuiltInPosition)
      throw Error("internal error: the vertex module writes Position through a block; the OpenGL depth "
                  "convention needs a plain Position variable (use ClipConvention::Vulkan)");
    if (op == spv::OpTypeFloat && n == 3 && in.word(2) == 32) floatType = in.word(1);
    if (op == spv::OpTypePointer && n == 4) pointee[in.word(1)] = in.word(3);
    if (op == spv::OpVariable && n >= 4) varType[in.word(2)] = in.word(1);
    // The Output one is what the rasterizer reads.
    if (op == spv::OpVariable && n >= 4 && in.word(3) == spv::StorageClassOutput && positions.count(in.word(2)))
      position = in.word(2);
  });
  if (!position) return w;  // nothing reaches the rasterizer's depth; nothing to do
  if (!floatType || !varType.count(position))
    throw Error("internal error: the Position built-in is not a float4 variable");
  const uint32_t vec4 = pointee[varType[position]];

  uint32_t bound = w[3];
  const uint32_t half = bound++;
  std::vector<uint32_t> out(w.begin(), w.begin() + program::kSpirvHeaderWords);
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if ((op == spv::OpAccessChain || op == spv::OpInBoundsAccessChain) && in.word(3) == position)
      throw Error("internal error: the vertex module writes Position by component; the OpenGL depth "
                  "convention needs whole stores (use ClipConvention::Vulkan)");
    if (op == spv::OpCopyMemory && in.word(1) == position)
      throw Error("internal error: the vertex module copies into Position; use ClipConvention::Vulkan");
    if (op == spv::OpStore && in.word(1) == position) {
      const uint32_t value = in.word(2);
      const uint32_t z = bound++, ww = bound++, sum = bound++, scaled = bound++, fixed = bound++;
      out.insert(out.end(), {instructionWord(spv::OpCompositeExtract, 5), floatType, z, value, 2});
      out.insert(out.end(), {instructionWord(spv::OpCompositeExtract, 5), floatType, ww, value, 3});
      out.insert(out.end(), {instructionWord(spv::OpFAdd, 5), floatType, sum, z, ww});
      out.insert(out.end(), {instructionWord(spv::OpFMul, 5), floatType, scaled, sum, half});
      out.insert(out.end(), {instructionWord(spv::OpCompositeInsert, 6), vec4, fixed, scaled, value, 2});
      appendInstruction(out, in);
      out[out.size() - n + 2] = fixed;
      return;
    }
    appendInstruction(out, in);
    // The constant 0.5 goes right after its type, inside the types section.
    if (op == spv::OpTypeFloat && in.word(1) == floatType)
      out.insert(out.end(), {instructionWord(spv::OpConstant, 4), floatType, half, std::bit_cast<uint32_t>(0.5f)});
  });
  out[3] = bound;
  return out;
}

std::vector<uint32_t> moveDescriptorSet(const std::vector<uint32_t>& words, uint32_t from, uint32_t to) {
  std::vector<uint32_t> out = words;
  forEachInstruction(words, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (op == spv::OpDecorate && n == 4 && in.word(2) == spv::DecorationDescriptorSet && in.word(3) == from)
      out[in.offset() + 3] = to;
  });
  return out;
}

}  // namespace cgvk::render

namespace cgvk::render {

std::string entryPointName(const std::vector<uint32_t>& words) {
  std::string name;
  forEachInstruction(words, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (op == spv::OpEntryPoint && name.empty() && n >= 4) name = in.string(3);
  });
  if (name.empty()) throw Error("internal error: the module has no entry point");
  return name;
}

}  // namespace cgvk::render

namespace cgvk::render {

std::vector<uint32_t> privatizeOutputs(const std::vector<uint32_t>& w, const std::set<uint32_t>& consumed) {
  std::map<uint32_t, uint32_t> location;  // id -> Location
  std::map<uint32_t, uint32_t> outputVar;  // Output variable -> its pointer type
  std::map<uint32_t, uint32_t> pointee;
  std::set<uint32_t> chained;
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (op == spv::OpDecorate && n == 4 && in.word(2) == spv::DecorationLocation) location[in.word(1)] = in.word(3);
    if (op == spv::OpVariable && n >= 4 && in.word(3) == spv::StorageClassOutput) outputVar[in.word(2)] = in.word(1);
    if (op == spv::OpTypePointer && n == 4) pointee[in.word(1)] = in.word(3);
    if ((op == spv::OpAccessChain || op == spv::OpInBoundsAccessChain) && n >= 4) chained.insert(in.word(3));
  });
  std::set<uint32_t> demote;
  for (auto [var, type] : outputVar)
    if (location.count(var) && !consumed.count(location[var]) && !chained.count(var)) demote.insert(var);
  if (demote.empty()) return w;

  uint32_t bound = w[3];
  std::map<uint32_t, uint32_t> privatePointer;  // Output pointer type -> new Private pointer type
  for (uint32_t var : demote) privatePointer.emplace(outputVar[var], 0);
  for (auto& [type, fresh] : privatePointer) fresh = bound++;

  std::vector<uint32_t> out(w.begin(), w.begin() + program::kSpirvHeaderWords);
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (op == spv::OpEntryPoint) {
      // Operands: model, id, name (NUL-padded words), then the interface ids.
      uint32_t k = 0;
      in.string(3, &k);
      const std::span<const uint32_t> words = in.words();
      std::vector<uint32_t> inst(words.begin(), words.begin() + k);
      for (; k < n; ++k)
        if (!demote.count(in.word(k))) inst.push_back(in.word(k));
      inst[0] = instructionWord(spv::OpEntryPoint, uint32_t(inst.size()));
      out.insert(out.end(), inst.begin(), inst.end());
      return;
    }
    if (op == spv::OpDecorate && demote.count(in.word(1)) &&
        (in.word(2) == spv::DecorationLocation || in.word(2) == spv::DecorationComponent))
      return;
    appendInstruction(out, in);
    if (op == spv::OpTypePointer && privatePointer.count(in.word(1)))
      out.insert(out.end(), {instructionWord(spv::OpTypePointer, 4), privatePointer[in.word(1)],
                             spv::StorageClassPrivate, in.word(3)});
    if (op == spv::OpVariable && demote.count(in.word(2))) {
      size_t at = out.size() - n;
      out[at + 1] = privatePointer[in.word(1)];
      out[at + 3] = spv::StorageClassPrivate;
    }
  });
  out[3] = bound;
  return out;
}

}  // namespace cgvk::render

namespace cgvk::render {
namespace {

// The interface ids of the module's first entry point.
std::set<uint32_t> entryInterface(const std::vector<uint32_t>& w) {
  std::set<uint32_t> ids;
  bool seen = false;
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (op != spv::OpEntryPoint || seen) return;
    seen = true;
    uint32_t k = 0;
    in.string(3, &k);  // the name, then the interface ids
    for (; k < n; ++k) ids.insert(in.word(k));
  });
  return ids;
}

}  // namespace

std::map<uint32_t, uint32_t> interfaceComponents(const std::vector<uint32_t>& w, spv::StorageClass storage) {
  const std::set<uint32_t> interface = entryInterface(w);
  std::map<uint32_t, uint32_t> location, pointee, components, varPointer;
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (op == spv::OpDecorate && n == 4 && in.word(2) == spv::DecorationLocation) location[in.word(1)] = in.word(3);
    if ((op == spv::OpTypeFloat || op == spv::OpTypeInt) && n >= 3) components[in.word(1)] = 1;
    if (op == spv::OpTypeVector && n == 4) components[in.word(1)] = in.word(3);
    if (op == spv::OpTypePointer && n == 4) pointee[in.word(1)] = in.word(3);
    if (op == spv::OpVariable && n >= 4 && in.word(3) == storage && interface.count(in.word(2)))
      varPointer[in.word(2)] = in.word(1);
  });
  std::map<uint32_t, uint32_t> out;
  for (auto [var, pointer] : varPointer) {
    if (!location.count(var)) continue;
    auto c = components.find(pointee[pointer]);
    out[location[var]] = c == components.end() ? 0 : c->second;
  }
  return out;
}

std::vector<uint32_t> fitFragmentInputs(const std::vector<uint32_t>& w, const std::map<uint32_t, uint32_t>& written) {
  std::map<uint32_t, uint32_t> location, pointee, inputVar, constant;
  std::map<uint32_t, std::pair<uint32_t, uint32_t>> vector;  // id -> (component type, size)
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> vectorOf;
  std::map<uint32_t, std::pair<bool, uint32_t>> scalar;  // id -> (float?, width)
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (op == spv::OpDecorate && n == 4 && in.word(2) == spv::DecorationLocation) location[in.word(1)] = in.word(3);
    if ((op == spv::OpTypeFloat || op == spv::OpTypeInt) && n >= 3)
      scalar[in.word(1)] = {op == spv::OpTypeFloat, in.word(2)};
    if (op == spv::OpTypeVector && n == 4) {
      vector[in.word(1)] = {in.word(2), in.word(3)};
      vectorOf[{in.word(2), in.word(3)}] = in.word(1);
    }
    if (op == spv::OpTypePointer && n == 4) pointee[in.word(1)] = in.word(3);
    if (op == spv::OpConstant && n == 4) constant[in.word(2)] = in.word(3);
    if (op == spv::OpVariable && n >= 4 && in.word(3) == spv::StorageClassInput) inputVar[in.word(2)] = in.word(1);
  });
  struct Fit {
    uint32_t wide = 0, narrow = 0, pointer = 0, written = 0, width = 0, component = 0;
  };
  std::map<uint32_t, Fit> fits;  // by variable
  for (auto [var, pointer] : inputVar) {
    auto at = location.find(var);
    if (at == location.end()) continue;
    auto wrote = written.find(at->second);
    const uint32_t type = pointee[pointer];
    auto vec = vector.find(type);
    const uint32_t width = vec != vector.end() ? vec->second.second : scalar.count(type) ? 1 : 0;
    if (wrote == written.end() || width == 0 || wrote->second == 0 || wrote->second == width) continue;
    const uint32_t component = vec != vector.end() ? vec->second.first : type;
    if (scalar[component].second != 32)
      throw Error("internal error: a fragment input of another width than its vertex output has a component "
                  "type that is not 32 bits wide");
    fits[var] = {type, 0, 0, wrote->second, width, component};
  }
  if (fits.empty()) return w;

  uint32_t bound = w[3];
  std::vector<uint32_t> decls;  // new types, constants, pointers and the narrowed variables
  std::map<uint32_t, std::pair<uint32_t, uint32_t>> fill;  // component type -> (zero, one)
  for (auto& [var, f] : fits) {
    if (f.written == 1) {
      f.narrow = f.component;
    } else if (auto v = vectorOf.find({f.component, f.written}); v != vectorOf.end()) {
      f.narrow = v->second;
    } else {
      f.narrow = vectorOf[{f.component, f.written}] = bound++;
      decls.insert(decls.end(), {instructionWord(spv::OpTypeVector, 4), f.narrow, f.component, f.written});
    }
    if (f.written < f.width && !fill.count(f.component)) {
      const bool isFloat = scalar[f.component].first;
      const uint32_t zero = bound++, one = bound++;
      fill[f.component] = {zero, one};
      const uint32_t opConstant = instructionWord(spv::OpConstant, 4);
      decls.insert(decls.end(), {opConstant, f.component, zero, isFloat ? std::bit_cast<uint32_t>(0.0f) : 0u});
      decls.insert(decls.end(), {opConstant, f.component, one, isFloat ? std::bit_cast<uint32_t>(1.0f) : 1u});
    }
    f.pointer = bound++;
    decls.insert(decls.end(), {instructionWord(spv::OpTypePointer, 4), f.pointer, spv::StorageClassInput, f.narrow});
    decls.insert(decls.end(), {instructionWord(spv::OpVariable, 4), f.pointer, var, spv::StorageClassInput});
  }

  std::vector<uint32_t> out(w.begin(), w.begin() + program::kSpirvHeaderWords);
  bool declared = false;
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (op == spv::OpVariable && fits.count(in.word(2))) return;  // declared again, narrowed, below
    if (op == spv::OpFunction && !declared) {
      out.insert(out.end(), decls.begin(), decls.end());
      declared = true;
    }
    if ((op == spv::OpAccessChain || op == spv::OpInBoundsAccessChain || op == spv::OpPtrAccessChain) &&
        fits.count(in.word(3))) {
      const Fit& f = fits[in.word(3)];
      auto index = n >= 5 && op != spv::OpPtrAccessChain ? constant.find(in.word(4)) : constant.end();
      if (index == constant.end() || index->second >= std::min(f.written, f.width))
        throw Error("internal error: the fragment module reads a component of an input that the vertex program "
                    "does not write, other than by a whole load");
    }
    if (op == spv::OpCopyMemory && fits.count(in.word(2)))
      throw Error("internal error: the fragment module copies an input wider than its vertex output");
    if (op == spv::OpLoad && n >= 4 && fits.count(in.word(3))) {
      const Fit& f = fits[in.word(3)];
      const uint32_t narrow = bound++;
      appendInstruction(out, in);
      out[out.size() - n + 1] = f.narrow;
      out[out.size() - n + 2] = narrow;
      if (f.written > f.width && f.width == 1) {
        out.insert(out.end(), {instructionWord(spv::OpCompositeExtract, 5), f.wide, in.word(2), narrow, 0});
      } else if (f.written > f.width) {
        out.insert(out.end(), {instructionWord(spv::OpVectorShuffle, 5 + f.width), f.wide, in.word(2), narrow, narrow});
        for (uint32_t c = 0; c < f.width; ++c) out.push_back(c);
      } else {
        out.insert(out.end(), {instructionWord(spv::OpCompositeConstruct, 3 + 1 + f.width - f.written), f.wide,
                               in.word(2), narrow});
        for (uint32_t c = f.written; c < f.width; ++c)
          out.push_back(c == 3 ? fill[f.component].second : fill[f.component].first);
      }
      return;
    }
    appendInstruction(out, in);
  });
  out[3] = bound;
  return out;
}

}  // namespace cgvk::render

namespace cgvk::render {

std::vector<uint32_t> openGLWindowY(const std::vector<uint32_t>& w, bool* pushesHeight) {
  *pushesHeight = false;
  uint32_t fragCoord = 0, floatType = 0, intType = 0;
  bool derivatives = false;
  std::map<uint32_t, uint32_t> constant;
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (op == spv::OpDecorate && n >= 4 && in.word(2) == spv::DecorationBuiltIn && in.word(3) == spv::BuiltInFragCoord)
      fragCoord = in.word(1);
    if (op == spv::OpTypeFloat && n == 3 && in.word(2) == 32) floatType = in.word(1);
    if (op == spv::OpTypeInt && n == 4 && in.word(2) == 32 && in.word(3) == 1) intType = in.word(1);
    if (op == spv::OpConstant && n == 4) constant[in.word(2)] = in.word(3);
    if (op == spv::OpDPdy || op == spv::OpDPdyFine || op == spv::OpDPdyCoarse) derivatives = true;
  });
  if (!fragCoord && !derivatives) return w;
  if (fragCoord && !floatType) throw Error("internal error: FragCoord without a 32-bit float type");

  uint32_t bound = w[3];
  // The push constant block { float height; } and an int 0 to reach it.
  const uint32_t block = fragCoord ? bound++ : 0, blockPointer = fragCoord ? bound++ : 0;
  const uint32_t floatPointer = fragCoord ? bound++ : 0, variable = fragCoord ? bound++ : 0;
  const uint32_t newInt = fragCoord && !intType ? bound++ : 0;
  if (newInt) intType = newInt;
  const uint32_t zero = fragCoord ? bound++ : 0;
  std::vector<uint32_t> decorations, decls;
  if (fragCoord) {
    decorations = {instructionWord(spv::OpDecorate, 3), block, spv::DecorationBlock,
                   instructionWord(spv::OpMemberDecorate, 5), block, 0, spv::DecorationOffset, 0};
    if (newInt) decls.insert(decls.end(), {instructionWord(spv::OpTypeInt, 4), newInt, 32, 1});
    decls.insert(decls.end(), {instructionWord(spv::OpConstant, 4), intType, zero, 0,
                               instructionWord(spv::OpTypeStruct, 3), block, floatType,
                               instructionWord(spv::OpTypePointer, 4), blockPointer, spv::StorageClassPushConstant, block,
                               instructionWord(spv::OpTypePointer, 4), floatPointer, spv::StorageClassPushConstant,
                               floatType,
                               instructionWord(spv::OpVariable, 4), blockPointer, variable, spv::StorageClassPushConstant});
  }
  std::map<uint32_t, uint32_t> chainIndex;  // an access chain into FragCoord -> its component
  std::vector<uint32_t> out(w.begin(), w.begin() + program::kSpirvHeaderWords);
  bool decorated = false, declared = false;
  const bool listAll = w[1] >= 0x00010400;  // SPIR-V 1.4 lists every global the entry uses
  auto height = [&]() {
    const uint32_t pointer = bound++, value = bound++;
    out.insert(out.end(), {instructionWord(spv::OpAccessChain, 5), floatPointer, pointer, variable, zero});
    out.insert(out.end(), {instructionWord(spv::OpLoad, 4), floatType, value, pointer});
    *pushesHeight = true;
    return value;
  };
  forEachInstruction(w, kErrors, [&](const Instruction& in) {
    const spv::Op op = in.op();
    const uint32_t n = in.count();
    if (fragCoord && !decorated && (op == spv::OpDecorate || op == spv::OpMemberDecorate)) {
      out.insert(out.end(), decorations.begin(), decorations.end());
      decorated = true;
    }
    if (fragCoord && !declared && op == spv::OpFunction) {
      out.insert(out.end(), decls.begin(), decls.end());
      declared = true;
    }
    if (op == spv::OpEntryPoint && fragCoord && listAll) {
      appendInstruction(out, in);
      out.push_back(variable);
      out[out.size() - n - 1] = instructionWord(spv::OpEntryPoint, n + 1);
      return;
    }
    if ((op == spv::OpAccessChain || op == spv::OpInBoundsAccessChain) && fragCoord && in.word(3) == fragCoord) {
      auto index = n == 5 ? constant.find(in.word(4)) : constant.end();
      if (index == constant.end())
        throw Error("the fragment module reads FragCoord through a computed index; the OpenGL convention needs "
                    "whole loads or constant components (use ClipConvention::Vulkan)");
      chainIndex[in.word(2)] = index->second;
    }
    if (op == spv::OpCopyMemory && fragCoord && in.word(2) == fragCoord)
      throw Error("the fragment module copies FragCoord; the OpenGL convention needs loads "
                  "(use ClipConvention::Vulkan)");
    if (op == spv::OpLoad && n >= 4 && fragCoord && (in.word(3) == fragCoord || chainIndex.count(in.word(3)))) {
      const bool whole = in.word(3) == fragCoord;
      if (!whole && chainIndex[in.word(3)] != 1) return appendInstruction(out, in);
      const uint32_t type = in.word(1), result = in.word(2), read = bound++;
      appendInstruction(out, in);
      out[out.size() - n + 2] = read;
      const uint32_t h = height();
      if (!whole) {
        out.insert(out.end(), {instructionWord(spv::OpFSub, 5), type, result, h, read});
        return;
      }
      const uint32_t y = bound++, flipped = bound++;
      out.insert(out.end(), {instructionWord(spv::OpCompositeExtract, 5), floatType, y, read, 1});
      out.insert(out.end(), {instructionWord(spv::OpFSub, 5), floatType, flipped, h, y});
      out.insert(out.end(), {instructionWord(spv::OpCompositeInsert, 6), type, result, flipped, read, 1});
      return;
    }
    if (op == spv::OpDPdy || op == spv::OpDPdyFine || op == spv::OpDPdyCoarse) {
      const uint32_t type = in.word(1), result = in.word(2), raw = bound++;
      appendInstruction(out, in);
      out[out.size() - n + 2] = raw;
      out.insert(out.end(), {instructionWord(spv::OpFNegate, 4), type, result, raw});
      return;
    }
    appendInstruction(out, in);
  });
  out[3] = bound;
  return out;
}

}  // namespace cgvk::render
