// The entry wrapper: a `main` that reads the varyings, calls the Cg entry
// function (lowered like any other function) and writes its outputs, in one
// of three forms: a graphics shader, the same with transform-feedback
// capture, or a compute shader over buffers (batch mode, lower_compute.cpp).
#include "sema/opaque.h"
#include "lower/lower_impl.h"

namespace cgvk {

std::string varName(const std::string& path) {
  std::string s = path;
  for (char& c : s)
    if (c == '.' || c == '[' || c == ']') c = '_';
  return s;
}

Varying reflectVarying(const InterfaceVar& v) {
  Varying r;
  r.name = v.path;
  r.semantic = v.semantic;
  r.type = v.type->valueType();
  r.location = v.location;
  r.builtin = v.builtin;
  r.parameter = v.param;
  r.vertices = v.vertices;
  return r;
}

namespace {

}  // namespace

spv::BuiltIn builtinOf(const std::string& name) {
  static const std::pair<const char*, spv::BuiltIn> kBuiltins[] = {
      {"Position", spv::BuiltInPosition},       {"PointSize", spv::BuiltInPointSize},
      {"ClipDistance", spv::BuiltInClipDistance}, {"FragCoord", spv::BuiltInFragCoord},
      {"FrontFacing", spv::BuiltInFrontFacing}, {"FragDepth", spv::BuiltInFragDepth},
      {"PrimitiveId", spv::BuiltInPrimitiveId}, {"InvocationId", spv::BuiltInInvocationId},
      {"Layer", spv::BuiltInLayer},             {"ViewportIndex", spv::BuiltInViewportIndex},
      {"TessLevelOuter", spv::BuiltInTessLevelOuter}, {"TessLevelInner", spv::BuiltInTessLevelInner},
      {"TessCoord", spv::BuiltInTessCoord},
  };
  for (const auto& [n, b] : kBuiltins)
    if (name == n) return b;
  return spv::BuiltInFragDepth;
}

// The type an output is stored as: a built-in's own (Position a float4,
// PointSize, FragDepth and each ClipDistance a float, the geometry indices
// an int), else the varying's.
const Type* Lowerer::outputStoreType(const InterfaceVar& v) {
  if (v.builtin == "Position") return types_.vector(ScalarKind::Float, 4);
  if (v.builtin == "PointSize" || v.builtin == "FragDepth" || v.builtin == "ClipDistance")
    return types_.scalar(ScalarKind::Float);
  if (v.builtin == "PrimitiveId" || v.builtin == "Layer" || v.builtin == "ViewportIndex")
    return types_.scalar(ScalarKind::Int);
  return v.type;
}

// `value` of type `from` as an output of `storeType` stores it: converted,
// and a narrower position (float2 : POSITION) padded as attributes are,
// z = 0 and w = 1 (convertValue only smears or truncates).
uint32_t Lowerer::outputValue(uint32_t value, const Type* from, const std::string& builtin, const Type* storeType) {
  if (builtin != "Position" || from->kind == TypeKind::Matrix || from->components() >= 4)
    return convertValue(value, from, storeType);
  uint32_t n = from->components();
  const Type* ft = types_.scalar(ScalarKind::Float);
  const Type* narrow = n == 1 ? ft : types_.vector(ScalarKind::Float, n);
  std::vector<uint32_t> parts{convertValue(value, from, narrow)};
  for (uint32_t c = n; c < 4; ++c) parts.push_back(constant(ft, c == 3 ? 1 : 0));
  return b_.value(spv::OpCompositeConstruct, typeId(storeType), parts);
}

// The uniform block (binding 0, std140) and each Cg buffer's block (its
// binding, the register layout), members in the order sema placed them.
void Lowerer::buildBlock() {
  blockVars_.assign(iface_.buffers.size() + 1, 0);
  for (int block = -1; block < static_cast<int>(iface_.buffers.size()); ++block) {
    BlockLayout layout = block < 0 ? BlockLayout::Std140 : BlockLayout::Registers;
    std::vector<uint32_t> members;
    for (const UniformRoot& r : iface_.uniforms)
      if (r.buffer == block) members.push_back(blockTypeId(r.type, layout));
    if (members.empty()) continue;
    uint32_t st = b_.typeStruct(members);
    b_.name(st, block < 0 ? std::string("Uniforms") : iface_.buffers[size_t(block)].name);
    b_.decorate(st, spv::DecorationBlock);
    for (const UniformRoot& r : iface_.uniforms) {
      if (r.buffer != block) continue;
      b_.memberName(st, r.member, r.name);
      b_.memberDecorate(st, r.member, spv::DecorationOffset, {r.offset});
      const Type* t = r.type;
      while (t->kind == TypeKind::Array) t = t->element;
      if (nativeMatrix(t)) {  // other matrices are arrays of rows (blockTypeId gives their stride)
        b_.memberDecorate(st, r.member, spv::DecorationColMajor);  // columns of the stored form are Cg rows
        b_.memberDecorate(st, r.member, spv::DecorationMatrixStride, {16});
      }
      if (r.param < 0) blockMember_[r.var] = &r;
    }
    uint32_t var = b_.globalVariable(ptr(spv::StorageClassUniform, st), spv::StorageClassUniform);
    b_.name(var, block < 0 ? std::string("uniforms") : varName(iface_.buffers[size_t(block)].name));
    b_.decorate(var, spv::DecorationDescriptorSet, {0});
    b_.decorate(var, spv::DecorationBinding, {block < 0 ? 0u : iface_.buffers[size_t(block)].binding});
    blockVars_[size_t(block + 1)] = var;
  }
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
  for (const UniformRoot& r : uniformCopies_) b_.op(spv::OpStore, {vars_[r.var].pointer, load(uniformPlace(r))});
  for (const VarDecl* v : iface_.staticGlobals) {
    if (!holdsData(v->type)) continue;
    if (v->init && !constantStatics_.count(v))
      b_.op(spv::OpStore, {vars_[v].pointer, initList(v->init.get(), v->type)});
  }
  for (const auto& [v, s] : staticLocals_) b_.op(spv::OpStore, {s.place.pointer, s.init});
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
        leaves[pi][r.fieldPath] = load(uniformPlace(r));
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
  // A tessellation evaluation program writes what a vertex program writes.
  const bool tessEval = iface_.stage == Stage::TessEval;
  bool vertex = iface_.stage == Stage::Vertex || tessEval;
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
    Varying r = reflectVarying(v);
    refl->inputs.push_back(r);
    if (tessEval) {
      leaves[v.param][v.fieldPath] = tessEvalInput(v);
      continue;
    }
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
        else if (!vertex) decorateInterpolation(var, v.interpolation);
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
    Varying r = reflectVarying(v);
    const Type* storeType = outputStoreType(v);
    uint32_t stored = outputValue(value, v.type, v.builtin, storeType);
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
      else if (vertex) decorateInterpolation(var, v.interpolation);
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
  b_.entryPoint(tessEval ? spv::ExecutionModelTessellationEvaluation
                : vertex ? spv::ExecutionModelVertex
                         : spv::ExecutionModelFragment,
                mainId, "main", interfaceIds_);
  if (!vertex) b_.executionMode(mainId, spv::ExecutionModeOriginUpperLeft);
  if (tessEval) tessEvalModes(mainId, refl);
}

std::vector<uint32_t> Lowerer::run(Reflection* refl) {
  refl->stage = iface_.stage;
  refl->entry = iface_.entry->name;
  buildBlock();
  buildSamplers();
  resolveGlobalSamplers();
  makeStaticLocals();
  for (const VarDecl* v : iface_.staticGlobals) {
    if (!holdsData(v->type)) continue;
    LValue lv;
    lv.type = lv.resultType = v->type;
    lv.storage = spv::StorageClassPrivate;
    // A table (an array or struct) the program never writes starts with its
    // initializer where that is a constant, named as the table: optimized,
    // its loads become the constant (`const vec3 kTint[3]` in GLSL). The
    // others are set at the start of main (initStatics), where spirv-opt's
    // -O1 forwards a scalar's or vector's value into its uses.
    const bool table = v->type->kind == TypeKind::Array || v->type->kind == TypeKind::Struct;
    uint32_t init = table && v->init && !v->written ? constantInit(v->init.get(), v->type) : 0;
    if (init) {
      constantStatics_.insert(v);
      b_.name(init, v->name);
    }
    lv.pointer = b_.globalVariable(ptr(spv::StorageClassPrivate, typeId(v->type)), spv::StorageClassPrivate,
                                   init ? init : b_.constNull(typeId(v->type)));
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
  else if (iface_.stage == Stage::Geometry) geometryWrapper(refl);
  else if (iface_.stage == Stage::TessControl) tessControlWrapper(refl);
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
  for (const BufferBlock& b : iface_.buffers) refl->buffers.push_back({b.name, b.index, 0, b.binding, b.size});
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

// A varying's interpolation (Cg 3.1's qualifiers and semantic suffixes), on
// the fragment program's input where it takes effect and on the vertex
// program's output, which Vulkan lets match it.
void Lowerer::decorateInterpolation(uint32_t var, Interpolation how) {
  switch (how) {
    case Interpolation::Flat: b_.decorate(var, spv::DecorationFlat); break;
    case Interpolation::NoPerspective: b_.decorate(var, spv::DecorationNoPerspective); break;
    case Interpolation::Centroid: b_.decorate(var, spv::DecorationCentroid); break;
    case Interpolation::Default: break;
  }
}

}  // namespace cgvk
