// Uniform values: the cgSetParameter, cgSetMatrixParameter and
// cgSetParameterValue families and their getters.
//
// Values live here, per reflection uniform leaf, as doubles in row-major
// order (so an int keeps every bit and a get returns what was set); the
// runtime receives the leaves that changed at the next run (cgvk.cpp).
#include <cmath>
#include <limits>

#include "capi/state.h"

namespace cgvk::capi {
namespace {

bool isIntegral(ScalarKind k) { return k == ScalarKind::Int || k == ScalarKind::UInt || k == ScalarKind::Bool; }

// What a value becomes in a leaf of scalar kind `k`: ints truncate toward
// zero and clamp to their range, bools are 0 or 1.
double convert(double v, ScalarKind k) {
  if (!isIntegral(k)) return v;
  if (k == ScalarKind::Bool) return v != 0.0 ? 1.0 : 0.0;
  if (std::isnan(v)) return 0.0;
  double lo = k == ScalarKind::UInt ? 0.0 : double(std::numeric_limits<int32_t>::min());
  double hi = k == ScalarKind::UInt ? double(std::numeric_limits<uint32_t>::max())
                                    : double(std::numeric_limits<int32_t>::max());
  return std::trunc(std::fmin(std::fmax(v, lo), hi));
}

// The uniform leaf behind `handle`, or nullptr with the error recorded.
Param* uniformLeaf(CGparameter handle, CGerror varyingError) {
  Param* q = findParam(handle);
  if (!q) return nullptr;
  Context* ctx = q->program->context;
  if (q->shape != Param::Shape::Leaf) {
    setError(CG_INVALID_PARAMETER_ERROR, q->name + " is a struct or array: set its elements", ctx);
    return nullptr;
  }
  if (q->role == Param::Role::Varying) {
    setError(varyingError, q->name + " is varying: bind its data with cgVKSetParameterPointer", ctx);
    return nullptr;
  }
  if (q->role == Param::Role::Sampler) {
    setError(CG_INVALID_PARAMETER_TYPE_ERROR, q->name + " is a sampler, not a numeric parameter", ctx);
    return nullptr;
  }
  return q;
}

double* slot(Param* q) {
  return q->program->values[size_t(q->uniform)].data() + size_t(std::max(q->element, 0)) * q->type.components();
}

void touched(Param* q) {
  q->program->valueStamps[size_t(q->uniform)] = nextStamp();
  if (isEffectParameter(*q)) shareEffectValue(*q);
  if (observers().valueSet) observers().valueSet(*q->program);
}

template <typename T>
void setVector(CGparameter param, const T* v, int n) {
  Guard g(apiMutex());
  Param* q = uniformLeaf(param, CG_INVALID_PARAMETER_ERROR);
  if (!q) return;
  if (q->type.matrix) {
    setError(CG_INVALID_PARAMETER_ERROR, q->name + " is a matrix: use cgSetMatrixParameter", q->program->context);
    return;
  }
  if (!v) {
    setError(CG_INVALID_POINTER_ERROR, "the value array is NULL", q->program->context);
    return;
  }
  // Values beyond the parameter's size are ignored (Cg 2.0 and later).
  double* dst = slot(q);
  for (int k = 0; k < n && k < int(q->type.columns); ++k) dst[k] = convert(double(v[k]), q->type.scalar);
  touched(q);
}

// Element (r, c) of a rows x cols matrix stored row- or column-major.
size_t at(uint32_t r, uint32_t c, uint32_t rows, uint32_t cols, bool rowMajor) {
  return rowMajor ? size_t(r) * cols + c : size_t(c) * rows + r;
}

// The uniform matrix leaf `param` names, with `m` the caller's matrix;
// null, with the error set, for anything else or a null `m`.
Param* matrixLeaf(CGparameter param, const void* m) {
  Param* q = uniformLeaf(param, CG_INVALID_PARAMETER_ERROR);
  if (!q) return nullptr;
  if (!q->type.matrix) {
    setError(CG_NOT_MATRIX_PARAM_ERROR, q->name + " is not a matrix", q->program->context);
    return nullptr;
  }
  if (!m) {
    setError(CG_INVALID_POINTER_ERROR, "the matrix is NULL", q->program->context);
    return nullptr;
  }
  return q;
}

template <typename T>
void setMatrix(CGparameter param, const T* m, bool rowMajor) {
  Guard g(apiMutex());
  Param* q = matrixLeaf(param, m);
  if (!q) return;
  const uint32_t rows = q->type.rows, cols = q->type.columns;
  double* dst = slot(q);
  for (uint32_t r = 0; r < rows; ++r)
    for (uint32_t c = 0; c < cols; ++c)
      dst[r * cols + c] = convert(double(m[at(r, c, rows, cols, rowMajor)]), q->type.scalar);
  touched(q);
}

template <typename T>
void getMatrix(CGparameter param, T* m, bool rowMajor) {
  Guard g(apiMutex());
  Param* q = matrixLeaf(param, m);
  if (!q) return;
  const uint32_t rows = q->type.rows, cols = q->type.columns;
  const double* src = slot(q);
  for (uint32_t r = 0; r < rows; ++r)
    for (uint32_t c = 0; c < cols; ++c) m[at(r, c, rows, cols, rowMajor)] = static_cast<T>(src[r * cols + c]);
}

// The numeric leaves a cgSetParameterValue call covers: the leaf itself, or
// every element of a (possibly nested) array of leaves. Structs are refused,
// as NVIDIA's runtime does.
bool valueLeaves(Param* q, std::vector<Param*>* out) {
  if (q->shape == Param::Shape::Struct) {
    setError(CG_INVALID_PARAMETER_ERROR, q->name + " is a struct: set its members", q->program->context);
    return false;
  }
  if (q->shape == Param::Shape::Array) {
    for (Param* c : q->children)
      if (!valueLeaves(c, out)) return false;
    return true;
  }
  if (!uniformLeaf(toHandle(q), CG_CANNOT_SET_NON_UNIFORM_PARAMETER_ERROR)) return false;
  out->push_back(q);
  return true;
}

// Runs `each(leaf, row-major index within leaf, index in the caller's array)`
// over the values a cgSetParameterValue/cgGetParameterValue call covers.
template <typename F>
int forEachValue(CGparameter param, int nelements, const void* v, bool rowMajor, F each) {
  Param* q = findParam(param);
  if (!q) return 0;
  std::vector<Param*> leaves;
  if (!valueLeaves(q, &leaves)) return 0;
  size_t total = 0;
  for (Param* leaf : leaves) total += leaf->type.components();
  if (!v) {
    setError(CG_INVALID_POINTER_ERROR, "the value array is NULL", q->program->context);
    return 0;
  }
  if (nelements < 0 || size_t(nelements) < total) {
    setError(CG_NOT_ENOUGH_DATA_ERROR,
             q->name + " holds " + std::to_string(total) + " values; the array has " + std::to_string(nelements),
             q->program->context);
    return 0;
  }
  size_t base = 0;
  for (Param* leaf : leaves) {
    const uint32_t rows = leaf->type.rows, cols = leaf->type.columns;
    for (uint32_t r = 0; r < rows; ++r)
      for (uint32_t c = 0; c < cols; ++c)
        each(leaf, size_t(r) * cols + c, base + (leaf->type.matrix ? at(r, c, rows, cols, rowMajor) : r * cols + c));
    base += leaf->type.components();
  }
  return static_cast<int>(total);
}

template <typename T>
void setValue(CGparameter param, int nelements, const T* v, bool rowMajor) {
  Guard g(apiMutex());
  forEachValue(param, nelements, v, rowMajor, [&](Param* leaf, size_t k, size_t i) {
    slot(leaf)[k] = convert(double(v[i]), leaf->type.scalar);
    touched(leaf);
  });
}

template <typename T>
int getValue(CGparameter param, int nelements, T* v, bool rowMajor) {
  Guard g(apiMutex());
  return forEachValue(param, nelements, v, rowMajor,
                      [&](Param* leaf, size_t k, size_t i) { v[i] = static_cast<T>(slot(leaf)[k]); });
}

// A leaf's default (its initializer in the source, the reflection's
// `default`), component k of the element; 0 where the source gave none.
double defaultOf(Param* q, size_t k) {
  const std::vector<double>& d = q->program->reflection().uniforms[size_t(q->uniform)].defaultValue;
  size_t i = size_t(std::max(q->element, 0)) * q->type.components() + k;
  return i < d.size() ? d[i] : 0.0;
}

template <typename T>
int getDefault(CGparameter param, int nelements, T* v, bool rowMajor) {
  Guard g(apiMutex());
  return forEachValue(param, nelements, v, rowMajor,
                      [&](Param* leaf, size_t k, size_t i) { v[i] = static_cast<T>(defaultOf(leaf, k)); });
}

}  // namespace
}  // namespace cgvk::capi

using namespace cgvk::capi;

// The 1-4 component setters, by value and by array, for each value type.
#define CGVK_SETTERS(S, T)                                                                                   \
  void cgSetParameter1##S(CGparameter p, T x) { T v[] = {x}; setVector(p, v, 1); }                           \
  void cgSetParameter2##S(CGparameter p, T x, T y) { T v[] = {x, y}; setVector(p, v, 2); }                   \
  void cgSetParameter3##S(CGparameter p, T x, T y, T z) { T v[] = {x, y, z}; setVector(p, v, 3); }           \
  void cgSetParameter4##S(CGparameter p, T x, T y, T z, T w) { T v[] = {x, y, z, w}; setVector(p, v, 4); }   \
  void cgSetParameter1##S##v(CGparameter p, const T* v) { setVector(p, v, 1); }                              \
  void cgSetParameter2##S##v(CGparameter p, const T* v) { setVector(p, v, 2); }                              \
  void cgSetParameter3##S##v(CGparameter p, const T* v) { setVector(p, v, 3); }                              \
  void cgSetParameter4##S##v(CGparameter p, const T* v) { setVector(p, v, 4); }                              \
  void cgSetMatrixParameter##S##r(CGparameter p, const T* m) { setMatrix(p, m, true); }                      \
  void cgSetMatrixParameter##S##c(CGparameter p, const T* m) { setMatrix(p, m, false); }                     \
  void cgGetMatrixParameter##S##r(CGparameter p, T* m) { getMatrix(p, m, true); }                            \
  void cgGetMatrixParameter##S##c(CGparameter p, T* m) { getMatrix(p, m, false); }                           \
  void cgSetParameterValue##S##r(CGparameter p, int n, const T* v) { setValue(p, n, v, true); }              \
  void cgSetParameterValue##S##c(CGparameter p, int n, const T* v) { setValue(p, n, v, false); }             \
  int cgGetParameterValue##S##r(CGparameter p, int n, T* v) { return getValue(p, n, v, true); }              \
  int cgGetParameterValue##S##c(CGparameter p, int n, T* v) { return getValue(p, n, v, false); }             \
  int cgGetParameterDefaultValue##S##r(CGparameter p, int n, T* v) { return getDefault(p, n, v, true); }     \
  int cgGetParameterDefaultValue##S##c(CGparameter p, int n, T* v) { return getDefault(p, n, v, false); }

extern "C" {
CGVK_SETTERS(f, float)
CGVK_SETTERS(d, double)
CGVK_SETTERS(i, int)
}  // extern "C"
#undef CGVK_SETTERS
