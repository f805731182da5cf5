// cgVK run modes: the compute and graphics forms of a vertex program give the
// same outputs (1M vertices of the seed's key-frame blend, checked against
// the formula on the CPU too), CG_VK_RUN_AUTO picks by size and by what the
// program allows, bound arrays are read once, and every new call's misuse.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "capi/capi_support.h"
#include "support/floats.h"

using namespace cgvk::test;

namespace {

// n vertices of key frames A and B, colours and texture coordinates.
struct Frames {
  explicit Frames(size_t n) : a(n * 3), b(n * 3), color(n * 4), uv(n * 2) {
    auto wave = [](size_t i, size_t salt) { return float((i * 7919 + salt * 104729) % 4001) / 1000.0f - 2.0f; };
    for (size_t i = 0; i < a.size(); ++i) a[i] = wave(i, 1), b[i] = wave(i, 2);
    for (size_t i = 0; i < color.size(); ++i) color[i] = float(i % 255) / 255.0f;
    for (size_t i = 0; i < uv.size(); ++i) uv[i] = float(i % 1000) / 1000.0f;
  }
  std::vector<float> a, b, color, uv;
};

// C6E3v's outputs of one run.
struct Outputs {
  std::vector<float> position, uv, color;
};

class CgBatchTest : public CgTest {
 protected:
  CGprogram keyFrame(const Frames& f) { return boundKeyFrame(f.a.data(), f.b.data(), f.color.data(), f.uv.data()); }
  Outputs outputs(CGprogram p, size_t n) {
    Outputs o{std::vector<float>(n * 4), std::vector<float>(n * 2), std::vector<float>(n * 4)};
    cgVKGetParameterOutput(named(p, "oPosition"), 4, 0, o.position.data());
    cgVKGetParameterOutput(named(p, "oTexCoord"), 2, 0, o.uv.data());
    cgVKGetParameterOutput(named(p, "oColor"), 4, 0, o.color.data());
    EXPECT_NO_CG_ERROR();
    return o;
  }
  // Every position against mul(M, lerp(A, B, w)) in double precision.
  static void expectFormula(const Frames& f, const std::vector<float>& position, float blend) {
    size_t bad = 0;
    for (size_t v = 0; v < position.size() / 4; ++v) {
      float mixed[3];
      for (int k = 0; k < 3; ++k) mixed[k] = f.a[v * 3 + k] + blend * (f.b[v * 3 + k] - f.a[v * 3 + k]);
      std::array<double, 4> want = transform(kMatrix, mixed);
      for (int k = 0; k < 4; ++k)
        if (!near(position[v * 4 + k], want[k], 1e-5) && ++bad <= 5)
          ADD_FAILURE() << "vertex " << v << "." << k << ": " << position[v * 4 + k] << " vs " << want[k];
    }
    EXPECT_EQ(bad, 0u);
  }
  static void expectSame(const std::vector<float>& graphics, const std::vector<float>& compute, const char* what) {
    ASSERT_EQ(graphics.size(), compute.size());
    size_t bad = 0;
    for (size_t i = 0; i < graphics.size(); ++i)
      if (ulps(graphics[i], compute[i]) > 1 && ++bad <= 5)
        ADD_FAILURE() << what << "[" << i << "]: graphics " << graphics[i] << ", compute " << compute[i];
    EXPECT_EQ(bad, 0u) << what;
  }
  void run(CGprogram p, CGVKenum mode, int n) {
    cgVKSetRunMode(ctx, mode);
    cgVKRunVertexProgram(p, n);
    EXPECT_NO_CG_ERROR();
    EXPECT_EQ(cgVKGetLastRunMode(p), mode);
  }
};

double millisecondsOf(const std::function<void()>& body) {
  auto start = std::chrono::steady_clock::now();
  body();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST_F(CgBatchTest, MillionVerticesComputeEqualsGraphicsAndTheFormula) {
  constexpr int kCount = 1 << 20;
  Frames f(kCount);
  CGprogram p = keyFrame(f);
  ASSERT_TRUE(p);
  CGparameter blend = named(p, "keyFrameBlend");
  cgSetParameter1f(blend, 0.375f);
  double first[2], steady[2] = {1e9, 1e9};
  const CGVKenum modes[2] = {CG_VK_RUN_COMPUTE, CG_VK_RUN_GRAPHICS};
  Outputs out[2];
  for (int m = 0; m < 2; ++m) {
    first[m] = millisecondsOf([&] { run(p, modes[m], kCount); });
    out[m] = outputs(p, kCount);
  }
  expectSame(out[1].position, out[0].position, "oPosition");
  EXPECT_EQ(out[0].uv, out[1].uv);
  EXPECT_EQ(out[0].color, out[1].color);
  EXPECT_EQ(out[0].uv, f.uv);
  EXPECT_EQ(out[0].color, f.color);
  expectFormula(f, out[0].position, 0.375f);

  // Later runs send only the new weight: the forms exist, the data is there.
  for (int rep = 0; rep < 3; ++rep)
    for (int m = 0; m < 2; ++m) {
      cgSetParameter1f(blend, 0.5f + 0.125f * float(rep));
      steady[m] = std::min(steady[m], millisecondsOf([&] { run(p, modes[m], kCount); }));
    }
  Outputs last = outputs(p, kCount);  // graphics ran last
  expectFormula(f, last.position, 0.75f);
  std::printf("1M-vertex key-frame blend through the C API on %s (validation layer on):\n"
              "  compute:  first run %.1f ms (builds the form, reads the arrays), later runs %.1f ms\n"
              "  graphics: first run %.1f ms, later runs %.1f ms\n",
              cgVKGetDeviceString(ctx), first[0], steady[0], first[1], steady[1]);
  RecordProperty("compute_ms", std::to_string(steady[0]));
  RecordProperty("graphics_ms", std::to_string(steady[1]));
}

TEST_F(CgBatchTest, AutoPicksComputeFromTheThresholdOn) {
  Frames f(64);
  CGprogram p = keyFrame(f);
  ASSERT_TRUE(p);
  EXPECT_EQ(cgVKGetRunMode(ctx), CG_VK_RUN_AUTO);
  EXPECT_EQ(cgVKGetComputeThreshold(ctx), 4096);
  EXPECT_EQ(cgVKGetLastRunMode(p), CG_VK_RUN_NONE);
  cgVKSetComputeThreshold(ctx, 32);
  EXPECT_EQ(cgVKGetComputeThreshold(ctx), 32);
  cgSetParameter1f(named(p, "keyFrameBlend"), 0.5f);
  cgVKRunVertexProgram(p, 31);
  EXPECT_EQ(cgVKGetLastRunMode(p), CG_VK_RUN_GRAPHICS);
  expectFormula(f, outputs(p, 31).position, 0.5f);
  cgVKRunVertexProgram(p, 32);
  EXPECT_EQ(cgVKGetLastRunMode(p), CG_VK_RUN_COMPUTE);
  EXPECT_EQ(cgVKGetVertexCount(p), 32);
  expectFormula(f, outputs(p, 32).position, 0.5f);
  EXPECT_NO_CG_ERROR();
}

TEST_F(CgBatchTest, MatrixVaryingsRunOnlyAsGraphics) {
  CGprogram p = cgCreateProgram(ctx, CG_SOURCE, R"(
void main(float4 p : POSITION, out float4 pos : POSITION, out float2x2 m : TEXCOORD0) {
  pos = p;
  m = float2x2(p.x, p.y, p.z, p.w);
})", CG_PROFILE_SPIRVV, "main", nullptr);
  ASSERT_TRUE(p) << cgGetLastListing(ctx);
  const float in[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  cgVKSetParameterPointer(named(p, "p"), 4, 0, in);
  cgVKSetComputeThreshold(ctx, 1);
  cgVKRunVertexProgram(p, 2);  // AUTO: no compute form, so graphics
  EXPECT_NO_CG_ERROR();
  EXPECT_EQ(cgVKGetLastRunMode(p), CG_VK_RUN_GRAPHICS);
  float pos[8];
  cgVKGetParameterOutput(named(p, "pos"), 4, 0, pos);
  EXPECT_EQ(std::vector<float>(pos, pos + 8), std::vector<float>(in, in + 8));

  cgVKSetRunMode(ctx, CG_VK_RUN_COMPUTE);
  cgVKRunVertexProgram(p, 2);
  CGerror e = CG_NO_ERROR;
  std::string why = cgGetLastErrorString(&e);
  EXPECT_EQ(e, CG_PROGRAM_LOAD_ERROR);
  EXPECT_NE(why.find("matrix varying"), std::string::npos) << why;
  EXPECT_EQ(cgVKGetLastRunMode(p), CG_VK_RUN_NONE);
  EXPECT_EQ(cgVKGetVertexCount(p), 0);
  cgVKGetParameterOutput(named(p, "pos"), 4, 0, pos);  // the failed run left no outputs
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
}

TEST_F(CgBatchTest, ArraysAreReadOnceUntilBoundAgain) {
  for (CGVKenum mode : {CG_VK_RUN_GRAPHICS, CG_VK_RUN_COMPUTE}) {
    Frames f(8);
    CGprogram p = keyFrame(f);
    ASSERT_TRUE(p);
    cgSetParameter1f(named(p, "keyFrameBlend"), 0.0f);
    run(p, mode, 8);
    const Frames original = f;
    for (float& x : f.a) x += 10.0f;  // changed in place: the device keeps what it read
    cgSetParameter1f(named(p, "keyFrameBlend"), 0.0f);
    run(p, mode, 8);
    expectFormula(original, outputs(p, 8).position, 0.0f);
    cgVKSetParameterPointer(named(p, "positionA"), 3, 0, f.a.data());  // the same pointer, read again
    run(p, mode, 8);
    expectFormula(f, outputs(p, 8).position, 0.0f);
    cgDestroyProgram(p);
  }
}

TEST_F(CgBatchTest, StridedArraysInBothForms) {
  constexpr int kCount = 40;
  Frames f(kCount);
  // A and B positions interleaved with the colour, 10 floats a vertex; uv
  // sits in a 3-float record with a spare.
  std::vector<float> interleaved, uv3;
  for (int v = 0; v < kCount; ++v) {
    interleaved.insert(interleaved.end(), f.a.begin() + v * 3, f.a.begin() + v * 3 + 3);
    interleaved.insert(interleaved.end(), f.b.begin() + v * 3, f.b.begin() + v * 3 + 3);
    interleaved.insert(interleaved.end(), f.color.begin() + v * 4, f.color.begin() + v * 4 + 4);
    uv3.insert(uv3.end(), {f.uv[v * 2], f.uv[v * 2 + 1], -1.0f});
  }
  Outputs out[2];
  const CGVKenum modes[2] = {CG_VK_RUN_GRAPHICS, CG_VK_RUN_COMPUTE};
  for (int m = 0; m < 2; ++m) {
    CGprogram p = keyFrame(f);
    ASSERT_TRUE(p);
    const int stride = 10 * sizeof(float);
    cgVKSetParameterPointer(named(p, "positionA"), 3, stride, interleaved.data());
    cgVKSetParameterPointer(named(p, "positionB"), 3, stride, interleaved.data() + 3);
    cgVKSetParameterPointer(named(p, "color"), 4, stride, interleaved.data() + 6);
    cgVKSetParameterPointer(named(p, "texCoord"), 2, 3 * sizeof(float), uv3.data());
    cgSetParameter1f(named(p, "keyFrameBlend"), 0.625f);
    run(p, modes[m], kCount);
    out[m] = outputs(p, kCount);
    expectFormula(f, out[m].position, 0.625f);
    EXPECT_EQ(out[m].color, f.color);
    EXPECT_EQ(out[m].uv, f.uv);
  }
  expectSame(out[0].position, out[1].position, "oPosition");
}

TEST_F(CgBatchTest, RunModeMisuse) {
  cgVKSetRunMode(ctx, CG_VK_RUN_NONE);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  cgVKSetRunMode(ctx, static_cast<CGVKenum>(CG_VK_RGBA8));
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  EXPECT_EQ(cgVKGetRunMode(ctx), CG_VK_RUN_AUTO);  // unchanged
  cgVKSetRunMode(nullptr, CG_VK_RUN_COMPUTE);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  EXPECT_EQ(cgVKGetRunMode(nullptr), CG_VK_RUN_NONE);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  cgVKSetComputeThreshold(ctx, 0);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKSetComputeThreshold(ctx, -5);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgVKGetComputeThreshold(ctx), 4096);
  cgVKSetComputeThreshold(nullptr, 10);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  EXPECT_EQ(cgVKGetComputeThreshold(nullptr), 0);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);

  CGcontext gone = cgCreateContext();
  cgDestroyContext(gone);
  cgVKSetRunMode(gone, CG_VK_RUN_GRAPHICS);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  cgVKSetComputeThreshold(gone, 10);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);

  EXPECT_EQ(cgVKGetLastRunMode(nullptr), CG_VK_RUN_NONE);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
  Frames f(4);
  CGprogram p = keyFrame(f);
  ASSERT_TRUE(p);
  cgDestroyProgram(p);
  EXPECT_EQ(cgVKGetLastRunMode(p), CG_VK_RUN_NONE);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
  // A parameter handle is not a program handle.
  CGprogram q = keyFrame(f);
  EXPECT_EQ(cgVKGetLastRunMode(reinterpret_cast<CGprogram>(named(q, "positionA"))), CG_VK_RUN_NONE);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
}
