// Parameters: the tree rebuilt from the reflection's leaf paths, lookup by
// name, traversal, and what each parameter reports about itself.
//
// The reflection lists leaves only ("light.eyePosition", "lights[1].color",
// "IN.position", an array leaf "weights"); the structs and arrays that
// contain them are made here from the paths, in the order their first leaf
// appears, so cgGetFirstStructParameter and cgGetArrayParameter can walk them.
#include <cctype>

#include "capi/state.h"

namespace cgvk::capi {
namespace {

// One step of a path: a member name, or an array index.
struct Step {
  std::string name;  // empty for an index
  int index = -1;
};

std::vector<Step> splitPath(const std::string& path) {
  std::vector<Step> steps;
  size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
    } else if (path[i] == '[') {
      size_t close = path.find(']', i);
      if (close == std::string::npos) break;
      steps.push_back({"", std::stoi(path.substr(i + 1, close - i - 1))});
      i = close + 1;
    } else {
      size_t end = path.find_first_of(".[", i);
      if (end == std::string::npos) end = path.size();
      steps.push_back({path.substr(i, end - i), -1});
      i = end;
    }
  }
  return steps;
}

class TreeBuilder {
 public:
  explicit TreeBuilder(Program& p) : p_(p) {}

  // The node called `name` under `parent`, made with `shape` if new.
  Param* node(Param* parent, const std::string& name, Param::Shape shape) {
    std::vector<Param*>& siblings = parent ? parent->children : p_.roots;
    for (Param* s : siblings)
      if (s->name == name) return s;
    auto param = std::make_unique<Param>();
    param->program = &p_;
    param->parent = parent;
    param->name = name;
    param->shape = shape;
    param->handle = registerObject(Kind::Parameter, param.get());
    siblings.push_back(param.get());
    p_.params.push_back(std::move(param));
    return siblings.back();
  }

  // The leaf at `path`, with the structs and arrays above it.
  Param* leaf(const std::string& path) {
    std::vector<Step> steps = splitPath(path);
    Param* at = nullptr;
    std::string name;
    for (size_t i = 0; i < steps.size(); ++i) {
      name += steps[i].index >= 0 ? "[" + std::to_string(steps[i].index) + "]" : (i ? "." : "") + steps[i].name;
      Param::Shape shape = i + 1 == steps.size()      ? Param::Shape::Leaf
                           : steps[i + 1].index >= 0 ? Param::Shape::Array
                                                     : Param::Shape::Struct;
      at = node(at, name, shape);
    }
    return at;
  }

 private:
  Program& p_;
};

void collectLeaves(Program& p, Param* param) {
  if (param->shape == Param::Shape::Leaf) {
    param->ordinal = static_cast<int>(p.leaves.size());
    p.leaves.push_back(param);
  }
  for (Param* child : param->children) collectLeaves(p, child);
}

Param* firstLeaf(Param* param) {
  while (param && param->shape != Param::Shape::Leaf) param = param->children.empty() ? nullptr : param->children[0];
  return param;
}

std::vector<Param*>& siblingsOf(Param* param) {
  return param->parent ? param->parent->children : param->program->roots;
}

CGenum directionOf(const Param* param) {
  if (param->shape != Param::Shape::Leaf) {
    CGenum all = CG_UNKNOWN;
    for (const Param* c : param->children) {
      CGenum d = directionOf(c);
      all = all == CG_UNKNOWN || all == d ? d : CG_MIXED;
    }
    return all;
  }
  if (param->input >= 0 && param->output >= 0) return CG_INOUT;
  return param->output >= 0 ? CG_OUT : CG_IN;
}

CGenum variabilityOf(const Param* param) {
  const Param* leaf = firstLeaf(const_cast<Param*>(param));
  if (!leaf) return CG_UNKNOWN;
  return leaf->role == Param::Role::Varying ? CG_VARYING : CG_UNIFORM;
}

// Arrays nested directly in arrays are the dimensions of one array.
int dimensionOf(const Param* param) {
  int d = 0;
  while (param && param->shape == Param::Shape::Array) {
    ++d;
    param = param->children.empty() ? nullptr : param->children[0];
  }
  return d;
}

// Rows or columns of a leaf; a sampler counts as one value, an aggregate as none.
int leafShape(const Param* q, bool rows) {
  if (q->shape != Param::Shape::Leaf) return 0;
  if (q->role == Param::Role::Sampler) return 1;
  return static_cast<int>(rows ? q->type.rows : q->type.columns);
}

Param* findByName(Program& p, const std::string& name) {
  for (const auto& param : p.params)
    if (param->name == name) return param.get();
  return nullptr;
}

// The first of `list` (the program's roots or its leaves) in `name_space`.
// cgvk has no context-wide (shared) parameters: CG_GLOBAL holds none.
CGparameter firstParameter(CGprogram program, CGenum name_space, std::vector<Param*> Program::*list) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  if (!p) return nullptr;
  if (name_space != CG_PROGRAM && name_space != CG_GLOBAL) {
    setError(CG_INVALID_ENUMERANT_ERROR, "the name space must be CG_PROGRAM or CG_GLOBAL", p->context);
    return nullptr;
  }
  if (name_space == CG_GLOBAL || !ensureCompiled(*p) || (p->*list).empty()) return nullptr;
  return toHandle((p->*list).front());
}

}  // namespace

void buildParams(Program& p) {
  TreeBuilder tree(p);
  const Reflection& r = p.reflection();
  for (size_t i = 0; i < r.inputs.size(); ++i) {
    Param* leaf = tree.leaf(r.inputs[i].name);
    leaf->role = Param::Role::Varying;
    leaf->type = r.inputs[i].type;
    leaf->semantic = r.inputs[i].semantic;
    leaf->input = static_cast<int>(i);
  }
  for (size_t i = 0; i < r.outputs.size(); ++i) {
    Param* leaf = tree.leaf(r.outputs[i].name);  // an inout parameter meets its input here
    leaf->role = Param::Role::Varying;
    leaf->type = r.outputs[i].type;
    if (leaf->semantic.empty()) leaf->semantic = r.outputs[i].semantic;
    leaf->output = static_cast<int>(i);
  }
  p.values.assign(r.uniforms.size(), {});
  p.valueStamps.assign(r.uniforms.size(), 0);
  p.textures.assign(r.samplers.size(), {});
  for (size_t i = 0; i < r.uniforms.size(); ++i) {
    const UniformMember& m = r.uniforms[i];
    Param* leaf = tree.leaf(m.path);
    std::vector<double>& values = p.values[i];
    values.assign(size_t(std::max<uint32_t>(m.arraySize, 1)) * m.type.components(), 0.0);
    for (size_t k = 0; k < values.size() && k < m.defaultValue.size(); ++k) values[k] = m.defaultValue[k];
    if (m.arraySize == 0) {
      leaf->role = Param::Role::Uniform;
      leaf->type = m.type;
      leaf->uniform = static_cast<int>(i);
      continue;
    }
    // An array of scalars, vectors or matrices is one leaf in the
    // reflection; in the Cg API its elements are the leaves.
    leaf->shape = Param::Shape::Array;
    for (uint32_t e = 0; e < m.arraySize; ++e) {
      Param* element = tree.node(leaf, m.path + "[" + std::to_string(e) + "]", Param::Shape::Leaf);
      element->role = Param::Role::Uniform;
      element->type = m.type;
      element->uniform = static_cast<int>(i);
      element->element = static_cast<int>(e);
    }
  }
  for (size_t i = 0; i < r.samplers.size(); ++i) {
    Param* leaf = tree.leaf(r.samplers[i].path);
    leaf->role = Param::Role::Sampler;
    leaf->sampler = static_cast<int>(i);
  }
  for (Param* root : p.roots) collectLeaves(p, root);
}

void dropParams(Program& p) {
  for (const auto& param : p.params) unregisterObject(param->handle);
  p.params.clear();
  p.roots.clear();
  p.leaves.clear();
}

}  // namespace cgvk::capi

using namespace cgvk;
using namespace cgvk::capi;

extern "C" {

CGparameter cgGetNamedParameter(CGprogram program, const char* name) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  if (!p) return nullptr;
  if (!name) {
    setError(CG_INVALID_PARAMETER_ERROR, "the name is NULL", p->context);
    return nullptr;
  }
  if (!ensureCompiled(*p)) return nullptr;
  // A combined program: the first domain in draw order that declares it.
  for (Stage stage : {Stage::Vertex, Stage::TessControl, Stage::TessEval, Stage::Geometry, Stage::Fragment})
    if (Program* d = p->isCombined() ? domainOf(*p, stage) : nullptr)
      if (Param* q = findByName(*d, name)) return toHandle(q);
  return toHandle(findByName(*p, name));  // NULL for an unknown name, with no error (NVIDIA's behaviour)
}

CGparameter cgGetNamedSubParameter(CGparameter param, const char* name) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q || !name) return nullptr;
  std::string path = q->name + (name[0] == '[' ? "" : ".") + name;
  return toHandle(findByName(*q->program, path));
}

CGparameter cgGetNamedStructParameter(CGparameter param, const char* name) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return nullptr;
  if (q->shape != Param::Shape::Struct || !name) {
    setError(CG_INVALID_PARAMETER_ERROR, q->name + " is not a struct", q->program->context);
    return nullptr;
  }
  for (Param* c : q->children)
    if (c->name == q->name + "." + name) return toHandle(c);
  return nullptr;
}

CGparameter cgGetFirstParameter(CGprogram program, CGenum name_space) {
  return firstParameter(program, name_space, &Program::roots);
}

CGparameter cgGetNextParameter(CGparameter current) {
  Guard g(apiMutex());
  Param* q = findParam(current);
  if (!q) return nullptr;
  std::vector<Param*>& s = siblingsOf(q);
  for (size_t i = 0; i + 1 < s.size(); ++i)
    if (s[i] == q) return toHandle(s[i + 1]);
  return nullptr;
}

CGparameter cgGetFirstLeafParameter(CGprogram program, CGenum name_space) {
  return firstParameter(program, name_space, &Program::leaves);
}

CGparameter cgGetNextLeafParameter(CGparameter current) {
  Guard g(apiMutex());
  Param* q = findParam(current);
  if (!q) return nullptr;
  if (q->shape != Param::Shape::Leaf) {
    setError(CG_INVALID_PARAMETER_ERROR, q->name + " is not a leaf parameter", q->program->context);
    return nullptr;
  }
  size_t next = size_t(q->ordinal) + 1;
  return next < q->program->leaves.size() ? toHandle(q->program->leaves[next]) : nullptr;
}

CGparameter cgGetFirstStructParameter(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return nullptr;
  if (q->shape != Param::Shape::Struct) {
    setError(CG_INVALID_PARAMETER_ERROR, q->name + " is not a struct", q->program->context);
    return nullptr;
  }
  return q->children.empty() ? nullptr : toHandle(q->children.front());
}

CGparameter cgGetArrayParameter(CGparameter aparam, int index) {
  Guard g(apiMutex());
  Param* q = findParam(aparam);
  if (!q) return nullptr;
  if (q->shape != Param::Shape::Array) {
    setError(CG_ARRAY_PARAM_ERROR, q->name + " is not an array", q->program->context);
    return nullptr;
  }
  if (index < 0 || size_t(index) >= q->children.size()) {
    setError(CG_OUT_OF_ARRAY_BOUNDS_ERROR,
             "index " + std::to_string(index) + " of " + q->name + "[" + std::to_string(q->children.size()) + "]",
             q->program->context);
    return nullptr;
  }
  return toHandle(q->children[size_t(index)]);
}

int cgGetArrayDimension(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return 0;
  if (q->shape != Param::Shape::Array) {
    setError(CG_ARRAY_PARAM_ERROR, q->name + " is not an array", q->program->context);
    return 0;
  }
  return dimensionOf(q);
}

int cgGetArraySize(CGparameter param, int dimension) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return 0;
  if (q->shape != Param::Shape::Array) {
    setError(CG_ARRAY_PARAM_ERROR, q->name + " is not an array", q->program->context);
    return 0;
  }
  if (dimension < 0 || dimension >= dimensionOf(q)) {
    setError(CG_INVALID_DIMENSION_ERROR, q->name + " has " + std::to_string(dimensionOf(q)) + " dimension(s)",
             q->program->context);
    return 0;
  }
  for (int d = 0; d < dimension; ++d) q = q->children[0];
  return static_cast<int>(q->children.size());
}

int cgGetArrayTotalSize(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q || q->shape != Param::Shape::Array) return 0;
  int total = 1;
  for (; q && q->shape == Param::Shape::Array; q = q->children.empty() ? nullptr : q->children[0])
    total *= static_cast<int>(q->children.size());
  return total;
}

CGbool cgIsParameter(CGparameter param) {
  Guard g(apiMutex());
  return peek(reinterpret_cast<uintptr_t>(param), Kind::Parameter) ? CG_TRUE : CG_FALSE;
}

CGprogram cgGetParameterProgram(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  return q ? toHandle(q->program) : nullptr;
}

CGcontext cgGetParameterContext(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  return q ? toHandle(q->program->context) : nullptr;
}

const char* cgGetParameterName(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  return q ? q->name.c_str() : nullptr;
}

const char* cgGetParameterSemantic(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  return q ? q->semantic.c_str() : nullptr;
}

CGtype cgGetParameterType(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  return q ? q->cgType() : CG_UNKNOWN_TYPE;
}

CGtype cgGetParameterBaseType(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return CG_UNKNOWN_TYPE;
  if (q->shape == Param::Shape::Struct) return CG_STRUCT;
  Param* leaf = firstLeaf(q);
  if (!leaf || leaf->role == Param::Role::Sampler) return leaf ? leaf->cgType() : CG_UNKNOWN_TYPE;
  ValueType scalar = leaf->type;
  scalar.rows = scalar.columns = 1;
  scalar.matrix = false;
  scalar.name = scalarName(scalar.scalar);
  return typeOf(scalar);
}

CGparameterclass cgGetParameterClass(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return CG_PARAMETERCLASS_UNKNOWN;
  if (q->shape == Param::Shape::Struct) return CG_PARAMETERCLASS_STRUCT;
  if (q->shape == Param::Shape::Array) return CG_PARAMETERCLASS_ARRAY;
  if (q->role == Param::Role::Sampler) return CG_PARAMETERCLASS_SAMPLER;
  if (q->type.matrix) return CG_PARAMETERCLASS_MATRIX;
  // float1 is a vector of one, float a scalar.
  bool oneVector = !q->type.name.empty() && q->type.name.back() == '1';
  return q->type.columns > 1 || oneVector ? CG_PARAMETERCLASS_VECTOR : CG_PARAMETERCLASS_SCALAR;
}

int cgGetParameterRows(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  return q ? leafShape(q, true) : 0;
}

int cgGetParameterColumns(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  return q ? leafShape(q, false) : 0;
}

CGenum cgGetParameterVariability(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  return q ? variabilityOf(q) : CG_ERROR;
}

CGenum cgGetParameterDirection(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  return q ? directionOf(q) : CG_ERROR;
}

CGresource cgGetParameterResource(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return CG_UNDEFINED;
  switch (q->shape == Param::Shape::Leaf ? q->role : Param::Role::Aggregate) {
    case Param::Role::Varying: return resourceOfSemantic(q->semantic);
    case Param::Role::Uniform: return CG_C;
    case Param::Role::Sampler: {
      uint32_t binding = q->program->reflection().samplers[size_t(q->sampler)].binding;
      return binding < 16 ? static_cast<CGresource>(CG_TEXUNIT0 + int(binding)) : CG_UNDEFINED;
    }
    case Param::Role::Aggregate: break;
  }
  setError(CG_INVALID_PARAMETER_ERROR, q->name + " is a struct or array; its leaves have resources",
           q->program->context);
  return CG_UNDEFINED;
}

unsigned long cgGetParameterResourceIndex(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return 0;
  if (q->shape != Param::Shape::Leaf) {
    setError(CG_INVALID_PARAMETER_ERROR, q->name + " is not a leaf parameter", q->program->context);
    return 0;
  }
  const Reflection& r = q->program->reflection();
  if (q->role == Param::Role::Sampler) return r.samplers[size_t(q->sampler)].binding;
  if (q->role == Param::Role::Uniform) {
    // The 16-byte slot of the uniform block, as a constant register number.
    const UniformMember& m = r.uniforms[size_t(q->uniform)];
    return (m.offset + uint32_t(std::max(q->element, 0)) * m.arrayStride) / 16;
  }
  size_t digits = q->semantic.find_last_not_of("0123456789") + 1;
  return digits < q->semantic.size() ? std::stoul(q->semantic.substr(digits)) : 0;
}

CGbool cgIsParameterReferenced(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return CG_FALSE;
  if (q->shape != Param::Shape::Leaf) {
    for (Param* c : q->children)
      if (cgIsParameterReferenced(toHandle(c))) return CG_TRUE;
    return CG_FALSE;
  }
  if (q->role == Param::Role::Uniform) return q->program->reflection().uniforms[size_t(q->uniform)].referenced;
  return CG_TRUE;
}

int cgGetParameterOrdinalNumber(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  Param* leaf = q ? firstLeaf(q) : nullptr;
  return leaf ? leaf->ordinal : 0;
}

const char* cgGetTypeString(CGtype type) { return typeString(type); }
CGtype cgGetType(const char* type_string) { return typeFromString(type_string); }
const char* cgGetResourceString(CGresource resource) { return resourceString(resource); }
CGresource cgGetResource(const char* resource_string) { return resourceFromString(resource_string); }

const char* cgGetEnumString(CGenum en) {
  static const char* const kNames[] = {
      "CG_UNKNOWN", "CG_IN", "CG_OUT", "CG_INOUT", "CG_MIXED", "CG_VARYING", "CG_UNIFORM", "CG_CONSTANT",
      "CG_PROGRAM_SOURCE", "CG_PROGRAM_ENTRY", "CG_COMPILED_PROGRAM", "CG_PROGRAM_PROFILE", "CG_GLOBAL",
      "CG_PROGRAM", "CG_DEFAULT", "CG_ERROR", "CG_SOURCE", "CG_OBJECT", "CG_COMPILE_MANUAL",
      "CG_COMPILE_IMMEDIATE", "CG_COMPILE_LAZY", "CG_CURRENT", "CG_LITERAL", "CG_VERSION", "CG_ROW_MAJOR",
      "CG_COLUMN_MAJOR", "CG_FRAGMENT", "CG_VERTEX", "CG_POINT", "CG_LINE", "CG_LINE_ADJ", "CG_TRIANGLE",
      "CG_TRIANGLE_ADJ", "CG_POINT_OUT", "CG_LINE_OUT", "CG_TRIANGLE_OUT"};
  int i = en - CG_UNKNOWN;
  return i >= 0 && size_t(i) < sizeof kNames / sizeof kNames[0] ? kNames[i] : nullptr;
}

}  // extern "C"
