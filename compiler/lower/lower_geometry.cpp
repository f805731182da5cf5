// The geometry wrapper (Cg 3.1, gp4gp and gp5gp): a `main` of the Geometry
// execution model that reads each AttribArray as an Input array of the
// primitive's vertices and runs the entry; emitVertex stores its arguments
// in the Output variables of their semantics and emits the vertex,
// restartStrip ends the strip.
#include "lower/lower_impl.h"

namespace cgvk {

namespace {

spv::ExecutionMode inputMode(InputPrimitive p) {
  switch (p) {
    case InputPrimitive::Point: return spv::ExecutionModeInputPoints;
    case InputPrimitive::Line: return spv::ExecutionModeInputLines;
    case InputPrimitive::LineAdj: return spv::ExecutionModeInputLinesAdjacency;
    case InputPrimitive::Triangle: return spv::ExecutionModeTriangles;
    case InputPrimitive::TriangleAdj: return spv::ExecutionModeInputTrianglesAdjacency;
  }
  return spv::ExecutionModeTriangles;
}

spv::ExecutionMode outputMode(OutputPrimitive p) {
  switch (p) {
    case OutputPrimitive::Point: return spv::ExecutionModeOutputPoints;
    case OutputPrimitive::Line: return spv::ExecutionModeOutputLineStrip;
    case OutputPrimitive::Triangle: return spv::ExecutionModeOutputTriangleStrip;
  }
  return spv::ExecutionModeOutputTriangleStrip;
}

}  // namespace

// The outputs, made before the entry is lowered: emitVertex, wherever the
// entry reaches it, stores to them.
void Lowerer::geometryOutputs(Reflection* refl) {
  uint32_t clipCount = 0;
  for (const InterfaceVar& v : iface_.outputs)
    if (v.builtin == "ClipDistance") clipCount = std::max(clipCount, static_cast<uint32_t>(v.semantic.back() - '0') + 1);
  uint32_t clipVar = 0;
  for (const InterfaceVar& v : iface_.outputs) {
    GeometryOutput out;
    out.storeType = outputStoreType(v);
    refl->outputs.push_back(reflectVarying(v));
    if (v.builtin == "ClipDistance") {
      if (!clipVar) {
        uint32_t at = b_.typeArray(typeId(out.storeType), clipCount);
        clipVar = b_.globalVariable(ptr(spv::StorageClassOutput, at), spv::StorageClassOutput);
        b_.name(clipVar, "out_clip");
        b_.decorate(clipVar, spv::DecorationBuiltIn, {static_cast<uint32_t>(spv::BuiltInClipDistance)});
        b_.capability(spv::CapabilityClipDistance);
        interfaceIds_.push_back(clipVar);
      }
      out.var = clipVar;
      out.clipIndex = v.semantic.back() - '0';
      geometryOutputs_.push_back(out);
      continue;
    }
    out.var = b_.globalVariable(ptr(spv::StorageClassOutput, typeId(out.storeType)), spv::StorageClassOutput);
    b_.name(out.var, "out_" + varName(v.path));
    if (v.builtin.empty()) {
      b_.decorate(out.var, spv::DecorationLocation, {static_cast<uint32_t>(v.location)});
      if (!v.type->isFloatLike()) b_.decorate(out.var, spv::DecorationFlat);
      else decorateInterpolation(out.var, v.interpolation);
    } else {
      b_.decorate(out.var, spv::DecorationBuiltIn, {static_cast<uint32_t>(builtinOf(v.builtin))});
      if (v.builtin == "ViewportIndex") b_.capability(spv::CapabilityMultiViewport);
    }
    interfaceIds_.push_back(out.var);
    geometryOutputs_.push_back(out);
  }
}

// An input's value: an AttribArray is an array of the primitive's vertices
// (a built-in's, Position a float4, converted element by element), a
// per-primitive built-in one int.
uint32_t Lowerer::geometryInput(const InterfaceVar& v) {
  const Type* element = v.type;
  if (v.builtin == "Position") element = types_.vector(ScalarKind::Float, 4);
  if (v.builtin == "PointSize") element = types_.scalar(ScalarKind::Float);
  if (v.builtin == "PrimitiveId" || v.builtin == "InvocationId") element = types_.scalar(ScalarKind::Int);
  const Type* stored = v.vertices ? types_.array(element, v.vertices) : element;
  uint32_t var = b_.globalVariable(ptr(spv::StorageClassInput, typeId(stored)), spv::StorageClassInput);
  b_.name(var, "in_" + varName(v.path));
  if (v.builtin.empty()) {
    b_.decorate(var, spv::DecorationLocation, {static_cast<uint32_t>(v.location)});
    decorateInterpolation(var, v.interpolation);
  } else {
    b_.decorate(var, spv::DecorationBuiltIn, {static_cast<uint32_t>(builtinOf(v.builtin))});
  }
  interfaceIds_.push_back(var);
  uint32_t value = b_.value(spv::OpLoad, typeId(stored), {var});
  if (element == v.type) return value;
  if (!v.vertices) return convertValue(value, element, v.type);
  std::vector<uint32_t> parts;
  for (uint32_t i = 0; i < v.vertices; ++i)
    parts.push_back(convertValue(b_.value(spv::OpCompositeExtract, typeId(element), {value, i}), element, v.type));
  return b_.value(spv::OpCompositeConstruct, typeId(types_.array(v.type, v.vertices)), parts);
}

void Lowerer::geometryWrapper(Reflection* refl) {
  uint32_t mainId = b_.id();
  b_.capability(spv::CapabilityGeometry);
  geometryOutputs(refl);
  b_.beginFunction(mainId, b_.typeVoid(), b_.typeFunction(b_.typeVoid(), {}));
  b_.name(mainId, "main");
  b_.label(b_.id());
  initStatics();
  std::map<int, std::map<std::vector<int>, uint32_t>> leaves;  // param -> field path -> value
  for (const InterfaceVar& v : iface_.inputs) {
    refl->inputs.push_back(reflectVarying(v));
    leaves[v.param][v.fieldPath] = geometryInput(v);
  }
  std::vector<uint32_t> inValues = entryArguments(leaves);
  std::vector<uint32_t> outVars;
  callEntry(inValues, &outVars);
  b_.op(spv::OpReturn);
  b_.endFunction();

  b_.entryPoint(spv::ExecutionModelGeometry, mainId, "main", interfaceIds_);
  b_.executionMode(mainId, inputMode(iface_.inputPrimitive));
  b_.executionMode(mainId, spv::ExecutionModeInvocations, {iface_.invocations});
  b_.executionMode(mainId, outputMode(iface_.outputPrimitive));
  b_.executionMode(mainId, spv::ExecutionModeOutputVertices, {iface_.maxVertices});
  refl->inputPrimitive = iface_.inputPrimitive;
  refl->outputPrimitive = iface_.outputPrimitive;
  refl->maxVertices = iface_.maxVertices;
  refl->invocations = iface_.invocations;
}

// emitVertex(v : SEMANTIC, ...): the arguments, all evaluated first, stored
// in their outputs (sema placed them), then the vertex emitted.
// restartStrip(): the strip ended.
uint32_t Lowerer::emitVertex(const Expr* e) {
  if (static_cast<BuiltinFn>(e->builtin) == BuiltinFn::RestartStrip) {
    b_.op(spv::OpEndPrimitive);
    return 0;
  }
  auto it = iface_.emitOutputs.find(e);
  if (it == iface_.emitOutputs.end() || it->second.size() != e->operands.size()) {
    diags_.internal(e->loc, "emitVertex call without placed outputs");
    failed_ = true;
    return 0;
  }
  std::vector<uint32_t> values;
  for (const ExprPtr& a : e->operands) values.push_back(expr(a.get()));
  for (size_t i = 0; i < values.size(); ++i) {
    const InterfaceVar& v = iface_.outputs[size_t(it->second[i])];
    const GeometryOutput& out = geometryOutputs_[size_t(it->second[i])];
    uint32_t stored = outputValue(values[i], e->operands[i]->type, v.builtin, out.storeType);
    uint32_t place = out.var;
    if (out.clipIndex >= 0)
      place = b_.value(spv::OpAccessChain, ptr(spv::StorageClassOutput, typeId(out.storeType)),
                       {out.var, b_.constInt(out.clipIndex)});
    b_.op(spv::OpStore, {place, stored});
  }
  b_.op(spv::OpEmitVertex);
  return 0;
}

}  // namespace cgvk
