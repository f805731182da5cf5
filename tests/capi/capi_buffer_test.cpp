// The Cg runtime's buffers: a program's BUFFER[n] filled from host bytes in
// the layout NVIDIA's examples upload (OpenGL/buffers/buffer_lighting: C
// structs whose every member is four 4-byte words), drawn on lavapipe with
// the validation layer on. Expected pixels worked out by hand.
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include "capi/capi_support.h"

using namespace cgvk::test;

namespace {

// The Cg side: buffer_lighting.cg's structs, two lights.
constexpr const char* kLitVertex = R"(
struct LightSourceStatic { bool enabled; float3 ambient; float3 diffuse; float3 specular; float k0, k1, k2; };
struct LightSet { float3 global_ambient; LightSourceStatic source[2]; };
struct Transform { float4x4 modelview; float4x4 inverse_modelview; float4x4 modelview_projection; };
void main(float4 p : POSITION, out float4 pos : POSITION, out float4 col : COLOR,
          uniform Transform transform : BUFFER[1], uniform LightSet lightSet : BUFFER[2]) {
  pos = mul(transform.modelview_projection, p);
  float3 c = lightSet.global_ambient;
  for (int i = 0; i < 2; i++)
    if (lightSet.source[i].enabled) c += lightSet.source[i].diffuse * lightSet.source[i].k0;
  col = float4(c, transform.modelview[0][3]);
})";
constexpr const char* kFlat = "float4 main(float4 c : COLOR) : COLOR { return c; }";

// The C side, as buffer_lighting.c declares it (eight lights there: a
// buffer larger than the program reads is fine).
struct LightSourceStatic {
  int enabled[4];
  float ambient[4], diffuse[4], specular[4];
  float k0[4], k1[4], k2[4];
};
struct LightSet {
  float global_ambient[4];
  LightSourceStatic source[8];
};
struct Transform {
  float modelview[16], inverse_modelview[16], modelview_projection[16];  // row-major
};

const float kQuad[] = {-1, -1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1, -1, 1, 0, 1};
const unsigned kQuadIndices[] = {0, 1, 2, 0, 2, 3};

class CgBufferTest : public CgTest {
 protected:
  void SetUp() override {
    CgTest::SetUp();
    v = cgCreateProgram(ctx, CG_SOURCE, kLitVertex, CG_PROFILE_SPIRVV, "main", nullptr);
    f = cgCreateProgram(ctx, CG_SOURCE, kFlat, CG_PROFILE_SPIRVF, "main", nullptr);
    ASSERT_TRUE(v && f) << cgGetLastErrorString(nullptr) << "\n" << cgGetLastListing(ctx);
    cgVKSetParameterPointer(named(v, "p"), 4, 0, kQuad);
    std::memset(&lights, 0, sizeof lights);
    const float ambient[4] = {0.1f, 0.2f, 0.3f, 0};
    std::memcpy(lights.global_ambient, ambient, sizeof ambient);
    for (float& d : lights.source[0].diffuse) d = 1;  // disabled: not added
    lights.source[0].k0[0] = 0.5f;
    lights.source[1].enabled[0] = 1;
    const float diffuse[4] = {0.2f, 0.4f, 0.6f, 0};
    std::memcpy(lights.source[1].diffuse, diffuse, sizeof diffuse);
    lights.source[1].k0[0] = 0.5f;
    lights.source[1].k1[0] = 9;  // read as k0 by a std140 layout, which packs k0 into specular's w
    std::memset(&transform, 0, sizeof transform);
    for (int i = 0; i < 4; ++i) transform.modelview_projection[i * 5] = 1;
    transform.modelview[3] = 0.75f;   // row 0, column 3
    transform.modelview[12] = 0.25f;  // row 3, column 0: what a column-major read would take
    cgVKSetFramebufferSize(ctx, 2, 2);
    cgVKSetFramebufferFormat(ctx, CG_VK_RGBA32F);
  }
  // Both of the vertex program's buffers, from the structs as they are.
  void bindVertexBuffers() {
    CGbuffer lightBuf = cgCreateBuffer(ctx, sizeof lights, &lights, CG_BUFFER_USAGE_STATIC_DRAW);
    CGbuffer xfBuf = cgCreateBuffer(ctx, sizeof transform, &transform, CG_BUFFER_USAGE_STATIC_DRAW);
    cgSetProgramBuffer(v, 2, lightBuf);
    cgSetProgramBuffer(v, 1, xfBuf);
  }
  std::vector<float> draw() {
    cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
    std::vector<float> out(16, -1.0f);
    cgVKReadPixels(ctx, out.data());
    return out;
  }
  void expectEveryPixel(const std::vector<float>& px, const float (&want)[4]) {
    for (size_t i = 0; i < px.size(); ++i) EXPECT_NEAR(px[i], want[i % 4], 1e-6) << "value " << i;
  }
  CGprogram v = nullptr, f = nullptr;
  LightSet lights;
  Transform transform;
};

TEST_F(CgBufferTest, IndexAndOffsetOfEachParameter) {
  EXPECT_EQ(cgGetParameterBufferIndex(named(v, "transform")), 1);
  EXPECT_EQ(cgGetParameterBufferOffset(named(v, "transform")), 0);
  EXPECT_EQ(cgGetParameterBufferOffset(named(v, "transform.modelview_projection")), 128);
  EXPECT_EQ(cgGetParameterBufferIndex(named(v, "lightSet")), 2);
  // The C struct's offsets: global_ambient 16 bytes, each light 112.
  EXPECT_EQ(cgGetParameterBufferOffset(named(v, "lightSet.source[1]")), 16 + 112);
  EXPECT_EQ(cgGetParameterBufferOffset(named(v, "lightSet.source[1].k0")),
            int(offsetof(LightSet, source[1].k0)));
  EXPECT_EQ(cgGetParameterBufferOffset(named(v, "lightSet.source[0].k2")), int(offsetof(LightSet, source[0].k2)));
  EXPECT_EQ(cgGetParameterBufferIndex(named(v, "p")), -1);
  EXPECT_EQ(cgGetParameterBufferOffset(named(v, "p")), -1);
  EXPECT_EQ(cgGetProgramBufferMaxIndex(CG_PROFILE_SPIRVV), 16);
  EXPECT_NO_CG_ERROR();
}

TEST_F(CgBufferTest, DrawsFromTheToolkitsCStructs) {
  CGbuffer lightBuf = cgCreateBuffer(ctx, sizeof lights, &lights, CG_BUFFER_USAGE_STATIC_DRAW);
  CGbuffer xfBuf = cgCreateBuffer(ctx, sizeof transform, nullptr, CG_BUFFER_USAGE_DYNAMIC_DRAW);
  ASSERT_TRUE(lightBuf && xfBuf);
  EXPECT_EQ(cgGetBufferSize(lightBuf), int(sizeof lights));
  cgSetBufferSubData(xfBuf, 0, sizeof transform, &transform);
  cgSetProgramBuffer(v, cgGetParameterBufferIndex(named(v, "lightSet")), lightBuf);
  cgSetProgramBuffer(v, cgGetParameterBufferIndex(named(v, "transform")), xfBuf);
  EXPECT_EQ(cgGetProgramBuffer(v, 2), lightBuf);
  EXPECT_NO_CG_ERROR();
  // ambient + light 1's diffuse * k0; alpha modelview[0][3].
  expectEveryPixel(draw(), {0.2f, 0.4f, 0.6f, 0.75f});
  EXPECT_NO_CG_ERROR();

  // A change through a mapping, then through sub-data, is drawn next time.
  auto* mapped = static_cast<LightSet*>(cgMapBuffer(lightBuf, CG_MAP_WRITE));
  ASSERT_TRUE(mapped);
  mapped->source[0].enabled[0] = 1;  // adds (1, 1, 1) * 0.5
  cgUnmapBuffer(lightBuf);
  float half = 0.5f;
  cgSetBufferSubData(xfBuf, int(offsetof(Transform, modelview[3])), sizeof half, &half);
  expectEveryPixel(draw(), {0.7f, 0.9f, 1.1f, 0.5f});
  EXPECT_NO_CG_ERROR();
}

TEST_F(CgBufferTest, NamedBlocksByTheirNames) {
  CGprogram b = cgCreateProgram(ctx, CG_SOURCE, R"(
uniform Tint { float4 color; float gain; } tint : BUFFER;
uniform Extra { float4 bias; } : BUFFER[3];
float4 main(float4 c : COLOR) : COLOR { return tint.color * tint.gain + bias * c.a; })",
                                CG_PROFILE_SPIRVF, "main", nullptr);
  ASSERT_TRUE(b) << cgGetLastListing(ctx);
  CGparameter tint = cgGetNamedProgramUniformBuffer(b, "Tint");
  ASSERT_TRUE(tint);
  EXPECT_STREQ(cgGetParameterName(tint), "tint");
  EXPECT_STREQ(cgGetUniformBufferBlockName(tint), "Tint");
  EXPECT_EQ(cgGetParameterBufferIndex(tint), 0);  // BUFFER: the lowest index left
  CGparameter extra = cgGetNamedProgramUniformBuffer(b, "Extra");
  ASSERT_TRUE(extra);
  EXPECT_STREQ(cgGetParameterName(extra), "bias");  // no instance: its first member
  EXPECT_EQ(cgGetParameterBufferIndex(extra), 3);
  EXPECT_EQ(cgGetNamedProgramUniformBuffer(b, "Nothing"), nullptr);
  EXPECT_NO_CG_ERROR();
  // color (16 bytes), gain (one register); bias, times the vertex colour's
  // alpha (modelview[0][3], 0.75).
  const float tintBytes[8] = {0.1f, 0.2f, 0.3f, 0.4f, 2, 0, 0, 0};
  const float biasBytes[4] = {0.05f, 0.05f, 0.05f, 0.05f};
  CGbuffer tb = cgCreateBuffer(ctx, sizeof tintBytes, tintBytes, CG_BUFFER_USAGE_STATIC_DRAW);
  CGbuffer bb = cgCreateBuffer(ctx, sizeof biasBytes, biasBytes, CG_BUFFER_USAGE_STATIC_DRAW);
  cgSetUniformBufferParameter(tint, tb);
  cgSetUniformBufferParameter(extra, bb);
  EXPECT_EQ(cgGetUniformBufferParameter(tint), tb);
  bindVertexBuffers();
  cgVKDrawProgramsIndexed(v, b, 6, kQuadIndices, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  std::vector<float> px(16, -1.0f);
  cgVKReadPixels(ctx, px.data());
  expectEveryPixel(px, {0.2375f, 0.4375f, 0.6375f, 0.8375f});
}

TEST_F(CgBufferTest, Misuse) {
  CGbuffer buf = cgCreateBuffer(ctx, 16, nullptr, CG_BUFFER_USAGE_STATIC_DRAW);
  ASSERT_TRUE(buf);
  EXPECT_TRUE(cgIsBuffer(buf));
  cgSetProgramBuffer(v, 16, buf);
  EXPECT_CG_ERROR(CG_BUFFER_INDEX_OUT_OF_RANGE_ERROR);
  cgSetBufferSubData(buf, 8, 16, &transform);
  EXPECT_CG_ERROR(CG_BUFFER_INDEX_OUT_OF_RANGE_ERROR);
  EXPECT_TRUE(cgMapBuffer(buf, CG_MAP_WRITE));
  EXPECT_EQ(cgMapBuffer(buf, CG_MAP_WRITE), nullptr);
  EXPECT_CG_ERROR(CG_BUFFER_ALREADY_MAPPED_ERROR);
  cgSetBufferData(buf, 16, nullptr);
  EXPECT_CG_ERROR(CG_BUFFER_ALREADY_MAPPED_ERROR);
  cgUnmapBuffer(buf);
  EXPECT_EQ(cgCreateBuffer(ctx, -1, nullptr, CG_BUFFER_USAGE_STATIC_DRAW), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_VALUE_TYPE_ERROR);
  cgGetParameterBufferIndex(named(v, "p"));
  cgGetUniformBufferBlockName(named(v, "p"));
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);

  // A buffer smaller than the program's BUFFER[2] (240 bytes) cannot be drawn.
  cgSetProgramBuffer(v, 2, buf);
  cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
  CGerror e = CG_NO_ERROR;
  std::string message = cgGetLastErrorString(&e);
  EXPECT_EQ(e, CG_PROGRAM_LOAD_ERROR);
  EXPECT_NE(message.find("reads 240 bytes; 16 given"), std::string::npos) << message;
  cgGetError();

  cgDestroyBuffer(buf);
  EXPECT_FALSE(cgIsBuffer(buf));
  EXPECT_EQ(cgGetProgramBuffer(v, 2), nullptr);  // the program is left without it
  cgSetBufferData(buf, 4, nullptr);
  EXPECT_CG_ERROR(CG_INVALID_BUFFER_HANDLE_ERROR);
  cgSetProgramBuffer(v, 2, buf);
  EXPECT_CG_ERROR(CG_INVALID_BUFFER_HANDLE_ERROR);
}

}  // namespace
