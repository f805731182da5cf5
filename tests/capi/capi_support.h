// Helpers shared by the C API tests: seed files, error checks, and the CPU
// formulas the outputs are checked against.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "Cg/cg.h"
#include "Cg/cgVK.h"
#include "support/files.h"

namespace cgvk::test {

inline std::string seedPath(const char* name) { return sourcePath(std::string("samples/keyframe/") + name); }

// Expects the calling thread's error to be `expected`, and clears it.
#define EXPECT_CG_ERROR(expected) EXPECT_EQ(cgGetError(), (expected)) << cgGetErrorString(expected)
#define EXPECT_NO_CG_ERROR()                                                   \
  do {                                                                         \
    CGerror e_ = CG_NO_ERROR;                                                  \
    const char* s_ = cgGetLastErrorString(&e_);                                \
    EXPECT_EQ(e_, CG_NO_ERROR) << s_;                                          \
  } while (0)

using Rgba8 = std::array<unsigned char, 4>;

// The clip-space centre of pixel column x of w and row y of h (row 0 at the top).
inline double centreX(int x, int w) { return -1.0 + (2.0 * x + 1.0) / w; }
inline double centreY(int y, int h) { return 1.0 - (2.0 * y + 1.0) / h; }

// A context per test; lavapipe with the validation layer, whose messages fail the call.
class CgTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cgGetError();
    ctx = cgCreateContext();
    cgVKSetValidation(ctx, CG_TRUE);
  }
  void TearDown() override {
    if (cgIsContext(ctx)) cgDestroyContext(ctx);
    cgGetError();
  }
  CGprogram seed(const char* file, const char* entry) {
    CGprogram p = cgCreateProgramFromFile(ctx, CG_SOURCE, seedPath(file).c_str(), CG_PROFILE_SPIRVV, entry, nullptr);
    if (!p) ADD_FAILURE() << cgGetLastErrorString(nullptr) << "\n" << (cgGetLastListing(ctx) ? cgGetLastListing(ctx) : "");
    return p;
  }
  // A program of `source`'s main, failing the test where it does not compile.
  CGprogram program(const char* source, CGprofile profile) {
    CGprogram p = cgCreateProgram(ctx, CG_SOURCE, source, profile, "main", nullptr);
    if (!p) ADD_FAILURE() << cgGetLastErrorString(nullptr) << "\n" << cgGetLastListing(ctx);
    return p;
  }
  // The framebuffer's 8-bit pixels, top row first.
  std::vector<Rgba8> pixels8(int w, int h) {
    std::vector<Rgba8> out(size_t(w) * size_t(h));
    cgVKReadPixelsub(ctx, out[0].data());
    return out;
  }
  CGparameter named(CGprogram p, const char* name) {
    CGparameter q = cgGetNamedParameter(p, name);
    if (!q) ADD_FAILURE() << "no parameter " << name;
    return q;
  }
  // C6E3v_keyFrame with its four arrays bound (packed) and kMatrix set.
  CGprogram boundKeyFrame(const float* a, const float* b, const float* color, const float* uv);
  CGcontext ctx = nullptr;
};

// A row-major 4x4 matrix that is not symmetric, so a transposed upload shows.
constexpr float kMatrix[16] = {0.5f, 1.0f, 0.0f, 2.0f,   //
                               -1.0f, 0.25f, 3.0f, 0.0f,  //
                               0.0f, 2.0f, 1.0f, -0.5f,   //
                               1.5f, 0.0f, -2.0f, 1.0f};

// mul(M, float4(p, 1)) with M row-major: each component a row times the column.
inline std::array<double, 4> transform(const float* m, const float* p3) {
  std::array<double, 4> out{};
  for (int r = 0; r < 4; ++r)
    out[r] = double(m[r * 4]) * p3[0] + double(m[r * 4 + 1]) * p3[1] + double(m[r * 4 + 2]) * p3[2] + m[r * 4 + 3];
  return out;
}

inline bool near(double a, double b, double tol = 1e-5) { return std::fabs(a - b) <= tol * (1.0 + std::fabs(b)); }

inline CGprogram CgTest::boundKeyFrame(const float* a, const float* b, const float* color, const float* uv) {
  CGprogram p = seed("C6E3v_keyFrame.cg", "C6E3v_keyFrame");
  if (!p) return p;
  cgVKSetParameterPointer(named(p, "positionA"), 3, 0, a);
  cgVKSetParameterPointer(named(p, "positionB"), 3, 0, b);
  cgVKSetParameterPointer(named(p, "color"), 4, 0, color);
  cgVKSetParameterPointer(named(p, "texCoord"), 2, 0, uv);
  cgSetMatrixParameterfr(named(p, "modelViewProj"), kMatrix);
  return p;
}

}  // namespace cgvk::test
