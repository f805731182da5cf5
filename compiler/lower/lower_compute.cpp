// The compute batch wrapper (VertexOutputMode::Compute): a `main` whose
// invocation i runs the entry for vertices i * V .. i * V + V - 1
// (LowerOptions::computeVertices), reading each input from a uniform texel
// buffer and writing each output to a storage buffer.
//
// An input whose words for the invocation's vertices fill whole 4-word
// texels (a float or a float3 with 4 vertices, a float2 with 2 or 4, a
// float4 always) is read as R32G32B32A32 texels of its packed words, the
// invocation's texels at once: lavapipe's fetch of a 3-word texel costs it
// twice one of 4 words, so four float3 vertices take 3 fetches instead of
// 4 slower ones.
//
// Outputs are stored together for the invocation's vertices: their words in
// order, as 32-bit words or, with computeWideStores, as 64-bit words where
// they pair up, in vectors of up to four. lavapipe stores each lane's words
// one at a time, so halving the stores and running four vertices a lane
// (one uniform read and one store loop for four) saves it a third of C6E3v's
// instructions; a GPU's lanes store one vertex's vec4 each, which combine.
#include <spirv/unified1/GLSL.std.450.h>

#include <algorithm>

#include "lower/lower_impl.h"

namespace cgvk {

namespace {

// Streams: scalars and 2-vectors tightly, 3- and 4-vectors as 16-byte
// elements (vec4 loads are what memory systems serve best).
uint32_t streamComponents(const Type* t) { return t->components() == 3 ? 4 : t->components(); }

}  // namespace

// A vertex's value of `t` as its stream holds it: floats for the float-like
// kinds, a float3 as a float4.
const Type* Lowerer::streamElement(const Type* t) {
  const ScalarKind kind = t->isFloatLike() ? ScalarKind::Float : t->scalar;
  const uint32_t comps = streamComponents(t);
  return comps == 1 ? types_.scalar(kind) : types_.vector(kind, comps);
}

// An input's texel buffer, or an output's storage buffer and its packing.
struct Lowerer::Stream {
  uint32_t variable = 0;
  uint32_t image = 0;  // inputs: the texel buffer's image type, and its handle loaded once in main
  uint32_t handle = 0;
  const Type* element = nullptr;  // a vertex's value as stored (a float3 as a float4, a half as a float)
  // Inputs: the 4-word texels an invocation fetches for its vertices' packed
  // words, or 0 where each vertex fetches its own texel.
  uint32_t texels = 0;
  // Outputs: each invocation stores `stores` elements of `length` units; a
  // unit is a word of the element's scalar, or a 64-bit word (`wide`).
  bool wide = false;
  uint32_t unitType = 0;
  uint32_t length = 1;
  uint32_t stores = 1;
};

Lowerer::Stream Lowerer::inputStream(const InterfaceVar& v, uint32_t binding) {
  Stream s;
  s.element = streamElement(v.type);
  const uint32_t words = v.type->components() * opts_.computeVertices;
  if (words % 4 == 0) s.texels = words / 4;
  // Uniform texel buffers (R32[G32[B32A32]] of the stream's scalar): drivers
  // fetch texels with vector gathers, where a storage buffer read can cost a
  // loop over the lanes (lavapipe).
  s.image = b_.typeImage(spv::DimBuffer, false, false, scalarTypeId(s.element->scalar));
  s.variable = b_.globalVariable(ptr(spv::StorageClassUniformConstant, s.image), spv::StorageClassUniformConstant);
  b_.name(s.variable, "in_" + varName(v.path));
  b_.decorate(s.variable, spv::DecorationDescriptorSet, {0});
  b_.decorate(s.variable, spv::DecorationBinding, {binding});
  return s;
}

Lowerer::Stream Lowerer::outputStream(const InterfaceVar& v, uint32_t binding) {
  Stream s;
  s.element = streamElement(v.type);
  const uint32_t words = s.element->components() * opts_.computeVertices;
  s.wide = opts_.computeWideStores && words % 2 == 0;
  const uint32_t units = s.wide ? words / 2 : words;  // 1, 2, 4, 8 or 16
  s.length = std::min(4u, units);
  s.stores = units / s.length;
  s.unitType = s.wide ? b_.typeUint64() : scalarTypeId(s.element->scalar);
  uint32_t element = s.length == 1 ? s.unitType : b_.typeVector(s.unitType, s.length);
  uint32_t arr = b_.typeRuntimeArray(element);
  b_.decorate(arr, spv::DecorationArrayStride, {s.length * (s.wide ? 8 : 4)});
  uint32_t st = b_.typeStruct({arr});
  // SPIR-V 1.0 storage buffers: Uniform storage with BufferBlock.
  b_.decorate(st, spv::DecorationBufferBlock);
  b_.memberDecorate(st, 0, spv::DecorationOffset, {0});
  s.variable = b_.globalVariable(ptr(spv::StorageClassUniform, st), spv::StorageClassUniform);
  b_.name(s.variable, "out_" + varName(v.path));
  b_.decorate(s.variable, spv::DecorationDescriptorSet, {0});
  b_.decorate(s.variable, spv::DecorationBinding, {binding});
  return s;
}

void Lowerer::computeWrapper(Reflection* refl) {
  for (const auto* list : {&iface_.inputs, &iface_.outputs})
    for (const InterfaceVar& v : *list)
      if (v.type->kind == TypeKind::Matrix) {
        diags_.report(DiagId::UnsupportedFeature, v.loc,
                      "matrix varying '" + v.path + "' is not supported in compute batch mode; use the graphics path", 1);
        failed_ = true;
        return;
      }
  if (!iface_.buffers.empty()) {
    // The streams take the bindings after the uniform block.
    diags_.report(DiagId::UnsupportedFeature, iface_.buffers[0].loc,
                  "buffer '" + iface_.buffers[0].name + "' (BUFFER[" + std::to_string(iface_.buffers[0].index) +
                      "]) is not supported in compute batch mode; use the graphics path",
                  1);
    failed_ = true;
    return;
  }
  uint32_t uintT = b_.typeInt(false);
  uint32_t mainId = b_.id();
  uint32_t binding = 1;

  // Declare the streams before the function body (module-scope variables).
  std::vector<Stream> in, out;
  for (const auto* list : {&iface_.inputs, &iface_.outputs})
    for (const InterfaceVar& v : *list) {
      const bool output = list == &iface_.outputs;
      Varying r = reflectVarying(v);
      if (!output) r.builtin.clear();
      r.computeBinding = static_cast<int32_t>(binding);
      // An input's texels may be 3 words (what a device lacking such texel
      // buffers reads through 4-word views); an output's float3 takes 4.
      r.computeStride = 4 * (output ? streamComponents(v.type) : v.type->components());
      (output ? out : in).push_back(output ? outputStream(v, binding) : inputStream(v, binding));
      if (!output) r.computeTexelWords = in.back().texels ? 4 : v.type->components();
      (output ? refl->outputs : refl->inputs).push_back(r);
      ++binding;
    }
  uint32_t pcStruct = b_.typeStruct({uintT});
  b_.name(pcStruct, "Batch");
  b_.memberName(pcStruct, 0, "vertexCount");
  b_.decorate(pcStruct, spv::DecorationBlock);
  b_.memberDecorate(pcStruct, 0, spv::DecorationOffset, {0});
  uint32_t pc = b_.globalVariable(ptr(spv::StorageClassPushConstant, pcStruct), spv::StorageClassPushConstant);
  uint32_t uvec3 = b_.typeVector(uintT, 3);
  uint32_t gidVar = b_.globalVariable(ptr(spv::StorageClassInput, uvec3), spv::StorageClassInput);
  b_.decorate(gidVar, spv::DecorationBuiltIn, {static_cast<uint32_t>(spv::BuiltInGlobalInvocationId)});
  interfaceIds_.push_back(gidVar);

  b_.beginFunction(mainId, b_.typeVoid(), b_.typeFunction(b_.typeVoid(), {}));
  b_.name(mainId, "main");
  b_.label(b_.id());
  uint32_t gid = b_.value(spv::OpCompositeExtract, uintT, {b_.value(spv::OpLoad, uvec3, {gidVar}), 0});
  for (Stream& s : in) s.handle = b_.value(spv::OpLoad, s.image, {s.variable});
  uint32_t count = b_.value(spv::OpLoad, uintT,
                            {b_.value(spv::OpAccessChain, ptr(spv::StorageClassPushConstant, uintT), {pc, b_.constInt(0)})});
  // A vertex past the end (in the last workgroup) runs the last vertex again;
  // an invocation whose first vertex is past the end stores nothing, and
  // only the stores are behind that branch. llvmpipe runs every instruction
  // of a branch that may diverge under the lanes' mask, C6E3v's matrix
  // product too (8 ms instead of 5.3 for 1M vertices); the run never
  // dispatches for 0 vertices. The rest of the last invocation's vertices
  // go to the padding the runtime leaves after the count.
  const uint32_t perInvocation = opts_.computeVertices;
  uint32_t first = perInvocation == 1 ? gid : b_.value(spv::OpIMul, uintT, {gid, b_.constUint(perInvocation)});
  uint32_t inRange = b_.value(spv::OpULessThan, b_.typeBool(), {first, count});
  uint32_t last = b_.value(spv::OpISub, uintT, {count, b_.constUint(1)});
  // The packed inputs' words for all the invocation's vertices (the runtime
  // pads those buffers to whole invocations); an invocation past the end
  // reads the last one's.
  std::vector<std::vector<uint32_t>> words(in.size());
  uint32_t reads = 0;
  if (std::any_of(in.begin(), in.end(), [](const Stream& s) { return s.texels != 0; })) {
    uint32_t lastInvocation =
        perInvocation == 1 ? last : b_.value(spv::OpUDiv, uintT, {last, b_.constUint(perInvocation)});
    // gid * V < count exactly when gid <= (count - 1) / V: the clamp is a
    // UMin, as glslang emits HLSL's min (llvmpipe's code is a little shorter
    // than for an OpSelect on inRange).
    reads = b_.ext(uintT, GLSLstd450UMin, {gid, lastInvocation});
  }
  for (size_t k = 0; k < in.size(); ++k) {
    const uint32_t n = in[k].texels;
    if (n == 0) continue;
    const uint32_t base = n == 1 ? reads : b_.value(spv::OpIMul, uintT, {reads, b_.constUint(n)});
    const uint32_t scalarT = scalarTypeId(in[k].element->scalar);
    for (uint32_t t = 0; t < n; ++t) {
      uint32_t texel = fetchTexel(in[k], t == 0 ? base : b_.value(spv::OpIAdd, uintT, {base, b_.constUint(t)}));
      for (uint32_t c = 0; c < 4; ++c) words[k].push_back(b_.value(spv::OpCompositeExtract, scalarT, {texel, c}));
    }
  }
  // The other inputs: a texel each vertex, at its index clamped to the count.
  const bool perVertex = std::any_of(in.begin(), in.end(), [](const Stream& s) { return s.texels == 0; });
  std::vector<std::vector<uint32_t>> values(out.size());  // each output's value for each vertex
  for (uint32_t j = 0; j < perInvocation && !failed_; ++j) {
    uint32_t vertexIndex = 0;
    if (perVertex && perInvocation == 1 && reads != 0) {
      vertexIndex = reads;  // one vertex an invocation: the packed inputs' clamp is this one
    } else if (perVertex) {
      uint32_t index = j == 0 ? first : b_.value(spv::OpIAdd, uintT, {first, b_.constUint(j)});
      vertexIndex = b_.ext(uintT, GLSLstd450UMin, {index, last});
    }
    std::vector<uint32_t> vertex = computeVertex(in, out, vertexIndex, words, j);
    for (size_t k = 0; k < out.size(); ++k) values[k].push_back(vertex[k]);
  }
  std::vector<std::vector<uint32_t>> elements(out.size());  // what each output's stores write
  for (size_t k = 0; k < out.size() && !failed_; ++k) elements[k] = packOutput(out[k], values[k]);
  uint32_t store = b_.id(), merge = b_.id();
  b_.op(spv::OpSelectionMerge, {merge, 0});
  b_.op(spv::OpBranchConditional, {inRange, store, merge});
  b_.label(store);
  for (size_t k = 0; k < out.size() && !failed_; ++k) {
    const Stream& s = out[k];
    const uint32_t elementType = s.length == 1 ? s.unitType : b_.typeVector(s.unitType, s.length);
    const uint32_t firstElement = s.stores == 1 ? gid : b_.value(spv::OpIMul, uintT, {gid, b_.constUint(s.stores)});
    for (uint32_t m = 0; m < s.stores; ++m) {
      uint32_t index = m == 0 ? firstElement : b_.value(spv::OpIAdd, uintT, {firstElement, b_.constUint(m)});
      uint32_t p = b_.value(spv::OpAccessChain, ptr(spv::StorageClassUniform, elementType),
                            {s.variable, b_.constInt(0), index});
      b_.op(spv::OpStore, {p, elements[k][m]});
    }
  }
  b_.op(spv::OpBranch, {merge});
  b_.label(merge);
  b_.op(spv::OpReturn);
  b_.endFunction();
  b_.entryPoint(spv::ExecutionModelGLCompute, mainId, "main", interfaceIds_);
  b_.executionMode(mainId, spv::ExecutionModeLocalSize, {opts_.computeLocalSize, 1, 1});
  refl->computeLocalSize = opts_.computeLocalSize;
  refl->computeCountOffset = 0;
  refl->computeVertices = perInvocation;
  refl->computeInt64 = std::any_of(out.begin(), out.end(), [](const Stream& s) { return s.wide; });
  if (refl->computeInt64) b_.capability(spv::CapabilityInt64);
}

// One vertex: its inputs fetched, the entry run (statics initialized
// afresh, as each vertex of a draw sees them), and each output's value as
// its stream stores it.
std::vector<uint32_t> Lowerer::computeVertex(const std::vector<Stream>& in, const std::vector<Stream>& out,
                                             uint32_t vertex, const std::vector<std::vector<uint32_t>>& words,
                                             uint32_t j) {
  const FunctionDecl* entry = iface_.entry;
  initStatics();
  std::map<int, std::map<std::vector<int>, uint32_t>> leaves;
  for (size_t k = 0; k < iface_.inputs.size(); ++k) {
    const InterfaceVar& v = iface_.inputs[k];
    const Type* et = in[k].element;
    uint32_t scalarT = scalarTypeId(et->scalar);
    uint32_t value;
    if (in[k].texels) {  // the vertex's words of the invocation's packed ones
      const uint32_t comps = v.type->components();
      std::vector<uint32_t> parts(words[k].begin() + j * comps, words[k].begin() + (j + 1) * comps);
      if (et->components() == 4 && comps == 3) parts.push_back(constant(types_.scalar(et->scalar), 1));
      value = parts.size() == 1 ? parts[0] : b_.value(spv::OpCompositeConstruct, typeId(et), parts);
    } else {
      value = fetchTexel(in[k], vertex);
      if (et->components() == 1) value = b_.value(spv::OpCompositeExtract, scalarT, {value, 0});
      else if (et->components() == 2) value = b_.value(spv::OpVectorShuffle, typeId(et), {value, value, 0, 1});
    }
    leaves[v.param][v.fieldPath] = convertValue(value, et, types_.withScalar(v.type, et->scalar));
    leaves[v.param][v.fieldPath] = convertValue(leaves[v.param][v.fieldPath], types_.withScalar(v.type, et->scalar), v.type);
  }
  std::vector<uint32_t> inValues = entryArguments(leaves);
  std::vector<uint32_t> outVars;
  uint32_t result = callEntry(inValues, &outVars);
  std::vector<uint32_t> stored;
  for (size_t k = 0; k < iface_.outputs.size() && !failed_; ++k) {
    const InterfaceVar& v = iface_.outputs[k];
    const Type* top = v.param >= 0 ? entry->params[v.param]->type : entry->type;
    uint32_t value = v.param >= 0 ? b_.value(spv::OpLoad, typeId(top), {outVars[v.param]}) : result;
    for (int f : v.fieldPath) {
      top = top->kind == TypeKind::Array ? top->element : top->fields[f];
      value = b_.value(spv::OpCompositeExtract, typeId(top), {value, static_cast<uint32_t>(f)});
    }
    const Type* et = out[k].element;
    const Type* same = types_.withScalar(v.type, et->scalar);
    value = convertValue(value, v.type, same);
    if (et->components() != v.type->components()) {  // a float3 goes out as (x, y, z, 0)
      std::vector<uint32_t> parts;
      for (uint32_t c = 0; c < v.type->components(); ++c)
        parts.push_back(b_.value(spv::OpCompositeExtract, scalarTypeId(et->scalar), {value, c}));
      parts.push_back(constant(types_.scalar(et->scalar), 0));
      value = b_.value(spv::OpCompositeConstruct, typeId(et), parts);
    }
    stored.push_back(value);
  }
  return stored;
}

// The 4-vector at texel `index` of an input's texel buffer.
uint32_t Lowerer::fetchTexel(const Stream& s, uint32_t index) {
  return b_.value(spv::OpImageFetch, b_.typeVector(scalarTypeId(s.element->scalar), 4), {s.handle, index});
}

// The elements an invocation stores for one output, from its vertices'
// values (one a vertex): the words in memory order, paired into 64-bit
// words for a wide stream, in vectors of `length`.
std::vector<uint32_t> Lowerer::packOutput(const Stream& s, const std::vector<uint32_t>& values) {
  if (!s.wide && values.size() == 1) return values;  // one vertex's value as it is
  const uint32_t comps = s.element->components();
  std::vector<uint32_t> units;
  if (s.wide && comps == 1) {  // two vertices' words make a 64-bit word
    const uint32_t pair = b_.typeVector(scalarTypeId(s.element->scalar), 2);
    for (size_t j = 0; j + 1 < values.size(); j += 2)
      units.push_back(b_.value(spv::OpBitcast, s.unitType,
                               {b_.value(spv::OpCompositeConstruct, pair, {values[j], values[j + 1]})}));
  } else if (s.wide) {  // a vertex's words pair up: the lower-numbered word is the low half
    const uint32_t n = comps / 2;
    for (uint32_t value : values) {
      uint32_t words = b_.value(spv::OpBitcast, n == 1 ? s.unitType : b_.typeVector(s.unitType, n), {value});
      for (uint32_t c = 0; c < n; ++c)
        units.push_back(n == 1 ? words : b_.value(spv::OpCompositeExtract, s.unitType, {words, c}));
    }
  } else {
    for (uint32_t value : values)
      for (uint32_t c = 0; c < comps; ++c)
        units.push_back(comps == 1 ? value : b_.value(spv::OpCompositeExtract, s.unitType, {value, c}));
  }
  if (s.length == 1) return units;
  const uint32_t elementType = b_.typeVector(s.unitType, s.length);
  std::vector<uint32_t> elements;
  for (uint32_t m = 0; m < s.stores; ++m)
    elements.push_back(b_.value(spv::OpCompositeConstruct, elementType,
                                std::vector<uint32_t>(units.begin() + m * s.length, units.begin() + (m + 1) * s.length)));
  return elements;
}

}  // namespace cgvk
