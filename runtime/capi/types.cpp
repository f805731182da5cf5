// Tables: Cg types and resources, their enumerants and their names.
#include <cctype>
#include <cstring>
#include <string>

#include "capi/state.h"
#include "cgvk/semantics.h"

namespace cgvk::capi {
namespace {

// One scalar kind's enumerants. NVIDIA numbered the scalar, the "1" vector,
// the 2-4 vectors and the 16 matrices separately, so each needs its base.
struct Family {
  const char* name;  // Cg spelling of the scalar
  int scalar;
  int one;      // float1
  int vec2;     // float2; float3 and float4 follow
  int mat1x1;   // float1x1; then row by row up to float4x4
};

constexpr Family kFamilies[] = {
    {"half", CG_HALF, CG_HALF1, CG_HALF2, CG_HALF1x1},
    {"float", CG_FLOAT, CG_FLOAT1, CG_FLOAT2, CG_FLOAT1x1},
    {"fixed", CG_FIXED, CG_FIXED1, CG_FIXED2, CG_FIXED1x1},
    {"int", CG_INT, CG_INT1, CG_INT2, CG_INT1x1},
    {"bool", CG_BOOL, CG_BOOL1, CG_BOOL2, CG_BOOL1x1},
    {"double", CG_DOUBLE, CG_DOUBLE1, CG_DOUBLE2, CG_DOUBLE1x1},
    {"uint", CG_UINT, CG_UINT1, CG_UINT2, CG_UINT1x1},
};

const Family* familyOf(ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Half: return &kFamilies[0];
    case ScalarKind::Float: return &kFamilies[1];
    case ScalarKind::Fixed: return &kFamilies[2];
    case ScalarKind::Int: return &kFamilies[3];
    case ScalarKind::Bool: return &kFamilies[4];
    case ScalarKind::UInt: return &kFamilies[6];
  }
  return nullptr;
}

struct Named {
  int value;
  const char* name;
};

constexpr Named kOtherTypes[] = {
    {CG_UNKNOWN_TYPE, "unknown"},     {CG_STRUCT, "struct"},           {CG_ARRAY, "array"},
    {CG_TYPELESS_STRUCT, "typeless struct"}, {CG_SAMPLER1D, "sampler1D"}, {CG_SAMPLER2D, "sampler2D"},
    {CG_SAMPLER3D, "sampler3D"},      {CG_SAMPLERRECT, "samplerRECT"}, {CG_SAMPLERCUBE, "samplerCUBE"},
    {CG_SAMPLER1DARRAY, "sampler1DARRAY"}, {CG_SAMPLER2DARRAY, "sampler2DARRAY"},
    {CG_STRING, "string"},
};

// Resources that come in numbered runs: NAME0 .. NAME(count-1).
struct Run {
  const char* name;
  int first;
  int count;
};

constexpr Run kRuns[] = {
    {"TEXUNIT", CG_TEXUNIT0, 16},   {"ATTR", CG_ATTR0, 16},
    {"COL", CG_COL0, 4},            {"CLP", CG_CLP0, 6},            {"POSITION", CG_POSITION0, 16},
    {"TANGENT", CG_TANGENT0, 16},   {"BLENDINDICES", CG_BLENDINDICES0, 16},
    {"COLOR", CG_COLOR0, 16},       {"PSIZE", CG_PSIZE0, 16},       {"BINORMAL", CG_BINORMAL0, 16},
    {"FOG", CG_FOG0, 16},           {"DEPTH", CG_DEPTH0, 16},       {"BLENDWEIGHT", CG_BLENDWEIGHT0, 16},
    {"NORMAL", CG_NORMAL0, 16},     {"TEXCOORD", CG_TEXCOORD0, 16},
};

constexpr Named kSingleResources[] = {
    {CG_C, "C"},           {CG_HPOS, "HPOS"},         {CG_PSIZ, "PSIZ"},           {CG_WPOS, "WPOS"},
    {CG_DIFFUSE0, "DIFFUSE0"}, {CG_SPECULAR0, "SPECULAR0"}, {CG_FOGCOORD, "FOGCOORD"},
    {CG_TESSFACTOR, "TESSFACTOR"}, {CG_UNDEFINED, "UNDEFINED"}, {CG_FACE, "FACE"},
    {CG_INSTANCEID, "INSTANCEID"}, {CG_VERTEXID, "VERTEXID"},
};

// Splits a resource name, "TEXCOORD12", into "TEXCOORD" and 12; no digits
// gives index 0, and more than any run has gives -1.
void splitResourceName(const std::string& s, std::string* base, int* index) {
  size_t end = s.size();
  while (end > 0 && std::isdigit(static_cast<unsigned char>(s[end - 1]))) --end;
  *base = s.substr(0, end);
  *index = end == s.size() ? 0 : s.size() - end > 2 ? -1 : std::stoi(s.substr(end));
}

bool equalsIgnoringCase(const std::string& a, const char* b) {
  if (a.size() != std::strlen(b)) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

thread_local std::string tName;  // typeString/resourceString results built on the fly

}  // namespace


CGtype typeOf(const ValueType& type) {
  const Family* f = familyOf(type.scalar);
  if (!f || type.rows < 1 || type.rows > 4 || type.columns < 1 || type.columns > 4) return CG_UNKNOWN_TYPE;
  if (type.matrix) return static_cast<CGtype>(f->mat1x1 + int(type.rows - 1) * 4 + int(type.columns - 1));
  if (type.columns == 1) return static_cast<CGtype>(type.name.size() > 1 && type.name.back() == '1' ? f->one : f->scalar);
  return static_cast<CGtype>(f->vec2 + int(type.columns) - 2);
}

const char* typeString(CGtype type) {
  for (const Named& n : kOtherTypes)
    if (n.value == type) return n.name;
  int t = type;
  for (const Family& f : kFamilies) {
    tName = f.name;
    if (t == f.scalar) return tName.c_str();
    if (t == f.one) return (tName += "1").c_str();
    if (t >= f.vec2 && t < f.vec2 + 3) return (tName += std::to_string(t - f.vec2 + 2)).c_str();
    if (t >= f.mat1x1 && t < f.mat1x1 + 16) {
      int k = t - f.mat1x1;
      return (tName += std::to_string(k / 4 + 1) + "x" + std::to_string(k % 4 + 1)).c_str();
    }
  }
  return "unknown";
}

CGtype typeFromString(const char* name) {
  if (!name) return CG_UNKNOWN_TYPE;
  for (const Named& n : kOtherTypes)
    if (std::strcmp(n.name, name) == 0) return static_cast<CGtype>(n.value);
  for (const Family& f : kFamilies) {
    size_t len = std::strlen(f.name);
    if (std::strncmp(name, f.name, len) != 0) continue;
    std::string rest = name + len;
    if (rest.empty()) return static_cast<CGtype>(f.scalar);
    if (rest == "1") return static_cast<CGtype>(f.one);
    if (rest.size() == 1 && rest[0] >= '2' && rest[0] <= '4') return static_cast<CGtype>(f.vec2 + rest[0] - '2');
    if (rest.size() == 3 && rest[1] == 'x' && rest[0] >= '1' && rest[0] <= '4' && rest[2] >= '1' && rest[2] <= '4')
      return static_cast<CGtype>(f.mat1x1 + (rest[0] - '1') * 4 + (rest[2] - '1'));
  }
  return CG_UNKNOWN_TYPE;
}

namespace {

// cg.h's resource of a resource name ("HPOS", "TEX3", "TEXCOORD3"), in any case.
CGresource resourceNamed(const std::string& name) {
  for (const Named& n : kSingleResources)
    if (equalsIgnoringCase(name, n.name)) return static_cast<CGresource>(n.value);
  std::string base;
  int index = 0;
  splitResourceName(name, &base, &index);
  if (index < 0) return CG_UNDEFINED;
  // NVIDIA numbered TEX0-2 and TEX3-7 in two runs.
  if (equalsIgnoringCase(base, "TEX"))
    return index < 3 ? static_cast<CGresource>(CG_TEX0 + index)
           : index < 8 ? static_cast<CGresource>(CG_TEX3 + index - 3) : CG_UNDEFINED;
  for (const Run& r : kRuns)
    if (equalsIgnoringCase(base, r.name) && index < r.count) return static_cast<CGresource>(r.first + index);
  return CG_UNDEFINED;
}

}  // namespace

// A semantic's resource is the one its canonical spelling names (DIFFUSE is
// COLOR0, so CG_COLOR0).
CGresource resourceOfSemantic(const std::string& semantic) {
  const SemanticName name = nameSemantic(semantic);
  return name.known ? resourceNamed(name.canonical) : CG_UNDEFINED;
}

const char* resourceString(CGresource resource) {
  int v = resource;
  for (const Named& n : kSingleResources)
    if (n.value == v) return n.name;
  if (v >= CG_TEX0 && v <= CG_TEX2) return (tName = "TEX" + std::to_string(v - CG_TEX0)).c_str();
  if (v >= CG_TEX3 && v <= CG_TEX7) return (tName = "TEX" + std::to_string(v - CG_TEX3 + 3)).c_str();
  for (const Run& r : kRuns)
    if (v >= r.first && v < r.first + r.count) return (tName = r.name + std::to_string(v - r.first)).c_str();
  return "undefined";
}

// A resource name, else a semantic that names one ("DIFFUSE": CG_COLOR0).
CGresource resourceFromString(const char* name) {
  if (!name) return CG_UNDEFINED;
  const CGresource named = resourceNamed(name);
  return named != CG_UNDEFINED ? named : resourceOfSemantic(name);
}

CGtype Param::cgType() const {
  if (shape == Shape::Struct) return CG_STRUCT;
  if (shape == Shape::Array) return CG_ARRAY;
  if (role == Role::Sampler) {
    switch (program->reflection().samplers[size_t(sampler)].dim) {
      case SamplerDim::Dim1D: return CG_SAMPLER1D;
      case SamplerDim::Dim2D: return CG_SAMPLER2D;
      case SamplerDim::Dim3D: return CG_SAMPLER3D;
      case SamplerDim::Cube: return CG_SAMPLERCUBE;
      case SamplerDim::Rect: return CG_SAMPLERRECT;
      case SamplerDim::Array1D: return CG_SAMPLER1DARRAY;
      case SamplerDim::Array2D: return CG_SAMPLER2DARRAY;
    }
    return CG_UNKNOWN_TYPE;
  }
  return typeOf(type);
}

}  // namespace cgvk::capi
