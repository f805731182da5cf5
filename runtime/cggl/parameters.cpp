// Uniform values through cgGL: the C API's setters (the values reach GL
// programs through bind.cpp's observer), a varying input's set value as
// its generic attribute's current value, arrays of vectors and matrices,
// and the state matrices (cgGLSetStateMatrixParameter).
#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

#include "cggl/gl_state.h"

namespace cgvk::cggl {
namespace {

// A vertex program's varying input: its attribute's current value
// (glVertexAttrib4*), missing components 0, 0, 0, 1; true if `param` is one.
template <typename T>
bool setAttribute(CGparameter param, const T* v, int n) {
  Param* q = static_cast<Param*>(capi::peek(reinterpret_cast<uintptr_t>(param), capi::Kind::Parameter));
  if (!q || q->role != Param::Role::Varying) return false;
  if (q->input < 0 || q->program->reflection().stage != Stage::Vertex) {
    fail(CG_INVALID_PARAMETER_ERROR, q->name + " is a varying output", q->program->context);
    return true;
  }
  const GLint location = q->program->reflection().inputs[size_t(q->input)].location;
  if (location < 0 || !contextCurrent()) {
    fail(CG_INVALID_PARAMETER_ERROR, q->name + ": no attribute to set (a built-in, or no GL context)",
         q->program->context);
    return true;
  }
  double c[4] = {0, 0, 0, 1};
  for (int i = 0; i < n; ++i) c[i] = double(v[i]);
  glVertexAttrib4d(GLuint(location), c[0], c[1], c[2], c[3]);
  return true;
}

template <typename T>
void setVector(CGparameter param, const T* v, int n) {
  capi::Guard g(capi::apiMutex());
  if (v && setAttribute(param, v, n)) return;
  switch (n) {
    case 1: if constexpr (std::is_same_v<T, float>) cgSetParameter1fv(param, v); else cgSetParameter1dv(param, v); break;
    case 2: if constexpr (std::is_same_v<T, float>) cgSetParameter2fv(param, v); else cgSetParameter2dv(param, v); break;
    case 3: if constexpr (std::is_same_v<T, float>) cgSetParameter3fv(param, v); else cgSetParameter3dv(param, v); break;
    default: if constexpr (std::is_same_v<T, float>) cgSetParameter4fv(param, v); else cgSetParameter4dv(param, v); break;
  }
}

// The first `n` components of a numeric leaf.
template <typename T>
void getVector(CGparameter param, T* v, int n) {
  capi::Guard g(capi::apiMutex());
  if (!v) return fail(CG_INVALID_POINTER_ERROR, "the value array is NULL");
  double all[16] = {};
  if (cgGetParameterValuedr(param, 16, all) <= 0) return;
  for (int i = 0; i < n; ++i) v[i] = static_cast<T>(all[i]);
}

// The elements [offset, offset + nelements) of an array parameter (all of
// them from offset for nelements 0), each given `f` and its index.
template <typename F>
void eachElement(CGparameter param, long offset, long nelements, F f) {
  capi::Guard g(capi::apiMutex());
  Param* q = capi::findParam(param);
  if (!q) return;
  if (q->shape != Param::Shape::Array) return fail(CG_ARRAY_PARAM_ERROR, q->name + " is not an array", q->program->context);
  const long size = long(q->children.size());
  if (nelements == 0) nelements = size - offset;
  if (offset < 0 || nelements < 0 || offset + nelements > size)
    return fail(CG_OUT_OF_ARRAY_BOUNDS_ERROR, q->name + " has " + std::to_string(size) + " elements",
                q->program->context);
  for (long i = 0; i < nelements; ++i) f(capi::toHandle(q->children[size_t(offset + i)]), i);
}

template <typename T>
void setArray(CGparameter param, long offset, long nelements, const T* v, int n) {
  if (!v) return fail(CG_INVALID_POINTER_ERROR, "the value array is NULL");
  eachElement(param, offset, nelements, [&](CGparameter e, long i) { setVector(e, v + i * n, n); });
}

template <typename T>
void getArray(CGparameter param, long offset, long nelements, T* v, int n) {
  if (!v) return fail(CG_INVALID_POINTER_ERROR, "the value array is NULL");
  eachElement(param, offset, nelements, [&](CGparameter e, long i) { getVector(e, v + i * n, n); });
}

template <typename T>
void matrixArray(CGparameter param, long offset, long nelements, T* m, void (*each)(CGparameter, T*)) {
  if (!m) return fail(CG_INVALID_POINTER_ERROR, "the matrix array is NULL");
  eachElement(param, offset, nelements, [&](CGparameter e, long i) {
    each(e, m + i * cgGetParameterRows(e) * cgGetParameterColumns(e));
  });
}

// 4x4 column-major matrices.
using Matrix = std::array<double, 16>;

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row)
      for (int k = 0; k < 4; ++k) r[c * 4 + row] += a[k * 4 + row] * b[c * 4 + k];
  return r;
}

Matrix transpose(const Matrix& m) {
  Matrix t{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) t[r * 4 + c] = m[c * 4 + r];
  return t;
}

// Gauss-Jordan with partial pivoting; a singular matrix gives zeros.
Matrix inverse(const Matrix& m) {
  double a[4][8];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a[r][c] = m[c * 4 + r], a[r][c + 4] = r == c ? 1 : 0;
  for (int col = 0; col < 4; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 4; ++r)
      if (std::fabs(a[r][col]) > std::fabs(a[pivot][col])) pivot = r;
    if (a[pivot][col] == 0) return Matrix{};
    std::swap(a[pivot], a[col]);
    const double d = a[col][col];
    for (double& x : a[col]) x /= d;
    for (int r = 0; r < 4; ++r)
      if (r != col) {
        const double f = a[r][col];
        for (int c = 0; c < 8; ++c) a[r][c] -= f * a[col][c];
      }
  }
  Matrix inv{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) inv[c * 4 + r] = a[r][c + 4];
  return inv;
}

struct StateMatrixEntry {
  int matrix;  // a CGGLenum
  GLenum query;  // glGetDoublev's name on a compatibility context
  int tracked;   // ThreadState::matrices index for core contexts
};
constexpr StateMatrixEntry kStateMatrices[] = {
    {CG_GL_MODELVIEW_MATRIX, GL_MODELVIEW_MATRIX, 0},
    {CG_GL_PROJECTION_MATRIX, GL_PROJECTION_MATRIX, 1},
    {CG_GL_TEXTURE_MATRIX, GL_TEXTURE_MATRIX, 2},
};

const StateMatrixEntry* stateMatrix(int matrix) {
  for (const StateMatrixEntry& e : kStateMatrices)
    if (e.matrix == matrix) return &e;
  return nullptr;
}

Matrix identity() {
  Matrix m{};
  m[0] = m[5] = m[10] = m[15] = 1;
  return m;
}

Matrix readMatrix(const StateMatrixEntry& e) {
  Matrix m = identity();
  if (contextCurrent() && !coreContext()) {
    glGetDoublev(e.query, m.data());
    return m;
  }
  ThreadState& t = thread();
  if (t.matricesSet)  // cgGLSetStateMatrix's, identity where not given
    for (int i = 0; i < 16; ++i) m[size_t(i)] = t.matrices[size_t(e.tracked)][size_t(i)];
  return m;
}

}  // namespace
}  // namespace cgvk::cggl

using namespace cgvk;
using namespace cgvk::cggl;

#define CGGL_VECTORS(S, T)                                                                                    \
  void cgGLSetParameter1##S(CGparameter p, T x) { T v[] = {x}; setVector(p, v, 1); }                          \
  void cgGLSetParameter2##S(CGparameter p, T x, T y) { T v[] = {x, y}; setVector(p, v, 2); }                  \
  void cgGLSetParameter3##S(CGparameter p, T x, T y, T z) { T v[] = {x, y, z}; setVector(p, v, 3); }          \
  void cgGLSetParameter4##S(CGparameter p, T x, T y, T z, T w) { T v[] = {x, y, z, w}; setVector(p, v, 4); }  \
  void cgGLSetParameter1##S##v(CGparameter p, const T* v) { setVector(p, v, 1); }                             \
  void cgGLSetParameter2##S##v(CGparameter p, const T* v) { setVector(p, v, 2); }                             \
  void cgGLSetParameter3##S##v(CGparameter p, const T* v) { setVector(p, v, 3); }                             \
  void cgGLSetParameter4##S##v(CGparameter p, const T* v) { setVector(p, v, 4); }                             \
  void cgGLGetParameter1##S(CGparameter p, T* v) { getVector(p, v, 1); }                                      \
  void cgGLGetParameter2##S(CGparameter p, T* v) { getVector(p, v, 2); }                                      \
  void cgGLGetParameter3##S(CGparameter p, T* v) { getVector(p, v, 3); }                                      \
  void cgGLGetParameter4##S(CGparameter p, T* v) { getVector(p, v, 4); }                                      \
  void cgGLSetParameterArray1##S(CGparameter p, long o, long n, const T* v) { setArray(p, o, n, v, 1); }      \
  void cgGLSetParameterArray2##S(CGparameter p, long o, long n, const T* v) { setArray(p, o, n, v, 2); }      \
  void cgGLSetParameterArray3##S(CGparameter p, long o, long n, const T* v) { setArray(p, o, n, v, 3); }      \
  void cgGLSetParameterArray4##S(CGparameter p, long o, long n, const T* v) { setArray(p, o, n, v, 4); }      \
  void cgGLGetParameterArray1##S(CGparameter p, long o, long n, T* v) { getArray(p, o, n, v, 1); }            \
  void cgGLGetParameterArray2##S(CGparameter p, long o, long n, T* v) { getArray(p, o, n, v, 2); }            \
  void cgGLGetParameterArray3##S(CGparameter p, long o, long n, T* v) { getArray(p, o, n, v, 3); }            \
  void cgGLGetParameterArray4##S(CGparameter p, long o, long n, T* v) { getArray(p, o, n, v, 4); }

#define CGGL_MATRICES(S, T)                                                                                   \
  void cgGLSetMatrixParameter##S##r(CGparameter p, const T* m) { cgSetMatrixParameter##S##r(p, m); }          \
  void cgGLSetMatrixParameter##S##c(CGparameter p, const T* m) { cgSetMatrixParameter##S##c(p, m); }          \
  void cgGLGetMatrixParameter##S##r(CGparameter p, T* m) { cgGetMatrixParameter##S##r(p, m); }                \
  void cgGLGetMatrixParameter##S##c(CGparameter p, T* m) { cgGetMatrixParameter##S##c(p, m); }                \
  void cgGLSetMatrixParameterArray##S##r(CGparameter p, long o, long n, const T* m) {                         \
    matrixArray<const T>(p, o, n, m, [](CGparameter e, const T* x) { cgSetMatrixParameter##S##r(e, x); });    \
  }                                                                                                           \
  void cgGLSetMatrixParameterArray##S##c(CGparameter p, long o, long n, const T* m) {                         \
    matrixArray<const T>(p, o, n, m, [](CGparameter e, const T* x) { cgSetMatrixParameter##S##c(e, x); });    \
  }                                                                                                           \
  void cgGLGetMatrixParameterArray##S##r(CGparameter p, long o, long n, T* m) {                               \
    matrixArray<T>(p, o, n, m, [](CGparameter e, T* x) { cgGetMatrixParameter##S##r(e, x); });                \
  }                                                                                                           \
  void cgGLGetMatrixParameterArray##S##c(CGparameter p, long o, long n, T* m) {                               \
    matrixArray<T>(p, o, n, m, [](CGparameter e, T* x) { cgGetMatrixParameter##S##c(e, x); });                \
  }

extern "C" {
CGGL_VECTORS(f, float)
CGGL_VECTORS(d, double)
CGGL_MATRICES(f, float)
CGGL_MATRICES(d, double)

void cgGLSetStateMatrixParameter(CGparameter param, CGGLenum matrixEnum, CGGLenum transformEnum) {
  capi::Guard g(capi::apiMutex());
  const int matrix = rawValue(matrixEnum), transform = rawValue(transformEnum);
  Matrix m;
  if (matrix == CG_GL_MODELVIEW_PROJECTION_MATRIX) {
    m = multiply(readMatrix(*stateMatrix(CG_GL_PROJECTION_MATRIX)), readMatrix(*stateMatrix(CG_GL_MODELVIEW_MATRIX)));
  } else if (const StateMatrixEntry* e = stateMatrix(matrix)) {
    m = readMatrix(*e);
  } else {
    return fail(CG_INVALID_ENUMERANT_ERROR, "CG_GL_MODELVIEW_MATRIX, CG_GL_PROJECTION_MATRIX, CG_GL_TEXTURE_MATRIX "
                                            "or CG_GL_MODELVIEW_PROJECTION_MATRIX");
  }
  switch (transform) {
    case CG_GL_MATRIX_IDENTITY: break;
    case CG_GL_MATRIX_TRANSPOSE: m = transpose(m); break;
    case CG_GL_MATRIX_INVERSE: m = inverse(m); break;
    case CG_GL_MATRIX_INVERSE_TRANSPOSE: m = transpose(inverse(m)); break;
    default:
      return fail(CG_INVALID_ENUMERANT_ERROR,
                  "CG_GL_MATRIX_IDENTITY, CG_GL_MATRIX_TRANSPOSE, CG_GL_MATRIX_INVERSE or CG_GL_MATRIX_INVERSE_TRANSPOSE");
  }
  Param* q = capi::findParam(param);
  if (!q) return;
  if (!q->type.matrix || q->type.rows != 4 || q->type.columns != 4)
    return fail(CG_NOT_4x4_MATRIX_ERROR, q->name + " is not a float4x4", q->program->context);
  cgSetMatrixParameterdc(param, m.data());  // GL's column-major matrix is the Cg matrix
}

void cgGLSetStateMatrix(CGGLenum matrix, const float* m) {
  capi::Guard g(capi::apiMutex());
  const StateMatrixEntry* e = stateMatrix(rawValue(matrix));
  if (!e) return fail(CG_INVALID_ENUMERANT_ERROR, "CG_GL_MODELVIEW_MATRIX, CG_GL_PROJECTION_MATRIX or CG_GL_TEXTURE_MATRIX");
  if (!m) return fail(CG_INVALID_POINTER_ERROR, "the matrix is NULL");
  ThreadState& t = thread();
  if (!t.matricesSet)
    for (auto& x : t.matrices) x = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  t.matricesSet = true;
  std::copy(m, m + 16, t.matrices[size_t(e->tracked)].begin());
}

}  // extern "C"
#undef CGGL_VECTORS
#undef CGGL_MATRICES
