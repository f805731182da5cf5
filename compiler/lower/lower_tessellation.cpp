// The tessellation wrappers (Cg 3.1, gp5tcp and gp5tep). A control program
// is a `main` of the TessellationControl execution model run once for each
// control point it writes (InvocationId, Cg's CONTROLPOINT_ID): it reads
// each AttribArray as an Input array of the patch's control points, any
// other varying as its own control point's element of one, runs the entry
// and stores its outputs at its control point of the Output arrays, the
// levels in TessLevelOuter and TessLevelInner and PATCHn in Patch
// variables. An evaluation program reads the same way (graphicsWrapper,
// with tessEvalInput) and writes what a vertex program writes; its words
// are its execution modes.
#include "lower/lower_impl.h"

namespace cgvk {

namespace {

bool levelBuiltin(const std::string& b) { return b == "TessLevelOuter" || b == "TessLevelInner"; }
bool perPatch(const InterfaceVar& v) { return v.semantic.rfind("PATCH", 0) == 0; }

spv::ExecutionMode domainMode(TessDomain d) {
  switch (d) {
    case TessDomain::Quads: return spv::ExecutionModeQuads;
    case TessDomain::Triangles: return spv::ExecutionModeTriangles;
    case TessDomain::Isolines: return spv::ExecutionModeIsolines;
  }
  return spv::ExecutionModeTriangles;
}

spv::ExecutionMode spacingMode(TessSpacing s) {
  switch (s) {
    case TessSpacing::Equal: return spv::ExecutionModeSpacingEqual;
    case TessSpacing::FractionalOdd: return spv::ExecutionModeSpacingFractionalOdd;
    case TessSpacing::FractionalEven: return spv::ExecutionModeSpacingFractionalEven;
  }
  return spv::ExecutionModeSpacingEqual;
}

}  // namespace

// A level built-in: float[4] (outer) or float[2] (inner), per patch.
uint32_t Lowerer::levelVariable(const InterfaceVar& v, spv::StorageClass sc) {
  const Type* ft = types_.scalar(ScalarKind::Float);
  uint32_t at = b_.typeArray(typeId(ft), v.builtin == "TessLevelOuter" ? 4 : 2);
  uint32_t var = b_.globalVariable(ptr(sc, at), sc);
  b_.name(var, (sc == spv::StorageClassOutput ? "out_" : "in_") + varName(v.path));
  b_.decorate(var, spv::DecorationBuiltIn, {static_cast<uint32_t>(builtinOf(v.builtin))});
  b_.decorate(var, spv::DecorationPatch);
  interfaceIds_.push_back(var);
  return var;
}

// A per-patch value (PATCHn): one Patch variable at its location.
uint32_t Lowerer::patchVariable(const InterfaceVar& v, spv::StorageClass sc, const Type* t) {
  uint32_t var = b_.globalVariable(ptr(sc, typeId(t)), sc);
  b_.name(var, (sc == spv::StorageClassOutput ? "out_" : "in_") + varName(v.path));
  b_.decorate(var, spv::DecorationLocation, {static_cast<uint32_t>(v.location)});
  b_.decorate(var, spv::DecorationPatch);
  interfaceIds_.push_back(var);
  return var;
}

// An evaluation program's input: its place in the patch (TessCoord, as
// many of u, v, w as the parameter has), the levels, a PATCHn value, or the
// control points' values (geometryInput: arrays of the patch).
uint32_t Lowerer::tessEvalInput(const InterfaceVar& v) {
  if (v.builtin == "TessCoord") {
    const Type* f3 = types_.vector(ScalarKind::Float, 3);
    uint32_t var = b_.globalVariable(ptr(spv::StorageClassInput, typeId(f3)), spv::StorageClassInput);
    b_.name(var, "in_" + varName(v.path));
    b_.decorate(var, spv::DecorationBuiltIn, {static_cast<uint32_t>(spv::BuiltInTessCoord)});
    interfaceIds_.push_back(var);
    return convertValue(b_.value(spv::OpLoad, typeId(f3), {var}), f3, v.type);
  }
  if (levelBuiltin(v.builtin)) {
    const Type* ft = types_.scalar(ScalarKind::Float);
    uint32_t var = levelVariable(v, spv::StorageClassInput);
    std::vector<uint32_t> parts;
    for (uint32_t i = 0; i < v.type->arraySize; ++i) {
      uint32_t p = b_.value(spv::OpAccessChain, ptr(spv::StorageClassInput, typeId(ft)), {var, b_.constInt(int32_t(i))});
      parts.push_back(convertValue(b_.value(spv::OpLoad, typeId(ft), {p}), ft, v.type->element));
    }
    return b_.value(spv::OpCompositeConstruct, typeId(v.type), parts);
  }
  if (perPatch(v)) {
    uint32_t var = patchVariable(v, spv::StorageClassInput, v.type);
    return b_.value(spv::OpLoad, typeId(v.type), {var});
  }
  return geometryInput(v);
}

void Lowerer::tessControlWrapper(Reflection* refl) {
  const FunctionDecl* entry = iface_.entry;
  const uint32_t points = iface_.outputControlPoints;
  const Type* it = types_.scalar(ScalarKind::Int);
  b_.capability(spv::CapabilityTessellation);
  uint32_t mainId = b_.id();
  b_.beginFunction(mainId, b_.typeVoid(), b_.typeFunction(b_.typeVoid(), {}));
  b_.name(mainId, "main");
  b_.label(b_.id());
  initStatics();
  uint32_t idVar = b_.globalVariable(ptr(spv::StorageClassInput, typeId(it)), spv::StorageClassInput);
  b_.name(idVar, "in_invocation");
  b_.decorate(idVar, spv::DecorationBuiltIn, {static_cast<uint32_t>(spv::BuiltInInvocationId)});
  interfaceIds_.push_back(idVar);
  const uint32_t id = b_.value(spv::OpLoad, typeId(it), {idVar});

  std::map<int, std::map<std::vector<int>, uint32_t>> leaves;  // param -> field path -> value
  for (const InterfaceVar& v : iface_.inputs) {
    refl->inputs.push_back(reflectVarying(v));
    uint32_t value = 0;
    if (v.builtin == "InvocationId") {
      value = convertValue(id, it, v.type);
    } else if (v.vertices || (!v.builtin.empty() && v.builtin != "Position" && v.builtin != "PointSize")) {
      value = geometryInput(v);
    } else {
      // This control point's value: its element of the patch's.
      InterfaceVar all = v;
      all.vertices = iface_.patchVertices;
      uint32_t patch = geometryInput(all);
      uint32_t at = b_.localVariable(ptr(spv::StorageClassFunction, typeId(types_.array(v.type, all.vertices))));
      b_.op(spv::OpStore, {at, patch});
      uint32_t p = b_.value(spv::OpAccessChain, ptr(spv::StorageClassFunction, typeId(v.type)), {at, id});
      value = b_.value(spv::OpLoad, typeId(v.type), {p});
    }
    leaves[v.param][v.fieldPath] = value;
  }
  std::vector<uint32_t> inValues = entryArguments(leaves);
  std::vector<uint32_t> outVars;
  uint32_t result = callEntry(inValues, &outVars);

  for (const InterfaceVar& v : iface_.outputs) {
    const Type* top = v.param >= 0 ? entry->params[size_t(v.param)]->type : entry->type;
    uint32_t value = v.param >= 0 ? b_.value(spv::OpLoad, typeId(top), {outVars[size_t(v.param)]}) : result;
    for (int f : v.fieldPath) {
      top = top->kind == TypeKind::Array ? top->element : top->fields[size_t(f)];
      value = b_.value(spv::OpCompositeExtract, typeId(top), {value, static_cast<uint32_t>(f)});
    }
    Varying r = reflectVarying(v);
    if (levelBuiltin(v.builtin)) {
      const Type* ft = types_.scalar(ScalarKind::Float);
      uint32_t var = levelVariable(v, spv::StorageClassOutput);
      for (uint32_t i = 0; i < v.type->arraySize; ++i) {
        uint32_t level = convertValue(b_.value(spv::OpCompositeExtract, typeId(v.type->element), {value, i}),
                                      v.type->element, ft);
        uint32_t p = b_.value(spv::OpAccessChain, ptr(spv::StorageClassOutput, typeId(ft)), {var, b_.constInt(int32_t(i))});
        b_.op(spv::OpStore, {p, level});
      }
      refl->outputs.push_back(r);
      continue;
    }
    if (perPatch(v)) {
      uint32_t var = patchVariable(v, spv::StorageClassOutput, v.type);
      b_.op(spv::OpStore, {var, value});
      refl->outputs.push_back(r);
      continue;
    }
    // This control point's element of the patch's outputs.
    const Type* storeType = outputStoreType(v);
    uint32_t stored = outputValue(value, v.type, v.builtin, storeType);
    uint32_t at = b_.typeArray(typeId(storeType), points);
    uint32_t var = b_.globalVariable(ptr(spv::StorageClassOutput, at), spv::StorageClassOutput);
    b_.name(var, "out_" + varName(v.path));
    if (v.builtin.empty()) b_.decorate(var, spv::DecorationLocation, {static_cast<uint32_t>(v.location)});
    else b_.decorate(var, spv::DecorationBuiltIn, {static_cast<uint32_t>(builtinOf(v.builtin))});
    interfaceIds_.push_back(var);
    uint32_t p = b_.value(spv::OpAccessChain, ptr(spv::StorageClassOutput, typeId(storeType)), {var, id});
    b_.op(spv::OpStore, {p, stored});
    r.vertices = points;
    refl->outputs.push_back(r);
  }
  b_.op(spv::OpReturn);
  b_.endFunction();
  b_.entryPoint(spv::ExecutionModelTessellationControl, mainId, "main", interfaceIds_);
  b_.executionMode(mainId, spv::ExecutionModeOutputVertices, {points});
  refl->patchVertices = iface_.patchVertices;
  refl->outputControlPoints = points;
}

// The evaluation program's execution modes, on graphicsWrapper's main.
void Lowerer::tessEvalModes(uint32_t mainId, Reflection* refl) {
  b_.capability(spv::CapabilityTessellation);
  b_.executionMode(mainId, domainMode(iface_.domain));
  b_.executionMode(mainId, spacingMode(iface_.spacing));
  b_.executionMode(mainId, iface_.order == TessOrder::Cw ? spv::ExecutionModeVertexOrderCw
                                                         : spv::ExecutionModeVertexOrderCcw);
  if (iface_.pointMode) b_.executionMode(mainId, spv::ExecutionModePointMode);
  refl->patchVertices = iface_.patchVertices;
  refl->domain = iface_.domain;
  refl->spacing = iface_.spacing;
  refl->order = iface_.order;
  refl->pointMode = iface_.pointMode;
}

}  // namespace cgvk
