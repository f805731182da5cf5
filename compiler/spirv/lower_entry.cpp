// The entry wrapper: a `main` that reads the varyings, calls the Cg entry
// function (lowered like any other function) and writes its outputs, in one
// of three forms: a graphics shader, the same with transform-feedback
// capture, or a compute shader over storage buffers (batch mode).
#include "sema/opaque.h"
#include "spirv/lower_impl.h"

namespace cgvk {

namespace {

std::string varName(const std::string& path) {
  std::string s = path;
  for (char& c : s)
    if (c == '.' || c == '[' || c == ']') c = '_';
  return s;
}

spv::BuiltIn builtinOf(const std::string& name) {
  if (name == "Position") return spv::BuiltInPosition;
  if (name == "PointSize") return spv::BuiltInPointSize;
  if (name == "ClipDistance") return spv::BuiltInClipDistance;
  if (name == "FragCoord") return spv::BuiltInFragCoord;
  if (name == "FrontFacing") return spv::BuiltInFrontFacing;
  return spv::BuiltInFragDepth;
}

// Compute batch mode streams: scalars and 2-vectors tightly, 3- and
// 4-vectors as 16-byte elements (vec4 loads are what memory systems serve best).
uint32_t streamComponents(const Type* t) { return t->components() == 3 ? 4 : t->components(); }

}  // namespace

void Lowerer::buildBlock() {
  if (iface_.uniforms.empty()) return;
  std::vector<uint32_t> members;
  for (const UniformRoot& r : iface_.uniforms) members.push_back(blockTypeId(r.type));
  uint32_t st = b_.typeStruct(members);
  b_.name(st, "Uniforms");
  b_.decorate(st, spv::DecorationBlock);
  for (const UniformRoot& r : iface_.uniforms) {
    b_.memberName(st, r.member, r.name);
    b_.memberDecorate(st, r.member, spv::DecorationOffset, {r.offset});
    const Type* t = r.type;
    while (t->kind == TypeKind::Array) t = t->element;
    if (nativeMatrix(t)) {  // other matrices are arrays of rows (blockTypeId gives their stride)
      b_.memberDecorate(st, r.member, spv::DecorationColMajor);  // columns of the stored form are Cg rows
      b_.memberDecorate(st, r.member, spv::DecorationMatrixStride, {16});
    }
    if (r.param < 0) blockMember_[r.var] = r.member;
  }
  blockVar_ = b_.globalVariable(ptr(spv::StorageClassUniform, st), spv::StorageClassUniform);
  b_.name(blockVar_, "uniforms");
  b_.decorate(blockVar_, spv::DecorationDescriptorSet, {0});
  b_.decorate(blockVar_, spv::DecorationBinding, {0});
}

void Lowerer::buildSamplers() {
  for (const SamplerBinding& s : iface_.samplers) {
    uint32_t v = b_.globalVariable(ptr(spv::StorageClassUniformConstant, samplerTypeId(s.type, s.var->shadowSampler)),
                                   spv::StorageClassUniformConstant);
    b_.name(v, varName(s.path));
    b_.decorate(v, spv::DecorationDescriptorSet, {0});
    b_.decorate(v, spv::DecorationBinding, {s.binding});
    if (s.fieldPath.empty()) samplerVars_[s.var] = v;
    bindingAt_[SamplerKey{s.var, s.fieldPath}] = v;
  }
}

void Lowerer::initStatics() {
  for (const UniformRoot& r : uniformCopies_) {
    uint32_t p = b_.value(spv::OpAccessChain, ptr(spv::StorageClassUniform, blockTypeId(r.var->type)),
                          {blockVar_, b_.constInt(static_cast<int32_t>(r.member))});
    b_.op(spv::OpStore, {vars_[r.var].pointer, loadBlock(p, r.var->type)});
  }
  for (const VarDecl* v : iface_.staticGlobals) {
    if (!holdsData(v->type)) continue;
    if (v->init) b_.op(spv::OpStore, {vars_[v].pointer, initList(v->init.get(), v->type)});
  }
}

uint32_t Lowerer::assembleInput(const Type* t, int param, std::vector<int>& path,
                                const std::map<std::vector<int>, uint32_t>& leaves) {
  if (auto it = leaves.find(path); it != leaves.end()) return it->second;  // a varying, or a uniform member
  if (!holdsData(t)) return placeholder(t);
  if (t->kind == TypeKind::Struct || t->kind == TypeKind::Array) {
    std::vector<uint32_t> parts;
    size_t n = t->kind == TypeKind::Struct ? t->fields.size() : t->arraySize;
    for (size_t i = 0; i < n; ++i) {
      path.push_back(static_cast<int>(i));
      parts.push_back(assembleInput(t->kind == TypeKind::Struct ? t->fields[i] : t->element, param, path, leaves));
      path.pop_back();
    }
    return b_.value(spv::OpCompositeConstruct, typeId(t), parts);
  }
  return b_.constNull(typeId(t));
}

// The entry's in-arguments, one per parameter (0 for pure outputs):
// varyings assembled from their leaves, uniforms read from the block,
// samplers by pointer.
std::vector<uint32_t> Lowerer::entryArguments(std::map<int, std::map<std::vector<int>, uint32_t>>& leaves) {
  const FunctionDecl* entry = iface_.entry;
  std::vector<uint32_t> inValues(entry->params.size(), 0);
  for (size_t i = 0; i < entry->params.size(); ++i) {
    const VarDecl* p = entry->params[i].get();
    int pi = static_cast<int>(i);
    if (p->type->kind == TypeKind::Sampler) {
      inValues[i] = samplerVars_.count(p) ? samplerVars_[p] : 0;
      continue;
    }
    // Uniform parameters, and the uniform members of connectors, come from the block.
    for (const UniformRoot& r : iface_.uniforms)
      if (r.param == pi)
        leaves[pi][r.fieldPath] = loadBlock(b_.value(spv::OpAccessChain, ptr(spv::StorageClassUniform, blockTypeId(r.type)),
                                                     {blockVar_, b_.constInt(static_cast<int32_t>(r.member))}),
                                            r.type);
    if (p->dir == ParamDir::Out) continue;
    std::vector<int> path;
    inValues[i] = assembleInput(p->type, pi, path, leaves[pi]);
  }
  return inValues;
}

// Calls the entry with `inValues` (one per parameter; 0 for pure outputs).
// Out and inout parameters get temporaries, returned in `outVars`.
uint32_t Lowerer::callEntry(const std::vector<uint32_t>& inValues, std::vector<uint32_t>* outVars) {
  const FunctionDecl* entry = iface_.entry;
  std::vector<uint32_t> args;
  outVars->assign(entry->params.size(), 0);
  for (size_t i = 0; i < entry->params.size(); ++i) {
    const VarDecl* p = entry->params[i].get();
    if (p->type->kind == TypeKind::Sampler || p->dir == ParamDir::In) {
      args.push_back(inValues[i]);
      continue;
    }
    uint32_t tmp = b_.localVariable(ptr(spv::StorageClassFunction, typeId(p->type)));
    if (p->dir == ParamDir::InOut) b_.op(spv::OpStore, {tmp, inValues[i]});
    (*outVars)[i] = tmp;
    args.push_back(tmp);
  }
  if (inlinable(entry)) return inlineBody(entry, args);
  args.insert(args.begin(), function(entry));
  return b_.value(spv::OpFunctionCall, typeId(entry->type), args);
}

void Lowerer::graphicsWrapper(Reflection* refl) {
  bool vertex = iface_.stage == Stage::Vertex;
  bool capture = vertex && opts_.vertexMode == VertexOutputMode::TransformFeedback;
  const FunctionDecl* entry = iface_.entry;
  uint32_t mainId = b_.id();
  b_.beginFunction(mainId, b_.typeVoid(), b_.typeFunction(b_.typeVoid(), {}));
  b_.name(mainId, "main");
  b_.label(b_.id());
  initStatics();

  // Inputs.
  std::map<int, std::map<std::vector<int>, uint32_t>> leaves;  // param -> field path -> value
  std::map<int32_t, uint32_t> inputAt;  // location -> variable: aliasing inputs of one type share it (sema checks)
  for (const InterfaceVar& v : iface_.inputs) {
    Varying r;
    r.name = v.path;
    r.semantic = v.semantic;
    r.type = v.type->valueType();
    r.location = v.location;
    r.builtin = v.builtin;
    r.parameter = v.param;
    refl->inputs.push_back(r);
    const Type* vt = v.type;
    const Type* storeType = vt;
    if (v.builtin == "FragCoord") storeType = types_.vector(ScalarKind::Float, 4);
    if (v.builtin == "FrontFacing") storeType = types_.scalar(ScalarKind::Bool);
    uint32_t var = 0;
    if (auto shared = inputAt.find(v.location); v.builtin.empty() && shared != inputAt.end()) {
      var = shared->second;
    } else {
      var = b_.globalVariable(ptr(spv::StorageClassInput, typeId(storeType)), spv::StorageClassInput);
      b_.name(var, "in_" + varName(v.path));
      if (v.builtin.empty()) {
        b_.decorate(var, spv::DecorationLocation, {static_cast<uint32_t>(v.location)});
        if (!vertex && !vt->isFloatLike()) b_.decorate(var, spv::DecorationFlat);
        inputAt[v.location] = var;
      } else {
        b_.decorate(var, spv::DecorationBuiltIn, {static_cast<uint32_t>(builtinOf(v.builtin))});
      }
      interfaceIds_.push_back(var);
    }
    uint32_t value = b_.value(spv::OpLoad, typeId(storeType), {var});
    if (v.builtin == "FrontFacing" && vt->scalar != ScalarKind::Bool) {
      // Cg's FACE is +1 for front faces and -1 for back faces.
      const Type* ft = types_.scalar(ScalarKind::Float);
      value = b_.value(spv::OpSelect, typeId(ft), {value, constant(ft, 1), constant(ft, -1)});
      value = convertValue(value, ft, vt);
    } else {
      value = convertValue(value, storeType, vt);
    }
    leaves[v.param][v.fieldPath] = value;
  }

  // Parameters: varyings assembled, uniforms read from the block, samplers by pointer.
  std::vector<uint32_t> inValues = entryArguments(leaves);
  std::vector<uint32_t> outVars;
  uint32_t result = callEntry(inValues, &outVars);

  // Outputs.
  uint32_t captureOffset = 0;
  std::vector<uint32_t> captured;
  uint32_t clipVar = 0;
  uint32_t clipBase = 0;  // capture offset of ClipDistance[0]
  uint32_t clipCount = 0;
  for (const InterfaceVar& v : iface_.outputs)
    if (v.builtin == "ClipDistance") clipCount = std::max(clipCount, static_cast<uint32_t>(v.semantic.back() - '0') + 1);
  for (const InterfaceVar& v : iface_.outputs) {
    // The value: a parameter's temporary or the result, down the field path.
    const Type* top = v.param >= 0 ? entry->params[v.param]->type : entry->type;
    uint32_t value = v.param >= 0 ? b_.value(spv::OpLoad, typeId(top), {outVars[v.param]}) : result;
    for (int f : v.fieldPath) {
      top = top->kind == TypeKind::Array ? top->element : top->fields[f];
      value = b_.value(spv::OpCompositeExtract, typeId(top), {value, static_cast<uint32_t>(f)});
    }
    Varying r;
    r.name = v.path;
    r.semantic = v.semantic;
    r.type = v.type->valueType();
    r.location = v.location;
    r.builtin = v.builtin;
    r.parameter = v.param;
    const Type* storeType = v.type;
    if (v.builtin == "Position") storeType = types_.vector(ScalarKind::Float, 4);
    if (v.builtin == "PointSize" || v.builtin == "FragDepth" || v.builtin == "ClipDistance")
      storeType = types_.scalar(ScalarKind::Float);
    uint32_t stored = convertValue(value, v.type, storeType);
    if (v.builtin == "Position" && v.type->kind != TypeKind::Matrix && v.type->components() < 4) {
      // A narrower position (float2 : POSITION) is padded as attributes are,
      // z = 0 and w = 1: convertValue only smears or truncates.
      uint32_t n = v.type->components();
      const Type* ft = types_.scalar(ScalarKind::Float);
      const Type* narrow = n == 1 ? ft : types_.vector(ScalarKind::Float, n);
      std::vector<uint32_t> parts{convertValue(value, v.type, narrow)};
      for (uint32_t c = n; c < 4; ++c) parts.push_back(constant(ft, c == 3 ? 1 : 0));
      stored = b_.value(spv::OpCompositeConstruct, typeId(storeType), parts);
    }
    if (v.builtin == "ClipDistance") {
      const Type* ft = types_.scalar(ScalarKind::Float);
      if (!clipVar) {
        uint32_t at = b_.typeArray(typeId(ft), clipCount);
        clipVar = b_.globalVariable(ptr(spv::StorageClassOutput, at), spv::StorageClassOutput);
        b_.name(clipVar, "out_clip");
        b_.decorate(clipVar, spv::DecorationBuiltIn, {static_cast<uint32_t>(spv::BuiltInClipDistance)});
        b_.capability(spv::CapabilityClipDistance);
        interfaceIds_.push_back(clipVar);
        if (capture) {
          b_.decorate(clipVar, spv::DecorationXfbBuffer, {0});
          b_.decorate(clipVar, spv::DecorationOffset, {captureOffset});
          captured.push_back(clipVar);
        }
        clipBase = captureOffset;
        captureOffset += 4 * clipCount;
      }
      uint32_t index = static_cast<uint32_t>(v.semantic.back() - '0');
      r.captureOffset = clipBase + 4 * index;
      uint32_t p = b_.value(spv::OpAccessChain, ptr(spv::StorageClassOutput, typeId(ft)), {clipVar, b_.constInt(static_cast<int32_t>(index))});
      b_.op(spv::OpStore, {p, stored});
      refl->outputs.push_back(r);
      continue;
    }
    uint32_t var = b_.globalVariable(ptr(spv::StorageClassOutput, typeId(storeType)), spv::StorageClassOutput);
    b_.name(var, "out_" + varName(v.path));
    if (v.builtin.empty()) {
      b_.decorate(var, spv::DecorationLocation, {static_cast<uint32_t>(v.location)});
      if (!v.type->isFloatLike() && vertex) b_.decorate(var, spv::DecorationFlat);
    } else {
      b_.decorate(var, spv::DecorationBuiltIn, {static_cast<uint32_t>(builtinOf(v.builtin))});
      if (v.builtin == "FragDepth") b_.executionMode(mainId, spv::ExecutionModeDepthReplacing);
    }
    if (capture) {
      b_.decorate(var, spv::DecorationXfbBuffer, {0});
      b_.decorate(var, spv::DecorationOffset, {captureOffset});
      captured.push_back(var);
      r.captureOffset = captureOffset;
      captureOffset += 4 * storeType->components();
    }
    interfaceIds_.push_back(var);
    b_.op(spv::OpStore, {var, stored});
    refl->outputs.push_back(r);
  }
  b_.op(spv::OpReturn);
  b_.endFunction();

  if (capture) {
    b_.capability(spv::CapabilityTransformFeedback);
    b_.executionMode(mainId, spv::ExecutionModeXfb);
    refl->captureStride = captureOffset;
    // Every captured output shares buffer 0 and its stride.
    for (uint32_t id : captured) b_.decorate(id, spv::DecorationXfbStride, {captureOffset});
  }
  b_.entryPoint(vertex ? spv::ExecutionModelVertex : spv::ExecutionModelFragment, mainId, "main", interfaceIds_);
  if (!vertex) b_.executionMode(mainId, spv::ExecutionModeOriginUpperLeft);
}

void Lowerer::computeWrapper(Reflection* refl) {
  const FunctionDecl* entry = iface_.entry;
  for (const auto* list : {&iface_.inputs, &iface_.outputs})
    for (const InterfaceVar& v : *list)
      if (v.type->kind == TypeKind::Matrix) {
        diags_.report(DiagId::UnsupportedFeature, v.loc,
                      "matrix varying '" + v.path + "' is not supported in compute batch mode; use the graphics path", 1);
        failed_ = true;
        return;
      }
  uint32_t uintT = b_.typeInt(false);
  uint32_t mainId = b_.id();
  uint32_t binding = 1;
  auto makeStream = [&](const InterfaceVar& v, bool output, Varying* r) {
    uint32_t comps = streamComponents(v.type);
    const Type* et = comps == 1 ? types_.scalar(v.type->isFloatLike() ? ScalarKind::Float : v.type->scalar)
                                : types_.vector(v.type->isFloatLike() ? ScalarKind::Float : v.type->scalar, comps);
    uint32_t elem = typeId(et);
    if (!output) {
      // Inputs are uniform texel buffers (R32[G32[B32A32]] of the stream's
      // scalar): drivers fetch texels with vector gathers, where a storage
      // buffer read can cost a loop over the lanes (lavapipe).
      uint32_t image = b_.typeImage(spv::DimBuffer, false, false, scalarTypeId(et->scalar));
      uint32_t var = b_.globalVariable(ptr(spv::StorageClassUniformConstant, b_.typeSampledImage(image)),
                                       spv::StorageClassUniformConstant);
      b_.name(var, "in_" + varName(v.path));
      b_.decorate(var, spv::DecorationDescriptorSet, {0});
      b_.decorate(var, spv::DecorationBinding, {binding});
      r->computeBinding = static_cast<int32_t>(binding++);
      r->computeStride = 4 * comps;
      return std::make_pair(var, et);
    }
    uint32_t arr = b_.typeRuntimeArray(elem);
    b_.decorate(arr, spv::DecorationArrayStride, {4 * comps});
    uint32_t st = b_.typeStruct({arr});
    // SPIR-V 1.0 storage buffers: Uniform storage with BufferBlock.
    b_.decorate(st, spv::DecorationBufferBlock);
    b_.memberDecorate(st, 0, spv::DecorationOffset, {0});
    if (!output) b_.memberDecorate(st, 0, spv::DecorationNonWritable);
    uint32_t var = b_.globalVariable(ptr(spv::StorageClassUniform, st), spv::StorageClassUniform);
    b_.name(var, std::string(output ? "out_" : "in_") + varName(v.path));
    b_.decorate(var, spv::DecorationDescriptorSet, {0});
    b_.decorate(var, spv::DecorationBinding, {binding});
    r->computeBinding = static_cast<int32_t>(binding++);
    r->computeStride = 4 * comps;
    return std::make_pair(var, et);
  };

  // Declare the streams before the function body (module-scope variables).
  std::vector<std::pair<uint32_t, const Type*>> inStreams, outStreams;
  for (const InterfaceVar& v : iface_.inputs) {
    Varying r;
    r.name = v.path, r.semantic = v.semantic, r.type = v.type->valueType(), r.location = v.location;
    r.parameter = v.param;
    inStreams.push_back(makeStream(v, false, &r));
    refl->inputs.push_back(r);
  }
  for (const InterfaceVar& v : iface_.outputs) {
    Varying r;
    r.name = v.path, r.semantic = v.semantic, r.type = v.type->valueType(), r.location = v.location, r.builtin = v.builtin;
    r.parameter = v.param;
    outStreams.push_back(makeStream(v, true, &r));
    refl->outputs.push_back(r);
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
  uint32_t count = b_.value(spv::OpLoad, uintT,
                            {b_.value(spv::OpAccessChain, ptr(spv::StorageClassPushConstant, uintT), {pc, b_.constInt(0)})});
  // An invocation past the end (the last workgroup's) runs the last vertex
  // again and stores nothing: only the stores are behind the branch.
  // llvmpipe runs every instruction of a branch that may diverge under the
  // lanes' mask, C6E3v's matrix product too (8 ms instead of 5.3 for 1M
  // vertices); the run never dispatches for 0 vertices.
  uint32_t inRange = b_.value(spv::OpULessThan, b_.typeBool(), {gid, count});
  uint32_t last = b_.value(spv::OpISub, uintT, {count, b_.constUint(1)});
  uint32_t vertex = b_.value(spv::OpSelect, uintT, {inRange, gid, last});
  initStatics();
  uint32_t vertexInt = b_.value(spv::OpBitcast, b_.typeInt(true), {vertex});

  std::map<int, std::map<std::vector<int>, uint32_t>> leaves;
  for (size_t k = 0; k < iface_.inputs.size(); ++k) {
    const InterfaceVar& v = iface_.inputs[k];
    auto [var, et] = inStreams[k];
    uint32_t scalarT = scalarTypeId(et->scalar);
    uint32_t image = b_.typeImage(spv::DimBuffer, false, false, scalarT);
    uint32_t texels = b_.value(spv::OpImage, image, {b_.value(spv::OpLoad, b_.typeSampledImage(image), {var})});
    uint32_t value = b_.value(spv::OpImageFetch, b_.typeVector(scalarT, 4), {texels, vertexInt});
    if (et->components() == 1) value = b_.value(spv::OpCompositeExtract, scalarT, {value, 0});
    else if (et->components() == 2) value = b_.value(spv::OpVectorShuffle, typeId(et), {value, value, 0, 1});
    leaves[v.param][v.fieldPath] = convertValue(value, et, types_.withScalar(v.type, et->scalar));
    leaves[v.param][v.fieldPath] = convertValue(leaves[v.param][v.fieldPath], types_.withScalar(v.type, et->scalar), v.type);
  }
  std::vector<uint32_t> inValues = entryArguments(leaves);
  std::vector<uint32_t> outVars;
  uint32_t result = callEntry(inValues, &outVars);
  std::vector<uint32_t> stored;  // each output stream's element
  for (size_t k = 0; k < iface_.outputs.size(); ++k) {
    const InterfaceVar& v = iface_.outputs[k];
    const Type* top = v.param >= 0 ? entry->params[v.param]->type : entry->type;
    uint32_t value = v.param >= 0 ? b_.value(spv::OpLoad, typeId(top), {outVars[v.param]}) : result;
    for (int f : v.fieldPath) {
      top = top->kind == TypeKind::Array ? top->element : top->fields[f];
      value = b_.value(spv::OpCompositeExtract, typeId(top), {value, static_cast<uint32_t>(f)});
    }
    auto [var, et] = outStreams[k];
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
  uint32_t store = b_.id(), merge = b_.id();
  b_.op(spv::OpSelectionMerge, {merge, 0});
  b_.op(spv::OpBranchConditional, {inRange, store, merge});
  b_.label(store);
  for (size_t k = 0; k < outStreams.size(); ++k) {
    auto [var, et] = outStreams[k];
    uint32_t p = b_.value(spv::OpAccessChain, ptr(spv::StorageClassUniform, typeId(et)), {var, b_.constInt(0), gid});
    b_.op(spv::OpStore, {p, stored[k]});
  }
  b_.op(spv::OpBranch, {merge});
  b_.label(merge);
  b_.op(spv::OpReturn);
  b_.endFunction();
  b_.entryPoint(spv::ExecutionModelGLCompute, mainId, "main", interfaceIds_);
  b_.executionMode(mainId, spv::ExecutionModeLocalSize, {opts_.computeLocalSize, 1, 1});
  refl->computeLocalSize = opts_.computeLocalSize;
  refl->computeCountOffset = 0;
}

std::vector<uint32_t> Lowerer::run(Reflection* refl) {
  refl->stage = iface_.stage;
  refl->entry = iface_.entry->name;
  buildBlock();
  buildSamplers();
  resolveGlobalSamplers();
  for (const VarDecl* v : iface_.staticGlobals) {
    if (!holdsData(v->type)) continue;
    LValue lv;
    lv.type = lv.resultType = v->type;
    lv.storage = spv::StorageClassPrivate;
    lv.pointer = b_.globalVariable(ptr(spv::StorageClassPrivate, typeId(v->type)), spv::StorageClassPrivate,
                                   b_.constNull(typeId(v->type)));
    b_.name(lv.pointer, v->name);
    vars_[v] = lv;
  }
  // Global uniforms the program writes get a private copy, filled from the
  // block at the start of main (initStatics).
  for (const UniformRoot& r : iface_.uniforms) {
    if (r.param >= 0 || !r.var->written) continue;
    LValue lv;
    lv.type = lv.resultType = r.var->type;
    lv.storage = spv::StorageClassPrivate;
    lv.pointer = b_.globalVariable(ptr(spv::StorageClassPrivate, typeId(r.var->type)), spv::StorageClassPrivate);
    b_.name(lv.pointer, std::string(r.var->name) + "_copy");
    vars_[r.var] = lv;
    uniformCopies_.push_back(r);
  }
  bool compute = iface_.stage == Stage::Vertex && opts_.vertexMode == VertexOutputMode::Compute;
  if (compute) computeWrapper(refl);
  else graphicsWrapper(refl);
  while (!pendingFns_.empty() && !failed_) {
    const FunctionDecl* f = pendingFns_.front();
    pendingFns_.pop_front();
    lowerFunction(f, fnIds_[f]);
  }
  refl->uniformSet = 0;
  refl->uniformBinding = 0;
  refl->uniformBlockSize = iface_.blockSize;
  refl->uniforms = iface_.uniformLeaves;
  for (const SamplerBinding& s : iface_.samplers) {
    Sampler r;
    r.path = s.path;
    r.dim = s.type->dim;
    r.parameter = s.param;
    r.shadow = s.var->shadowSampler;
    r.set = 0;
    r.binding = s.binding;
    refl->samplers.push_back(r);
  }
  if (failed_) return {};
  return b_.finish();
}

std::vector<uint32_t> lower(const TranslationUnit& tu, const EntryInterface& iface, TypeTable& types,
                            const LowerOptions& options, DiagList& diags, Reflection* reflection) {
  return Lowerer(tu, iface, types, options, diags).run(reflection);
}

}  // namespace cgvk
