// cgVK: devices, vertex data bindings, runs and outputs on lavapipe with the
// validation layer on, checked against the seed programs' formulas on the CPU.
#include <thread>
#include <vector>

#include "capi/capi_support.h"
#include "support/device.h"

using namespace cgvk::test;

namespace {

constexpr int kVertices = 5;

// Key-frame data: A and B positions, colours and texture coordinates.
struct Frames {
  std::vector<float> a, b, color, uv;
  Frames() {
    for (int v = 0; v < kVertices; ++v) {
      a.insert(a.end(), {float(v), 1.0f - v, 0.5f * v});
      b.insert(b.end(), {-2.0f * v, 3.0f, float(v * v) / 4});
      color.insert(color.end(), {0.1f * v, 0.2f, 0.3f, 1.0f});
      uv.insert(uv.end(), {float(v) / kVertices, 1.0f - float(v) / kVertices});
    }
  }
};

class CgRunTest : public CgTest {
 protected:
  CGprogram keyFrame() { return boundKeyFrame(f.a.data(), f.b.data(), f.color.data(), f.uv.data()); }
  // Every output of a C6E3v run against lerp and the matrix product.
  void expectKeyFrame(CGprogram p, float blend) {
    std::vector<float> pos(kVertices * 4), uv(kVertices * 2), color(kVertices * 4);
    cgVKGetParameterOutput(named(p, "oPosition"), 4, 0, pos.data());
    cgVKGetParameterOutput(named(p, "oTexCoord"), 2, 0, uv.data());
    cgVKGetParameterOutput(named(p, "oColor"), 4, 0, color.data());
    EXPECT_NO_CG_ERROR();
    for (int v = 0; v < kVertices; ++v) {
      float mixed[3];
      for (int k = 0; k < 3; ++k) mixed[k] = f.a[v * 3 + k] + blend * (f.b[v * 3 + k] - f.a[v * 3 + k]);
      std::array<double, 4> want = transform(kMatrix, mixed);
      for (int k = 0; k < 4; ++k) EXPECT_TRUE(near(pos[v * 4 + k], want[k])) << v << "." << k << ": " << pos[v * 4 + k] << " vs " << want[k];
      for (int k = 0; k < 2; ++k) EXPECT_EQ(uv[v * 2 + k], f.uv[v * 2 + k]);
      for (int k = 0; k < 4; ++k) EXPECT_EQ(color[v * 4 + k], f.color[v * 4 + k]);
    }
  }
  Frames f;
};

}  // namespace

TEST_F(CgRunTest, DeviceIsLavapipeByDefault) {
  const char* name = cgVKGetDeviceString(ctx);
  ASSERT_TRUE(name) << cgGetLastErrorString(nullptr);
  // The context's device is the default one, which CGVK_DEVICE may choose.
  EXPECT_EQ(std::string(name), cgvk::test::testDeviceInfo().name);
  if (cgvk::test::onLavapipe()) {
    EXPECT_NE(std::string(name).find("llvmpipe"), std::string::npos) << name;
  }
  cgVKSetDevice(ctx, "0");  // too late: the device exists
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKSetValidation(ctx, CG_FALSE);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgVKGetDeviceString(nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);

  CGcontext other = cgCreateContext();
  cgVKSetDevice(other, "no such device anywhere");
  EXPECT_EQ(cgVKGetDeviceString(other), nullptr);
  EXPECT_CG_ERROR(CG_PROGRAM_LOAD_ERROR);
  cgDestroyContext(other);
}

TEST_F(CgRunTest, KeyFrameBlendMatchesTheFormula) {
  CGprogram p = keyFrame();
  ASSERT_TRUE(p);
  for (float blend : {0.0f, 0.3f, 1.0f}) {
    cgSetParameter1f(named(p, "keyFrameBlend"), blend);
    cgVKRunVertexProgram(p, kVertices);
    EXPECT_NO_CG_ERROR();
    EXPECT_EQ(cgVKGetVertexCount(p), kVertices);
    expectKeyFrame(p, blend);
  }
}

TEST_F(CgRunTest, StridedAndShortBindings) {
  CGprogram p = keyFrame();
  ASSERT_TRUE(p);
  // Position A interleaved with colour: 7 floats per vertex.
  std::vector<float> interleaved;
  for (int v = 0; v < kVertices; ++v) {
    interleaved.insert(interleaved.end(), f.a.begin() + v * 3, f.a.begin() + v * 3 + 3);
    interleaved.insert(interleaved.end(), f.color.begin() + v * 4, f.color.begin() + v * 4 + 4);
  }
  cgVKSetParameterPointer(named(p, "positionA"), 3, 7 * sizeof(float), interleaved.data());
  cgVKSetParameterPointer(named(p, "color"), 4, 7 * sizeof(float), interleaved.data() + 3);
  cgSetParameter1f(named(p, "keyFrameBlend"), 0.25f);
  cgVKRunVertexProgram(p, kVertices);
  EXPECT_NO_CG_ERROR();
  expectKeyFrame(p, 0.25f);

  // Two floats of position B: its z reads 0. Outputs read back strided too.
  std::vector<float> bxy;
  for (int v = 0; v < kVertices; ++v) bxy.insert(bxy.end(), {f.b[v * 3], f.b[v * 3 + 1]});
  cgVKSetParameterPointer(named(p, "positionB"), 2, 0, bxy.data());
  cgSetParameter1f(named(p, "keyFrameBlend"), 1.0f);
  cgVKRunVertexProgram(p, kVertices);
  std::vector<float> out(kVertices * 6, -7.0f);
  cgVKGetParameterOutput(named(p, "oPosition"), 2, 6 * sizeof(float), out.data());
  EXPECT_NO_CG_ERROR();
  for (int v = 0; v < kVertices; ++v) {
    const float b0[3] = {f.b[v * 3], f.b[v * 3 + 1], 0.0f};
    std::array<double, 4> want = transform(kMatrix, b0);
    EXPECT_TRUE(near(out[v * 6], want[0]));
    EXPECT_TRUE(near(out[v * 6 + 1], want[1]));
    EXPECT_EQ(out[v * 6 + 2], -7.0f);  // outside fsize: untouched
  }
}

TEST_F(CgRunTest, LitKeyFrameStructUniforms) {
  CGprogram p = seed("C6E4v_litKeyFrame.cg", "C6E4v_litKeyFrame");
  ASSERT_TRUE(p);
  std::vector<float> na, nb;
  for (int v = 0; v < kVertices; ++v) {
    na.insert(na.end(), {0.0f, 1.0f, 0.1f * v});
    nb.insert(nb.end(), {1.0f, 0.0f, 0.5f});
  }
  cgVKSetParameterPointer(named(p, "positionA"), 3, 0, f.a.data());
  cgVKSetParameterPointer(named(p, "positionB"), 3, 0, f.b.data());
  cgVKSetParameterPointer(named(p, "normalA"), 3, 0, na.data());
  cgVKSetParameterPointer(named(p, "normalB"), 3, 0, nb.data());
  cgVKSetParameterPointer(named(p, "texCoord"), 2, 0, f.uv.data());
  cgSetMatrixParameterfr(named(p, "modelViewProj"), kMatrix);
  const float blend = 0.4f, eye[3] = {0, 0, 5}, lightPos[3] = {3, 4, 2}, lightColor[4] = {1, 0.8f, 0.6f, 1};
  const float shininess = 8, ambient = 0.1f;
  cgSetParameter1f(named(p, "keyFrameBlend"), blend);
  cgSetParameter3fv(named(p, "light.eyePosition"), eye);
  cgSetParameter3fv(named(p, "light.lightPosition"), lightPos);
  cgSetParameter4fv(named(p, "light.lightColor"), lightColor);
  cgSetParameter1f(named(p, "light.specularExponent"), shininess);
  cgSetParameter1f(named(p, "light.ambient"), ambient);
  cgVKRunVertexProgram(p, kVertices);
  EXPECT_NO_CG_ERROR();
  std::vector<float> color(kVertices * 4);
  cgVKGetParameterOutput(named(p, "color"), 4, 0, color.data());
  for (int v = 0; v < kVertices; ++v) {
    double pos[3], n[3], l[3], e[3], h[3];
    for (int k = 0; k < 3; ++k) {
      pos[k] = f.a[v * 3 + k] + blend * (f.b[v * 3 + k] - f.a[v * 3 + k]);
      n[k] = na[v * 3 + k] + blend * (nb[v * 3 + k] - na[v * 3 + k]);
      l[k] = lightPos[k] - pos[k];
      e[k] = eye[k] - pos[k];
    }
    auto normalize = [](double* x) {
      double len = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      for (int k = 0; k < 3; ++k) x[k] /= len;
    };
    normalize(n), normalize(l), normalize(e);
    for (int k = 0; k < 3; ++k) h[k] = l[k] + e[k];
    normalize(h);
    double diffuse = std::max(0.0, l[0] * n[0] + l[1] * n[1] + l[2] * n[2]);
    double specular = std::pow(std::max(0.0, h[0] * n[0] + h[1] * n[1] + h[2] * n[2]), shininess);
    for (int k = 0; k < 4; ++k)
      EXPECT_TRUE(near(color[v * 4 + k], lightColor[k] * (ambient + diffuse + specular), 1e-4))
          << v << "." << k << ": " << color[v * 4 + k];
  }
}

TEST_F(CgRunTest, ArrayElementsAndIntsReachTheDevice) {
  CGprogram p = cgCreateProgram(ctx, CG_SOURCE, R"(
struct Light { float3 color; float k; };
uniform Light lights[2];
uniform float w[3];
uniform int2 counts;
void main(float4 p : POSITION, uniform float3x4 m, out float4 pos : POSITION, out float3 col : COLOR) {
  pos = p + lights[1].color.xyzz * w[2] + counts.x;
  col = mul(m, p);
})", CG_PROFILE_SPIRVV, "main", nullptr);
  ASSERT_TRUE(p) << cgGetLastListing(ctx);
  const float in[8] = {1, 2, 3, 1, -1, 0.5f, 2, 1};
  cgVKSetParameterPointer(named(p, "p"), 4, 0, in);
  cgSetParameter3f(named(p, "lights[0].color"), 100, 100, 100);  // must not be read
  cgSetParameter3f(named(p, "lights[1].color"), 1, 2, 3);
  const float w[3] = {9, 9, 0.5f};
  cgSetParameterValuefr(named(p, "w"), 3, w);
  cgSetParameter2i(named(p, "counts"), 10, 20);
  float m[12];
  for (int i = 0; i < 12; ++i) m[i] = float(i % 5) - 1.5f;
  cgSetMatrixParameterfr(named(p, "m"), m);
  cgVKRunVertexProgram(p, 2);
  EXPECT_NO_CG_ERROR();
  float pos[8], col[6];
  cgVKGetParameterOutput(named(p, "pos"), 4, 0, pos);
  cgVKGetParameterOutput(named(p, "col"), 3, 0, col);
  EXPECT_NO_CG_ERROR();
  const float lc[4] = {1, 2, 3, 3};  // lights[1].color.xyzz
  for (int v = 0; v < 2; ++v) {
    for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(pos[v * 4 + k], in[v * 4 + k] + lc[k] * 0.5f + 10) << v << k;
    for (int r = 0; r < 3; ++r) {
      double want = 0;
      for (int c = 0; c < 4; ++c) want += double(m[r * 4 + c]) * in[v * 4 + c];
      EXPECT_TRUE(near(col[v * 3 + r], want)) << v << r;
    }
  }
}

TEST_F(CgRunTest, RunAndOutputMisuse) {
  CGprogram p = seed("C6E3v_keyFrame.cg", "C6E3v_keyFrame");
  ASSERT_TRUE(p);
  std::vector<float> out(kVertices * 4);
  cgVKGetParameterOutput(named(p, "oPosition"), 4, 0, out.data());  // before any run
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKRunVertexProgram(p, kVertices);  // nothing bound
  CGerror e = CG_NO_ERROR;
  std::string why = cgGetLastErrorString(&e);
  EXPECT_EQ(e, CG_INVALID_PARAMETER_ERROR);
  EXPECT_NE(why.find("positionA"), std::string::npos) << why;

  CGparameter a = named(p, "positionA");
  cgVKSetParameterPointer(a, 4, 0, f.a.data());  // float3 takes at most 3
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKSetParameterPointer(a, 0, 0, f.a.data());
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKSetParameterPointer(a, 3, 8, f.a.data());  // stride shorter than the vertex
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKSetParameterPointer(a, 3, -12, f.a.data());
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKSetParameterPointer(a, 3, 0, nullptr);
  EXPECT_CG_ERROR(CG_INVALID_POINTER_ERROR);
  cgVKSetParameterPointer(named(p, "oPosition"), 4, 0, out.data());  // an output
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKSetParameterPointer(named(p, "keyFrameBlend"), 1, 0, out.data());  // a uniform
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKSetParameterPointer(nullptr, 1, 0, out.data());
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);

  CGprogram good = keyFrame();
  cgVKRunVertexProgram(good, -1);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKRunVertexProgram(nullptr, 1);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
  cgVKRunVertexProgram(good, kVertices);
  EXPECT_NO_CG_ERROR();
  cgVKGetParameterOutput(named(good, "oPosition"), 5, 0, out.data());
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKGetParameterOutput(named(good, "oPosition"), 4, 0, nullptr);
  EXPECT_CG_ERROR(CG_INVALID_POINTER_ERROR);
  cgVKGetParameterOutput(named(good, "positionA"), 3, 0, out.data());  // an input
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKRunVertexProgram(good, 0);  // an empty run is fine
  EXPECT_NO_CG_ERROR();
  EXPECT_EQ(cgVKGetVertexCount(good), 0);

  CGprogram frag = cgCreateProgram(ctx, CG_SOURCE, "float4 main(float4 c : COLOR) : COLOR { return c; }",
                                   CG_PROFILE_SPIRVF, "main", nullptr);
  ASSERT_TRUE(frag);
  cgVKRunVertexProgram(frag, 3);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);

  cgSetAutoCompile(ctx, CG_COMPILE_MANUAL);
  CGprogram manual = cgCreateProgramFromFile(ctx, CG_SOURCE, seedPath("C6E3v_keyFrame.cg").c_str(), CG_PROFILE_SPIRVV,
                                             "C6E3v_keyFrame", nullptr);
  cgVKRunVertexProgram(manual, 3);
  EXPECT_CG_ERROR(CG_PROGRAM_NOT_LOADED_ERROR);
  EXPECT_EQ(cgVKGetVertexCount(nullptr), 0);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
}

TEST_F(CgRunTest, ContextsRunOnSeveralThreads) {
  // Two threads, each with its own context and program; every call is
  // serialized by the API's lock, so both finish with correct outputs.
  auto work = [this](float blend, bool* ok) {
    CGcontext c = cgCreateContext();
    CGprogram p = cgCreateProgramFromFile(c, CG_SOURCE, seedPath("C6E3v_keyFrame.cg").c_str(), CG_PROFILE_SPIRVV,
                                          "C6E3v_keyFrame", nullptr);
    cgVKSetParameterPointer(cgGetNamedParameter(p, "positionA"), 3, 0, f.a.data());
    cgVKSetParameterPointer(cgGetNamedParameter(p, "positionB"), 3, 0, f.b.data());
    cgVKSetParameterPointer(cgGetNamedParameter(p, "color"), 4, 0, f.color.data());
    cgVKSetParameterPointer(cgGetNamedParameter(p, "texCoord"), 2, 0, f.uv.data());
    cgSetMatrixParameterfr(cgGetNamedParameter(p, "modelViewProj"), kMatrix);
    cgSetParameter1f(cgGetNamedParameter(p, "keyFrameBlend"), blend);
    cgVKRunVertexProgram(p, kVertices);
    float pos[kVertices * 4];
    cgVKGetParameterOutput(cgGetNamedParameter(p, "oPosition"), 4, 0, pos);
    *ok = cgGetError() == CG_NO_ERROR;
    for (int v = 0; v < kVertices && *ok; ++v) {
      float mixed[3];
      for (int k = 0; k < 3; ++k) mixed[k] = f.a[v * 3 + k] + blend * (f.b[v * 3 + k] - f.a[v * 3 + k]);
      std::array<double, 4> want = transform(kMatrix, mixed);
      for (int k = 0; k < 4; ++k) *ok = *ok && near(pos[v * 4 + k], want[k]);
    }
    cgDestroyContext(c);
  };
  bool ok1 = false, ok2 = false;
  std::thread t1(work, 0.2f, &ok1), t2(work, 0.7f, &ok2);
  t1.join();
  t2.join();
  EXPECT_TRUE(ok1);
  EXPECT_TRUE(ok2);
}
