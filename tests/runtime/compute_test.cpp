// Batch execution as compute (RunMode::Compute and Auto) on lavapipe with
// the validation layer on: the seed's C6E3v_keyFrame and C6E4v_litKeyFrame
// over a few thousand vertices give the graphics (transform feedback)
// path's values, within 1 ulp, and the formula computed on the CPU.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>

#include "runtime/support.h"
#include "support/floats.h"
#include "vulkan/device.h"

namespace cgvk {
namespace {

using namespace cgvk::test;

constexpr uint32_t kVertices = 3001;  // not a multiple of the workgroup size

const std::vector<float> kMatrix = {1.2f, 0.1f, 0.3f, 0.5f, 0.0f, 1.6f, -0.2f, 0.25f,
                                    0.0f, 0.0f, -1.02f, -0.2f, 0.0f, 0.05f, -1.0f, 0.0f};

// Deterministic values in [lo, hi), none of them zero by construction of the mix.
std::vector<float> values(size_t n, uint32_t seed, float lo, float hi) {
  std::vector<float> v(n);
  uint32_t x = seed * 2654435761u + 12345u;
  for (size_t i = 0; i < n; ++i) {
    x = x * 1664525u + 1013904223u;
    v[i] = lo + (hi - lo) * float(x >> 8) / float(1u << 24);
  }
  return v;
}

void expectWithinOneUlp(const std::vector<float>& graphics, const std::vector<float>& compute, const char* what) {
  ASSERT_EQ(graphics.size(), compute.size()) << what;
  size_t bad = 0;
  for (size_t i = 0; i < graphics.size(); ++i) {
    if (ulps(graphics[i], compute[i]) > 1) {
      if (++bad <= 5) ADD_FAILURE() << what << "[" << i << "]: graphics " << graphics[i] << ", compute " << compute[i];
    }
  }
  EXPECT_EQ(bad, 0u) << what;
}

std::string sample(const char* name) { return sourcePath(std::string("samples/keyframe/") + name); }

struct KeyFrameData {
  std::vector<float> a = values(kVertices * 3, 1, -2, 2), b = values(kVertices * 3, 2, -2, 2);
  std::vector<float> na = values(kVertices * 3, 3, -1, 1), nb = values(kVertices * 3, 4, -1, 1);
  std::vector<float> color = values(kVertices * 4, 5, 0, 1), uv = values(kVertices * 2, 6, 0, 1);
};

void bindKeyFrame(VertexProgram& p, const KeyFrameData& d, float blend) {
  p.setInput("POSITION", d.a, 3);
  p.setInput("positionB", d.b, 3);
  p.setInput("COLOR", d.color, 4);
  p.setInput("TEXCOORD0", d.uv, 2);
  p.setUniform("keyFrameBlend", {blend});
  p.setUniform("modelViewProj", kMatrix);
}

// C6E3v's oPosition by the formula on the CPU: the matrix times
// (lerp(positionA, positionB, blend), 1).
void expectKeyFrameClip(const std::vector<float>& clip, const KeyFrameData& d, float blend) {
  ASSERT_EQ(clip.size(), size_t(kVertices) * 4);
  for (uint32_t v = 0; v < kVertices; ++v) {
    float p[4] = {0, 0, 0, 1};
    for (int k = 0; k < 3; ++k) p[k] = d.a[v * 3 + k] + blend * (d.b[v * 3 + k] - d.a[v * 3 + k]);
    for (int r = 0; r < 4; ++r) {
      float want = 0;
      for (int k = 0; k < 4; ++k) want += kMatrix[r * 4 + k] * p[k];
      ASSERT_NEAR(clip[v * 4 + r], want, 1e-5f) << "vertex " << v << " row " << r;
    }
  }
}

TEST(Compute, KeyFrameEqualsGraphicsAndFormula) {
  auto device = validatedDevice();
  CompileOptions options;
  options.entry = "C6E3v_keyFrame";
  auto graphics = VertexProgram::fromFile(device, sample("C6E3v_keyFrame.cg"), options);
  auto compute = VertexProgram::fromFile(device, sample("C6E3v_keyFrame.cg"), options, {RunMode::Compute});
  KeyFrameData d;
  for (float blend : {0.25f, 0.8f}) {  // the second run rewrites only the uniform
    bindKeyFrame(*graphics, d, blend);
    if (blend == 0.25f) bindKeyFrame(*compute, d, blend);
    else compute->setUniform("keyFrameBlend", {blend});
    graphics->run(kVertices);
    compute->run(kVertices);
    ASSERT_EQ(compute->vertexCount(), kVertices);
    for (const char* out : {"oPosition", "oTexCoord", "oColor"})
      expectWithinOneUlp(graphics->output(out), compute->output(out), out);

    expectKeyFrameClip(compute->output("oPosition"), d, blend);
    EXPECT_EQ(compute->output("oColor"), d.color);
    EXPECT_EQ(compute->output("TEXCOORD0"), d.uv);
  }
  EXPECT_TRUE(device->validationMessages().empty());
}

TEST(Compute, LitKeyFrameEqualsGraphicsAndFormula) {
  auto device = validatedDevice();
  CompileOptions options;
  options.entry = "C6E4v_litKeyFrame";
  KeyFrameData d;
  const float blend = 0.4f, eye[3] = {0, 0, 5}, light[3] = {3, 4, 2}, lightColor[4] = {1, 0.9f, 0.8f, 1};
  const float shininess = 12, ambient = 0.1f;
  std::vector<std::vector<float>> results[2];
  for (RunMode mode : {RunMode::Graphics, RunMode::Compute}) {
    auto p = VertexProgram::fromFile(device, sample("C6E4v_litKeyFrame.cg"), options, {mode});
    p->setInput("POSITION", d.a, 3);
    p->setInput("NORMAL", d.na, 3);
    p->setInput("TEXCOORD1", d.b, 3);
    p->setInput("TEXCOORD2", d.nb, 3);
    p->setInput("TEXCOORD0", d.uv, 2);
    p->setUniform("keyFrameBlend", {blend});
    p->setUniform("modelViewProj", kMatrix);
    p->setUniform("light.eyePosition", std::span<const float>(eye, 3));
    p->setUniform("light.lightPosition", std::span<const float>(light, 3));
    p->setUniform("light.lightColor", std::span<const float>(lightColor, 4));
    p->setUniform("light.specularExponent", {shininess});
    p->setUniform("light.ambient", {ambient});
    p->run(kVertices);
    for (const char* out : {"oPosition", "oTexCoord", "color"})
      results[mode == RunMode::Compute].push_back(p->output(out));
  }
  expectWithinOneUlp(results[0][0], results[1][0], "oPosition");
  expectWithinOneUlp(results[0][1], results[1][1], "oTexCoord");
  expectWithinOneUlp(results[0][2], results[1][2], "color");

  // The lighting formula in double precision; normalize and pow carry the
  // Vulkan bounds, so compare relatively.
  const std::vector<float>& color = results[1][2];
  for (uint32_t v = 0; v < kVertices; ++v) {
    double pos[3], n[3], len = 0;
    for (int k = 0; k < 3; ++k) {
      pos[k] = d.a[v * 3 + k] + double(blend) * (d.b[v * 3 + k] - d.a[v * 3 + k]);
      n[k] = d.na[v * 3 + k] + double(blend) * (d.nb[v * 3 + k] - d.na[v * 3 + k]);
      len += n[k] * n[k];
    }
    auto unit = [](double* x) {
      double l = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      for (int k = 0; k < 3; ++k) x[k] /= l;
    };
    if (len < 1e-6) continue;  // a nearly zero normal amplifies rounding without bound
    unit(n);
    double l[3], e[3], h[3];
    for (int k = 0; k < 3; ++k) l[k] = light[k] - pos[k], e[k] = eye[k] - pos[k];
    unit(l);
    unit(e);
    for (int k = 0; k < 3; ++k) h[k] = l[k] + e[k];
    unit(h);
    double diffuse = std::max(0.0, l[0] * n[0] + l[1] * n[1] + l[2] * n[2]);
    double specular = std::pow(std::max(0.0, h[0] * n[0] + h[1] * n[1] + h[2] * n[2]), double(shininess));
    for (int k = 0; k < 4; ++k) {
      double want = lightColor[k] * (ambient + diffuse + specular);
      ASSERT_NEAR(color[v * 4 + k], want, 1e-3 * std::max(1.0, std::fabs(want))) << "vertex " << v << " component " << k;
    }
  }
  EXPECT_TRUE(device->validationMessages().empty());
}

TEST(Compute, AutoPicksComputeForLargeRunsAndGraphicsForSmallOnes) {
  auto device = validatedDevice();
  CompileOptions options;
  options.entry = "C6E3v_keyFrame";
  auto program = VertexProgram::fromFile(device, sample("C6E3v_keyFrame.cg"), options, {RunMode::Auto, 1000});
  EXPECT_THROW(program->output("oPosition"), Error);  // no run yet
  KeyFrameData d;
  bindKeyFrame(*program, d, 0.5f);
  program->run(10);
  std::vector<float> small = program->output("oPosition");
  program->run(kVertices);
  std::vector<float> large = program->output("oPosition");
  ASSERT_EQ(small.size(), 40u);
  ASSERT_EQ(large.size(), size_t(kVertices) * 4);
  expectWithinOneUlp(small, std::vector<float>(large.begin(), large.begin() + 40), "oPosition");
  EXPECT_EQ(program->vertexCount(), kVertices);
}

TEST(Compute, GrowsBuffersAndDefaultsMissingComponents) {
  auto device = validatedDevice();
  CompileOptions options;
  options.entry = "C6E3v_keyFrame";
  auto program = VertexProgram::fromFile(device, sample("C6E3v_keyFrame.cg"), options, {RunMode::Compute});
  KeyFrameData d;
  std::vector<float> a2 = {1, 2, 3, 4};  // two vertices of 2 components: z reads 0
  program->setInput("POSITION", a2, 2);
  program->setInput("positionB", a2, 2);
  program->setInput("COLOR", std::vector<float>{0.5f, 0.25f}, 1);  // (r, 0, 0, 1)
  program->setInput("TEXCOORD0", a2, 2);
  program->setUniform("modelViewProj", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  program->run(2);
  EXPECT_EQ(program->output("oPosition"), (std::vector<float>{1, 2, 0, 1, 3, 4, 0, 1}));
  EXPECT_EQ(program->output("oColor"), (std::vector<float>{0.5f, 0, 0, 1, 0.25f, 0, 0, 1}));
  EXPECT_THROW(program->run(3), Error);  // inputs hold two vertices
  bindKeyFrame(*program, d, 0);          // larger buffers now
  program->run(kVertices);
  EXPECT_EQ(program->output("oColor"), d.color);
  program->run(0);
  EXPECT_TRUE(program->output("oColor").empty());
  EXPECT_TRUE(device->validationMessages().empty());
}

// DeviceOptions::spinMicroseconds: the default (kSpinAuto) polls on GPUs
// only (device.cpp: 2000 us where the host has more than one core), so on
// lavapipe, a CPU device, it sleeps at once; a value set stays.
TEST(Compute, DeviceSpinsByDefaultOnlyOnGpus) {
  auto device = std::dynamic_pointer_cast<vk::VulkanDevice>(validatedDevice());
  ASSERT_NE(device, nullptr);
  if (device->info().type == "cpu" || std::thread::hardware_concurrency() <= 1)
    EXPECT_EQ(device->spinMicroseconds(), 0u) << device->info().name;
  else
    EXPECT_EQ(device->spinMicroseconds(), 2000u) << device->info().name;
  DeviceOptions set = validatedOptions();
  set.spinMicroseconds = 150;
  EXPECT_EQ(std::dynamic_pointer_cast<vk::VulkanDevice>(Device::create(set))->spinMicroseconds(), 150u);
}

// DeviceOptions::timestamps: each submit's time on the device, more than
// nothing and at most the host's time around the run; without it, none.
// DeviceOptions::spinMicroseconds: the run polls for its end first and
// gives the same values.
TEST(Compute, DeviceTimesEachSubmitAndWaitsBySpinningWhenAsked) {
  DeviceOptions timed = validatedOptions();
  timed.timestamps = true;
  timed.spinMicroseconds = 2000;
  auto device = Device::create(timed);
  EXPECT_LT(device->lastDeviceSeconds(), 0);  // nothing submitted yet
  CompileOptions options;
  options.entry = "C6E3v_keyFrame";
  auto program = VertexProgram::fromFile(device, sample("C6E3v_keyFrame.cg"), options, {RunMode::Compute});
  KeyFrameData d;
  bindKeyFrame(*program, d, 0);
  constexpr int kRuns = 3;
  for (int i = 0; i < kRuns; ++i) {
    const auto start = std::chrono::steady_clock::now();
    program->run(kVertices);
    const double host = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double onDevice = device->lastDeviceSeconds();
    EXPECT_GT(onDevice, 0) << "run " << i;
    EXPECT_LE(onDevice, host) << "run " << i;
  }
  EXPECT_EQ(program->output("oColor"), d.color);  // the formula's: COLOR passes through
  expectKeyFrameClip(program->output("oPosition"), d, 0);
  EXPECT_TRUE(device->validationMessages().empty());

  auto untimed = validatedDevice();
  auto plain = VertexProgram::fromFile(untimed, sample("C6E3v_keyFrame.cg"), options, {RunMode::Compute});
  bindKeyFrame(*plain, d, 0);
  plain->run(kVertices);
  EXPECT_LT(untimed->lastDeviceSeconds(), 0);
  EXPECT_EQ(plain->output("oPosition"), program->output("oPosition"));
}

// Inputs travel as texels of their own kind and width (R32_SINT, R32G32_SINT,
// R32_UINT, R32G32B32A32_SINT; a float3 as R32G32B32A32_SFLOAT): the values
// come back exactly, on both paths.
TEST(Compute, IntegerInputsOfEveryWidth) {
  auto device = validatedDevice();
  const char* source =
      "void main(int a : TEXCOORD0, int2 b : TEXCOORD1, uint u : TEXCOORD2, int4 q : TEXCOORD3,\n"
      "          float3 p : POSITION, out float4 oPos : POSITION, out int4 oi : TEXCOORD0) {\n"
      "  oPos = float4(p, 1);\n"
      "  oi = int4(a * 3, b.x - b.y, int(u) + 1, q.x * q.w - q.y + q.z);\n"
      "}\n";
  CompileOptions options;
  const std::vector<int32_t> a = {1, -7, 2147483}, b = {5, 9, -3, 4, 100000, -100000}, u = {0, 65536, 2000000000},
                             q = {1, 2, 3, 4, -5, 6, -7, 8, 9, 10, 11, -12};
  const std::vector<float> p = {0.5f, -1.25f, 3, 1e-3f, 2e6f, -0.0f, 7, 8, 9};
  for (RunMode mode : {RunMode::Compute, RunMode::Graphics}) {
    auto program = VertexProgram::fromSource(device, source, "ints.cg", options, {mode});
    program->setInput("TEXCOORD0", a, 1);
    program->setInput("TEXCOORD1", b, 2);
    program->setInput("TEXCOORD2", u, 1);
    program->setInput("TEXCOORD3", q, 4);
    program->setInput("POSITION", p, 3);
    program->run(3);
    // By hand: (3a, bx - by, u + 1, qx*qw - qy + qz) for each vertex.
    EXPECT_EQ(program->outputInts("oi"), (std::vector<int32_t>{3, -4, 1, 5, -21, -7, 65537, -53, 6442449, 200000,
                                                               2000000001, -107}));
    EXPECT_EQ(program->output("oPos"), (std::vector<float>{0.5f, -1.25f, 3, 1, 1e-3f, 2e6f, -0.0f, 1, 7, 8, 9, 1}));
  }
  EXPECT_TRUE(device->validationMessages().empty());
}

// Where the device's memory is not host-cached (a discrete GPU's), outputs
// are copied into host-cached memory on the first read after a run. The
// copy, forced here on lavapipe, gives each run's own values in both modes:
// a second read of the same run, a run with new inputs, a shorter run.
const char* const kTwoOutputs =
    "void main(float3 p : POSITION, int k : TEXCOORD0, out float4 oPos : POSITION, out int2 oi : TEXCOORD0) {\n"
    "  oPos = float4(p * 2, p.x - p.y);\n"
    "  oi = int2(k + 1, -k);\n"
    "}\n";

TEST(Compute, OutputsReadThroughAHostCopyAreEachRunsOwn) {
  auto device = validatedDevice();
  std::dynamic_pointer_cast<vk::VulkanDevice>(device)->setStagesReadback(true);
  for (RunMode mode : {RunMode::Compute, RunMode::Graphics}) {
    auto program = VertexProgram::fromSource(device, kTwoOutputs, "staged.cg", CompileOptions{}, {mode});
    program->setInput("POSITION", std::vector<float>{1, 2, 3, -4, 0.5f, 8, 10, 20, 30}, 3);
    program->setInput("TEXCOORD0", std::vector<int32_t>{7, -3, 100}, 1);
    program->run(3);
    // By hand: (2p, px - py) and (k + 1, -k).
    const std::vector<float> first = {2, 4, 6, -1, -8, 1, 16, -4.5f, 20, 40, 60, -10};
    EXPECT_EQ(program->output("oPos"), first);
    EXPECT_EQ(program->output("oPos"), first);  // the same run read again
    EXPECT_EQ(program->outputInts("oi"), (std::vector<int32_t>{8, -7, -2, 3, 101, -100}));
    program->setInput("POSITION", std::vector<float>{0.25f, 1, -2, 3, 3, 3}, 3);
    program->setInput("TEXCOORD0", std::vector<int32_t>{0, 41}, 1);
    program->run(2);
    EXPECT_EQ(program->output("oPos"), (std::vector<float>{0.5f, 2, -4, -0.75f, 6, 6, 6, 0}));
    EXPECT_EQ(program->outputInts("oi"), (std::vector<int32_t>{1, 0, 42, -41}));
  }
  EXPECT_TRUE(device->validationMessages().empty());
}

// outputStrided() writes the first floats of each vertex into the caller's
// interleaved array and nothing else; integers arrive converted, as from
// output(); a width, stride or pointer it cannot use is an Error.
TEST(Compute, OutputStridedWritesOnlyEachVertexsFloats) {
  auto device = validatedDevice();
  for (RunMode mode : {RunMode::Compute, RunMode::Graphics}) {
    auto program = VertexProgram::fromSource(device, kTwoOutputs, "strided.cg", CompileOptions{}, {mode});
    program->setInput("POSITION", std::vector<float>{1, 2, 3, -4, 0.5f, 8}, 3);
    program->setInput("TEXCOORD0", std::vector<int32_t>{7, -3}, 1);
    program->run(2);
    std::vector<float> array(2 * 5, -99.0f);  // 5 floats a vertex: 3 of oPos, 2 of oi
    program->outputStrided("oPos", array.data(), 3, 5 * sizeof(float));
    program->outputStrided("TEXCOORD0", array.data() + 3, 2, 5 * sizeof(float));
    // By hand: 2p, then (k + 1, -k).
    EXPECT_EQ(array, (std::vector<float>{2, 4, 6, 8, -7, -8, 1, 16, -2, 3}));
    std::vector<float> packed(2, -99.0f);
    program->outputStrided("oPos", packed.data(), 1, 0);
    EXPECT_EQ(packed, (std::vector<float>{2, -8}));
    EXPECT_THROW(program->outputStrided("oPos", array.data(), 5, 0), Error);
    EXPECT_THROW(program->outputStrided("oPos", array.data(), 0, 0), Error);
    EXPECT_THROW(program->outputStrided("oPos", array.data(), 3, 8), Error);
    EXPECT_THROW(program->outputStrided("oPos", nullptr, 3, 0), Error);
    EXPECT_THROW(program->outputStrided("oNothing", array.data(), 1, 0), Error);
  }
  EXPECT_TRUE(device->validationMessages().empty());
}

// uint inputs and uniforms take their whole range through the uint32_t
// overloads; an int input refuses what it cannot hold.
TEST(Compute, UnsignedValuesAboveTwoToThe31) {
  auto device = validatedDevice();
  const char* source =
      "void main(uint u : TEXCOORD0, int i : TEXCOORD1, float4 p : POSITION, uniform uint k,\n"
      "          out float4 oPos : POSITION, out uint ou : TEXCOORD0) {\n"
      "  oPos = p;\n"
      "  ou = u + k + uint(i);\n"
      "}\n";
  CompileOptions options;
  const std::vector<uint32_t> u = {7, 4000000000u, 4294967295u}, k = {3000000000u};
  const std::vector<int32_t> i = {1, 2, 3};
  const std::vector<float> p(12, 1.0f);
  for (RunMode mode : {RunMode::Compute, RunMode::Graphics}) {
    auto program = VertexProgram::fromSource(device, source, "uints.cg", options, {mode});
    program->setInput("TEXCOORD0", u, 1);
    program->setInput("TEXCOORD1", i, 1);
    program->setInput("POSITION", p, 4);
    program->setUniform("k", k);
    program->run(3);
    // By hand, modulo 2^32: 7 + 3e9 + 1; 4e9 + 3e9 + 2 - 2^32; 2^32 - 1 + 3e9 + 3 - 2^32.
    EXPECT_EQ(program->outputInts("ou"),
              (std::vector<int32_t>{int32_t(3000000008u), int32_t(2705032706u), int32_t(3000000002u)}));
    EXPECT_THROW(program->setInput("TEXCOORD1", std::vector<uint32_t>{1, 2147483648u, 3}, 1), Error);
    EXPECT_THROW(program->setInput("TEXCOORD0", std::vector<int32_t>{1, -2, 3}, 1), Error);
  }
  EXPECT_TRUE(device->validationMessages().empty());
}

// Every batch shape (vertices an invocation, 32- or 64-bit stores) gives the
// values worked by hand, for outputs of 1 to 4 words of each kind, for
// counts that leave the last invocation part full; a static global starts
// afresh for each vertex, as it does in a draw. The runtime's own pick for
// lavapipe, a CPU device, is four vertices, with the store width its probe
// measured (StoreWidthComesFromTheEnvironmentOrTheProbe).
TEST(Compute, EveryBatchShapeGivesTheFormulasValues) {
  auto device = validatedDevice();
  const char* source =
      "static float counter = 1;\n"
      "void main(float4 p : POSITION, float3 n : NORMAL, int i : TEXCOORD0, uint u : TEXCOORD1,\n"
      "          float2 t : TEXCOORD2, int3 k : TEXCOORD3, float w : TEXCOORD4,\n"
      "          out float4 oPos : POSITION, out float3 oN : TEXCOORD0, out float2 o2 : TEXCOORD1,\n"
      "          out float f : TEXCOORD2, out int oi : TEXCOORD3, out uint ou : TEXCOORD4, out int2 oi2 : TEXCOORD5,\n"
      "          out int3 ok : TEXCOORD6) {\n"
      "  counter += p.x;\n"
      "  oPos = p * counter;\n"
      "  oN = n;\n"
      "  o2 = p.yz + t * w;\n"
      "  ok = k + int3(1, 2, 3);\n"
      "  f = counter;\n"
      "  oi = i * 2;\n"
      "  ou = u + 1;\n"
      "  oi2 = int2(i, -i);\n"
      "}\n";
  constexpr uint32_t kMost = 1031;
  const std::vector<float> p = values(kMost * 4, 7, -3, 3), n = values(kMost * 3, 8, -1, 1);
  std::vector<int32_t> i(kMost);
  std::vector<uint32_t> u(kMost);
  for (uint32_t v = 0; v < kMost; ++v) i[v] = int32_t(v * 7919 % 20011) - 10000, u[v] = 4000000000u + v;
  // t is bound with one component a vertex: its y reads 0. Powers of two
  // keep t * w + p exact.
  std::vector<float> t(kMost), w(kMost);
  std::vector<int32_t> k(kMost * 3);
  for (uint32_t v = 0; v < kMost; ++v) {
    t[v] = float(int(v % 13) - 6), w[v] = v % 3 == 0 ? 0.5f : 2.0f;
    for (int c = 0; c < 3; ++c) k[v * 3 + c] = int32_t(v * 31 + c * 1000) - 20000;
  }
  CompileOptions options;
  options.vertexMode = VertexOutputMode::Compute;
  struct Shape {
    uint32_t vertices;
    bool wide;
    uint32_t localSize;  // 0: the compiler's 64
  };
  for (const Shape& shape : {Shape{1, false, 0}, Shape{1, true, 0}, Shape{2, false, 0}, Shape{2, true, 0},
                             Shape{4, false, 0}, Shape{4, true, 0}, Shape{1, false, 256}, Shape{4, true, 256}}) {
    const uint32_t vertices = shape.vertices;
    const bool wide = shape.wide;
    options.computeVertices = vertices;
    options.computeWideStores = wide;
    options.computeLocalSize = shape.localSize;
    auto program = VertexProgram::fromCompiledCompute(device, compile(source, "shapes.cg", options));
    program->setInput("POSITION", p, 4);
    program->setInput("NORMAL", n, 3);
    program->setInput("TEXCOORD0", i, 1);
    program->setInput("TEXCOORD1", u, 1);
    program->setInput("TEXCOORD2", t, 1);
    program->setInput("TEXCOORD3", k, 3);
    program->setInput("TEXCOORD4", w, 1);
    // Packed 4-word texels wherever the invocation's words fill them.
    for (const Varying& in : program->reflection().inputs)
      ASSERT_EQ(in.computeTexelWords, in.type.components() * vertices % 4 == 0 ? 4u : in.type.components())
          << in.name << ", " << vertices;
    for (uint32_t count : {1u, 2u, 3u, 5u, 258u, kMost}) {
      const std::string what = std::to_string(vertices) + (wide ? " wide, " : ", ") + "local " +
                               std::to_string(shape.localSize) + ", " + std::to_string(count);
      program->run(count);
      std::vector<float> oPos = program->output("oPos"), oN = program->output("oN"), o2 = program->output("o2"),
                         f = program->output("f");
      std::vector<int32_t> oi = program->outputInts("oi"), ou = program->outputInts("ou"),
                           oi2 = program->outputInts("oi2"), ok = program->outputInts("ok");
      ASSERT_EQ(oPos.size(), count * 4u) << what;
      ASSERT_EQ(ou.size(), count) << what;
      for (uint32_t v = 0; v < count; ++v) {
        const float counter = 1.0f + p[v * 4];
        for (int k = 0; k < 4; ++k) ASSERT_EQ(oPos[v * 4 + k], p[v * 4 + k] * counter) << what << ", vertex " << v;
        for (int k = 0; k < 3; ++k) ASSERT_EQ(oN[v * 3 + k], n[v * 3 + k]) << what;
        ASSERT_EQ(o2[v * 2], p[v * 4 + 1] + t[v] * w[v]) << what;
        ASSERT_EQ(o2[v * 2 + 1], p[v * 4 + 2]) << what;
        for (int c = 0; c < 3; ++c) ASSERT_EQ(ok[v * 3 + c], k[v * 3 + c] + c + 1) << what;
        ASSERT_EQ(f[v], counter) << what;
        ASSERT_EQ(oi[v], 2 * i[v]) << what;
        ASSERT_EQ(uint32_t(ou[v]), u[v] + 1) << what;
        ASSERT_EQ(oi2[v * 2], i[v]) << what;
        ASSERT_EQ(oi2[v * 2 + 1], -i[v]) << what;
      }
    }
  }
  options.computeVertices = 0;
  options.computeLocalSize = 0;
  options.entry = "C6E3v_keyFrame";
  auto picked = VertexProgram::fromFile(device, sample("C6E3v_keyFrame.cg"), options, {RunMode::Compute});
  // computeOptions: four vertices an invocation and 256 invocations a group
  // on a CPU device, the compiler's one and 64 on others.
  const bool cpu = device->info().type == "cpu";
  EXPECT_EQ(picked->reflection().computeVertices, cpu ? 4u : 1u);
  EXPECT_EQ(picked->reflection().computeLocalSize, cpu ? 256u : 64u);
  EXPECT_TRUE(device->validationMessages().empty());
}

// CGVK_COMPUTE_STORE_BITS sets a CPU device's store width; "probe" times
// both widths at the device's first compute program and decides once:
// later programs on that device take the same width. Unset, the width
// follows the processor (64 bits but on Intel's).
TEST(Compute, StoreWidthComesFromTheEnvironmentOrTheProbe) {
  if (testDeviceInfo().type != "cpu") GTEST_SKIP() << "about CPU devices, which " << testDeviceInfo().name << " is not";
  CompileOptions options;
  options.entry = "C6E3v_keyFrame";
  auto wideOn = [&](const std::shared_ptr<Device>& device) {
    return VertexProgram::fromFile(device, sample("C6E3v_keyFrame.cg"), options, {RunMode::Compute})
        ->reflection()
        .computeInt64;
  };
  struct Restore {
    std::string saved;
    bool had;
    Restore() : had(std::getenv("CGVK_COMPUTE_STORE_BITS") != nullptr) {
      if (had) saved = std::getenv("CGVK_COMPUTE_STORE_BITS");
    }
    ~Restore() {
      if (had) setenv("CGVK_COMPUTE_STORE_BITS", saved.c_str(), 1);
      else unsetenv("CGVK_COMPUTE_STORE_BITS");
    }
  } restore;
  setenv("CGVK_COMPUTE_STORE_BITS", "32", 1);
  EXPECT_FALSE(wideOn(validatedDevice()));
  setenv("CGVK_COMPUTE_STORE_BITS", "64", 1);
  EXPECT_TRUE(wideOn(validatedDevice()));
  setenv("CGVK_COMPUTE_STORE_BITS", "48", 1);
  try {
    wideOn(validatedDevice());
    ADD_FAILURE() << "CGVK_COMPUTE_STORE_BITS=48 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected 32, 64 or probe"), std::string::npos) << e.what();
  }
  setenv("CGVK_COMPUTE_STORE_BITS", "probe", 1);
  auto device = validatedDevice();
  const bool measured = wideOn(device);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(wideOn(device), measured) << "program " << i + 2;
  EXPECT_TRUE(device->validationMessages().empty());
  unsetenv("CGVK_COMPUTE_STORE_BITS");
  std::string vendor;
  for (std::ifstream cpuinfo("/proc/cpuinfo"); std::getline(cpuinfo, vendor);)
    if (vendor.rfind("vendor_id", 0) == 0) break;
  if (vendor.find("GenuineIntel") != std::string::npos) {
    EXPECT_FALSE(wideOn(validatedDevice())) << vendor;
  } else if (vendor.find("AuthenticAMD") != std::string::npos) {
    EXPECT_TRUE(wideOn(validatedDevice())) << vendor;
  }
}

// A run longer than one dispatch covers goes out in several, each with its
// inputs' views and outputs' ranges at an offset. lavapipe allows 65,535
// workgroups a dispatch: 65,535 * 64 invocations * 4 vertices = 16,776,960,
// so this count takes two, the second 1,029 vertices (a last invocation
// only partly full).
TEST(Compute, RunsLongerThanOneDispatchTakesSeveral) {
  auto device = validatedDevice();
  CompileOptions options;
  options.vertexMode = VertexOutputMode::Compute;
  options.computeVertices = 4;
  options.computeWideStores = true;
  auto program = VertexProgram::fromCompiledCompute(
      device, compile("void main(float x : TEXCOORD0, float2 n : NORMAL, out float f : TEXCOORD0) {\n"
                      "  f = x * 2 + n.y;\n"
                      "}\n",
                      "long.cg", options));
  constexpr uint32_t kCount = 65535u * 64u * 4u + 1029u;
  std::vector<float> x(kCount), n(size_t(kCount) * 2);
  for (uint32_t v = 0; v < kCount; ++v) x[v] = float(v % 65536), n[2 * v] = 0, n[2 * v + 1] = float(v >> 16);
  program->setInput("TEXCOORD0", x, 1);
  program->setInput("NORMAL", n, 2);
  program->run(kCount);
  std::vector<float> f = program->output("f");
  ASSERT_EQ(f.size(), kCount);
  for (uint32_t v = 0; v < kCount; ++v) ASSERT_EQ(f[v], float(v % 65536) * 2 + float(v >> 16)) << "vertex " << v;
  EXPECT_TRUE(device->validationMessages().empty());
}

TEST(Compute, RejectsModulesNotCompiledForIt) {
  auto device = validatedDevice();
  CompileOptions options;
  options.entry = "C6E3v_keyFrame";
  options.vertexMode = VertexOutputMode::TransformFeedback;
  try {
    VertexProgram::fromCompiledCompute(device, compileFile(sample("C6E3v_keyFrame.cg"), options));
    FAIL() << "a capture module was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("VertexOutputMode::Compute"), std::string::npos) << e.what();
  }
  options.vertexMode = VertexOutputMode::Compute;
  CompileResult odd = compileFile(sample("C6E3v_keyFrame.cg"), options);
  odd.reflection.computeVertices = 3;
  try {
    VertexProgram::fromCompiledCompute(device, odd);
    FAIL() << "3 vertices an invocation were accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected 1, 2 or 4"), std::string::npos) << e.what();
  }
  // A workgroup past what any device allows (Vulkan devices give 1,024
  // invocations or so) is refused before Vulkan sees it.
  options.computeLocalSize = 1u << 20;
  try {
    VertexProgram::fromCompiledCompute(device, compileFile(sample("C6E3v_keyFrame.cg"), options));
    FAIL() << "a workgroup of 1,048,576 invocations was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("the program's workgroup has 1048576 invocations; the device allows ", 0), 0u)
        << e.what();
  }
  EXPECT_TRUE(device->validationMessages().empty());
}

}  // namespace
}  // namespace cgvk

namespace cgvk {
namespace {

// cgvk-run --mode: every mode prints the same outputs for the seed's job.
TEST(Compute, CgvkRunModesPrintTheSameOutputs) {
  const std::string command = test::binPath("cgvk-run") + " " +
                              test::sourcePath("samples/keyframe/C6E4v_litKeyFrame.cg") + " -entry C6E4v_litKeyFrame --job " +
                              test::sourcePath("samples/keyframe/litKeyFrame.job.json") + " --validation --mode ";
  std::string graphics, compute, automatic, bad;
  ASSERT_EQ(test::runCommand(command + "graphics", &graphics), 0) << graphics;
  ASSERT_EQ(test::runCommand(command + "compute", &compute), 0) << compute;
  ASSERT_EQ(test::runCommand(command + "auto", &automatic), 0) << automatic;
  EXPECT_EQ(graphics, compute);
  EXPECT_EQ(graphics, automatic);
  EXPECT_EQ(test::runCommand(command + "fast", &bad), 2);
  EXPECT_NE(bad.find("--mode takes graphics, compute or auto"), std::string::npos) << bad;
}

}  // namespace
}  // namespace cgvk
