// cgVK drawing: a vertex+fragment pair into the context's framebuffer on
// lavapipe with the validation layer on, pixels checked against values
// worked out by hand, and every drawing call's misuse.
#include <vector>

#include "capi/capi_support.h"

using namespace cgvk::test;

namespace {

constexpr const char* kPassVertex = R"(
void main(float4 p : POSITION, float4 c : COLOR, float2 t : TEXCOORD0,
          out float4 pos : POSITION, out float4 col : COLOR, out float2 uv : TEXCOORD0) {
  pos = p; col = c; uv = t;
})";
constexpr const char* kTextured = R"(
float4 main(float2 uv : TEXCOORD0, uniform sampler2D decal) : COLOR { return tex2D(decal, uv); })";
constexpr const char* kFlat = "float4 main(float4 c : COLOR) : COLOR { return c; }";

// A quad over the whole framebuffer as two indexed triangles; its texture
// coordinates put texel centres on pixel centres (u from left to right, v
// from the top row down, as OpenGL shows an unflipped upload).
const float kQuad[] = {-1, -1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1, -1, 1, 0, 1};
const float kQuadUv[] = {0, 1, 1, 1, 1, 0, 0, 0};
const unsigned kQuadIndices[] = {0, 1, 2, 0, 2, 3};

class CgDrawTest : public CgTest {
 protected:
  CGprogram vertex(const char* source = kPassVertex) { return program(source, CG_PROFILE_SPIRVV); }
  CGprogram fragment(const char* source) { return program(source, CG_PROFILE_SPIRVF); }
  // Binds the quad to `v`, with every vertex coloured `rgba`.
  void bindQuad(CGprogram v, const float* rgba) {
    for (int i = 0; i < 4; ++i) std::copy(rgba, rgba + 4, colors + i * 4);
    cgVKSetParameterPointer(named(v, "p"), 4, 0, kQuad);
    cgVKSetParameterPointer(named(v, "c"), 4, 0, colors);
    cgVKSetParameterPointer(named(v, "t"), 2, 0, kQuadUv);
  }
  std::vector<float> pixels(int w, int h) {
    std::vector<float> out(size_t(w) * h * 4, -1.0f);
    cgVKReadPixels(ctx, out.data());
    return out;
  }
  float colors[16] = {};
};

}  // namespace

TEST_F(CgDrawTest, TexturedQuadShowsEachTexelAtItsPixel) {
  CGprogram v = vertex(), f = fragment(kTextured);
  ASSERT_TRUE(v && f);
  const float white[4] = {1, 1, 1, 1};
  bindQuad(v, white);
  constexpr int kSide = 4;
  unsigned char texels[kSide * kSide * 4];
  for (int i = 0; i < kSide * kSide; ++i) {
    texels[i * 4] = static_cast<unsigned char>(16 * i);
    texels[i * 4 + 1] = static_cast<unsigned char>(255 - 16 * i);
    texels[i * 4 + 2] = static_cast<unsigned char>(i % 2 ? 200 : 30);
    texels[i * 4 + 3] = 255;
  }
  cgVKSetTextureParameterub(named(f, "decal"), kSide, kSide, texels);
  cgVKSetFramebufferSize(ctx, kSide, kSide);
  cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  unsigned char got[kSide * kSide * 4];
  cgVKReadPixelsub(ctx, got);
  EXPECT_NO_CG_ERROR();
  for (int i = 0; i < kSide * kSide * 4; ++i) EXPECT_NEAR(got[i], texels[i], 1) << "byte " << i;

  // A float texture, replaced between draws: only the texture changes.
  std::vector<float> grey(kSide * kSide * 4, 0.5f);
  cgVKSetTextureParameter(named(f, "decal"), kSide, kSide, grey.data());
  cgVKSetFramebufferFormat(ctx, CG_VK_RGBA32F);
  cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
  std::vector<float> px = pixels(kSide, kSide);
  EXPECT_NO_CG_ERROR();
  for (float x : px) EXPECT_NEAR(x, 0.5f, 1.0f / 255);  // the texture itself is 8-bit
}

// A samplerCUBE from six 1x1 layers in OpenGL's face order: a direction
// along each axis reads its face's texel (the face's centre, where linear
// filtering is the texel); one picture is a strip or cross of the faces;
// five layers fail the draw, naming the sampler.
TEST_F(CgDrawTest, CubeTextureFromSixLayers) {
  CGprogram v = vertex(), f = fragment(R"(
float4 main(float2 uv : TEXCOORD0, uniform samplerCUBE env, uniform float3 dir) : COLOR { return texCUBE(env, dir); })");
  ASSERT_TRUE(v && f);
  const float white[4] = {1, 1, 1, 1};
  bindQuad(v, white);
  unsigned char faces[6 * 4];
  for (int i = 0; i < 6; ++i) {
    faces[i * 4] = static_cast<unsigned char>(40 * i + 20);
    faces[i * 4 + 1] = static_cast<unsigned char>(230 - 40 * i);
    faces[i * 4 + 2] = static_cast<unsigned char>(60 + 30 * i);
    faces[i * 4 + 3] = 255;
  }
  cgVKSetTextureParameterLayersub(named(f, "env"), 1, 1, 6, faces);
  EXPECT_NO_CG_ERROR();
  cgVKSetFramebufferSize(ctx, 2, 2);
  const float axes[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int i = 0; i < 6; ++i) {
    cgSetParameter3fv(named(f, "dir"), axes[i]);
    cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
    EXPECT_NO_CG_ERROR();
    unsigned char got[2 * 2 * 4];
    cgVKReadPixelsub(ctx, got);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(got[c], faces[i * 4 + c]) << "face " << i << " byte " << c;
  }
  // One picture: a 6x1 strip of the same faces, cut into them.
  cgVKSetTextureParameterub(named(f, "env"), 6, 1, faces);
  cgSetParameter3fv(named(f, "dir"), axes[3]);
  cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  unsigned char got[2 * 2 * 4];
  cgVKReadPixelsub(ctx, got);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(got[c], faces[3 * 4 + c]) << "the strip's -Y byte " << c;
  cgVKSetTextureParameterLayersub(named(f, "env"), 1, 1, 5, faces);
  EXPECT_NO_CG_ERROR();
  CGerror e = CG_NO_ERROR;
  cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
  std::string why = cgGetLastErrorString(&e);
  EXPECT_NE(e, CG_NO_ERROR);
  EXPECT_NE(why.find("sampler 'env': a samplerCUBE takes six pictures; 5 given"), std::string::npos) << why;
}

// A depth-compare sampler (tex2D with a reference) takes its depths from the
// texels' red channel: 1 where the reference is at most the depth, else 0.
TEST_F(CgDrawTest, ShadowMapFromTheRedChannel) {
  CGprogram v = vertex(), f = fragment(R"(
float4 main(float2 uv : TEXCOORD0, uniform sampler2D depth, uniform float ref) : COLOR {
  return tex2D(depth, float3(uv, ref));
})");
  ASSERT_TRUE(v && f);
  const float white[4] = {1, 1, 1, 1};
  bindQuad(v, white);
  const float depths[4 * 4] = {0.25f, 0, 0, 1, 0.75f, 0, 0, 1, 0.5f, 0, 0, 1, 1.0f, 0, 0, 1};  // 2x2
  cgVKSetTextureParameter(named(f, "depth"), 2, 2, depths);
  cgVKSetFramebufferSize(ctx, 2, 2);
  cgSetParameter1f(named(f, "ref"), 0.6f);
  cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  unsigned char got[2 * 2 * 4];
  cgVKReadPixelsub(ctx, got);
  for (int i = 0; i < 4; ++i) {
    const unsigned char lit = 0.6f <= depths[i * 4] ? 255 : 0;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(got[i * 4 + c], lit) << "pixel " << i;
    EXPECT_EQ(got[i * 4 + 3], 255) << "pixel " << i;
  }
}

// Integer and unsigned inputs from int and unsigned int pointers arrive
// whole: an int4 of (1, 2, 3, 4) and a uint2 of (7, 3000000000), past a
// float's 24 bits, on every vertex; the vertex program passes (1/4, 2/4,
// 7/8, 3000000000 / 3000000000), exact in float, to every pixel. The uint2
// is interleaved with padding (a 12-byte stride).
TEST_F(CgDrawTest, IntegerInputsFromIntegerPointers) {
  CGprogram v = vertex(R"(
void main(float4 p : POSITION, int4 idx : BLENDINDICES, uint2 u : ATTR5, out float4 pos : POSITION,
          out float4 col : COLOR) {
  pos = p;
  col = float4(idx.x * 0.25, idx.y * 0.25, u.x / 8.0, u.y / 3000000000.0);
})");
  CGprogram f = fragment(kFlat);
  ASSERT_TRUE(v && f);
  cgVKSetParameterPointer(named(v, "p"), 4, 0, kQuad);
  const int idx[4 * 4] = {1, 2, 3, 4, 1, 2, 3, 4, 1, 2, 3, 4, 1, 2, 3, 4};
  const unsigned u[4 * 3] = {7, 3000000000u, 0, 7, 3000000000u, 0, 7, 3000000000u, 0, 7, 3000000000u, 0};
  cgVKSetParameterPointeri(named(v, "idx"), 4, 0, idx);
  cgVKSetParameterPointerui(named(v, "u"), 2, 12, u);
  EXPECT_NO_CG_ERROR();
  cgVKSetFramebufferSize(ctx, 2, 2);
  cgVKSetFramebufferFormat(ctx, CG_VK_RGBA32F);
  cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  std::vector<float> px = pixels(2, 2);
  const float want[4] = {0.25f, 0.5f, 0.875f, 1.0f};
  for (size_t i = 0; i < px.size(); ++i) EXPECT_EQ(px[i], want[i % 4]) << "value " << i;
  cgVKSetParameterPointeri(named(v, "idx"), 5, 0, idx);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
}

// A sampler1D from one row and a sampler3D from layers: the 2x1
// framebuffer's pixel x samples texel x of the row and slice x of the
// volume at their centres, where linear filtering returns the texel.
TEST_F(CgDrawTest, OneAndThreeDimensionalTextures) {
  CGprogram v = vertex(), f = fragment(R"(
float4 main(float2 uv : TEXCOORD0, uniform sampler1D row, uniform sampler3D volume) : COLOR {
  return uv.y > 2 ? 0 : tex1D(row, uv.x) * 0.5 + tex3D(volume, float3(0.5, 0.5, uv.x)) * 0.5;
})");
  ASSERT_TRUE(v && f);
  const float white[4] = {1, 1, 1, 1};
  bindQuad(v, white);
  const unsigned char row[2 * 4] = {200, 0, 100, 255, 0, 200, 50, 255};
  const unsigned char slices[2 * 4] = {0, 100, 200, 255, 100, 0, 150, 255};  // two 1x1 slices
  cgVKSetTextureParameterub(named(f, "row"), 2, 1, row);
  cgVKSetTextureParameterLayersub(named(f, "volume"), 1, 1, 2, slices);
  cgVKSetFramebufferSize(ctx, 2, 1);
  cgVKSetFramebufferFormat(ctx, CG_VK_RGBA32F);
  cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  std::vector<float> px = pixels(2, 1);
  for (int x = 0; x < 2; ++x)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(px[x * 4 + c], (row[x * 4 + c] + slices[x * 4 + c]) / 510.0f, 1e-6) << "pixel " << x << " component " << c;
}

// cgVKSetSamplerState: a black and a white texel across four pixels, whose
// centres u = 1/8, 3/8, 5/8, 7/8 fall a quarter texel before texel 0's centre,
// a quarter after, and so on. Linear with repeat (the default) blends the
// first with the last texel: 1/4, 1/4, 3/4, 3/4 of white; nearest takes the
// texel under u: 0, 0, 1, 1; linear with clamp-to-edge: 0, 1/4, 3/4, 1.
TEST_F(CgDrawTest, SamplerStateFiltersAndWraps) {
  CGprogram v = vertex(), f = fragment(kTextured);
  ASSERT_TRUE(v && f);
  const float white[4] = {1, 1, 1, 1};
  bindQuad(v, white);
  const unsigned char texels[2 * 4] = {0, 0, 0, 255, 255, 255, 255, 255};
  CGparameter decal = named(f, "decal");
  cgVKSetTextureParameterub(decal, 2, 1, texels);
  cgVKSetFramebufferSize(ctx, 4, 1);
  cgVKSetFramebufferFormat(ctx, CG_VK_RGBA32F);
  auto drawn = [&] {
    cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
    EXPECT_NO_CG_ERROR();
    std::vector<float> px = pixels(4, 1), red;
    for (int x = 0; x < 4; ++x) red.push_back(px[x * 4]);
    return red;
  };
  auto expectNear = [](const std::vector<float>& got, std::vector<float> want, const char* what) {
    for (size_t x = 0; x < 4; ++x) EXPECT_NEAR(got[x], want[x], 1.0 / 256) << what << ", pixel " << x;
  };
  expectNear(drawn(), {0.25f, 0.25f, 0.75f, 0.75f}, "linear, repeat");
  cgVKSetSamplerState(decal, CG_VK_NEAREST, CG_VK_REPEAT, CG_VK_BORDER_TRANSPARENT_BLACK);
  EXPECT_NO_CG_ERROR();
  expectNear(drawn(), {0, 0, 1, 1}, "nearest, repeat");
  cgVKSetSamplerState(decal, CG_VK_LINEAR, CG_VK_CLAMP_TO_EDGE, CG_VK_BORDER_TRANSPARENT_BLACK);
  expectNear(drawn(), {0, 0.25f, 0.75f, 1}, "linear, clamp to edge");
  // Mipmaps generated from a 4x4 texture drawn over 2x2 pixels: level 1's
  // texels are the means of 2x2 blocks, (0 + 16 + 64 + 80) / 4 = 40 and so on.
  unsigned char four[4 * 4 * 4];
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      for (int c = 0; c < 4; ++c) four[(j * 4 + i) * 4 + c] = static_cast<unsigned char>(c == 3 ? 255 : 16 * i + 64 * j);
  cgVKSetTextureParameterub(decal, 4, 4, four);
  cgVKSetSamplerState(decal, CG_VK_NEAREST_MIPMAP_NEAREST, CG_VK_REPEAT, CG_VK_BORDER_TRANSPARENT_BLACK);
  EXPECT_NO_CG_ERROR();
  cgVKSetFramebufferSize(ctx, 2, 2);
  cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  std::vector<float> level1 = pixels(2, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x)
      EXPECT_NEAR(level1[(y * 2 + x) * 4], (8 + 32 * x + 32 + 128 * y) / 255.0, 1.0 / 255) << x << "," << y;
  cgVKSetSamplerState(decal, CG_VK_REPEAT, CG_VK_REPEAT, CG_VK_BORDER_TRANSPARENT_BLACK);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  cgVKSetSamplerState(decal, CG_VK_LINEAR, CG_VK_NEAREST, CG_VK_BORDER_TRANSPARENT_BLACK);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  cgVKSetSamplerState(decal, CG_VK_LINEAR, CG_VK_REPEAT, CG_VK_RGBA8);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  cgVKSetSamplerState(named(v, "p"), CG_VK_LINEAR, CG_VK_REPEAT, CG_VK_BORDER_TRANSPARENT_BLACK);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_TYPE_ERROR);
}

TEST_F(CgDrawTest, ClearColourAndCoverage) {
  CGprogram v = vertex(), f = fragment(kFlat);
  ASSERT_TRUE(v && f);
  // A triangle over the left half of an 8 x 2 framebuffer's top row and
  // more: x from -1 to 0 at the top edge, narrowing to x = -1 at the bottom.
  const float tri[] = {-1, 1, 0, 1, 0, 1, 0, 1, -1, -1, 0, 1};
  const float col[] = {0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1};
  const float uv[6] = {};
  cgVKSetParameterPointer(named(v, "p"), 4, 0, tri);
  cgVKSetParameterPointer(named(v, "c"), 4, 0, col);
  cgVKSetParameterPointer(named(v, "t"), 2, 0, uv);
  cgVKSetFramebufferSize(ctx, 8, 2);
  cgVKSetFramebufferFormat(ctx, CG_VK_RGBA32F);
  cgVKSetClearColor(ctx, 0.25f, 0, 0.75f, 1);
  cgVKDrawPrograms(v, f, 3, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  int w = 0, h = 0;
  cgVKGetFramebufferSize(ctx, &w, &h);
  EXPECT_EQ(w, 8);
  EXPECT_EQ(h, 2);
  std::vector<float> px = pixels(8, 2);
  // Pixel centres: x = (2i + 1) / 8 - 1, y = +0.5 (top row) and -0.5. The
  // triangle holds the points with x + 1 < (y + 1) / 2, i.e. x < -0.25 on
  // the top row (i = 0..2) and x < -0.75 on the bottom one (i = 0).
  for (int row = 0; row < 2; ++row)
    for (int i = 0; i < 8; ++i) {
      const bool inside = row == 0 ? i <= 2 : i == 0;
      const float* p = &px[size_t(row * 8 + i) * 4];
      const float want[4] = {inside ? 0.0f : 0.25f, inside ? 1.0f : 0.0f, inside ? 0.0f : 0.75f, 1.0f};
      for (int k = 0; k < 4; ++k) EXPECT_EQ(p[k], want[k]) << "row " << row << " pixel " << i << "." << k;
    }
}

TEST_F(CgDrawTest, AUniformOfBothProgramsTakesTheValueSetLast) {
  CGprogram v = vertex(R"(
void main(float4 p : POSITION, uniform float4 tint, out float4 pos : POSITION, out float4 col : COLOR) {
  pos = p; col = tint;
})");
  CGprogram f = fragment(R"(
float4 main(float4 col : COLOR, uniform float4 tint) : COLOR { return float4(col.x, tint.y, 0, 1); })");
  ASSERT_TRUE(v && f);
  cgVKSetParameterPointer(named(v, "p"), 4, 0, kQuad);
  cgVKSetFramebufferSize(ctx, 1, 1);
  cgVKSetFramebufferFormat(ctx, CG_VK_RGBA32F);
  auto drawn = [&] {
    cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
    std::vector<float> px = pixels(1, 1);
    EXPECT_NO_CG_ERROR();
    return std::array<float, 2>{px[0], px[1]};
  };
  cgSetParameter4f(named(v, "tint"), 0.25f, 0.5f, 0, 0);
  EXPECT_EQ(drawn(), (std::array<float, 2>{0.25f, 0.5f}));  // the fragment's was never set
  cgSetParameter4f(named(f, "tint"), 0.75f, 0.125f, 0, 0);
  EXPECT_EQ(drawn(), (std::array<float, 2>{0.75f, 0.125f}));
  cgSetParameter4f(named(v, "tint"), 0.5f, 1.0f, 0, 0);
  EXPECT_EQ(drawn(), (std::array<float, 2>{0.5f, 1.0f}));
}

// NVIDIA's deferred parameter setting: the mode is the context's, a value
// set reaches the draw once cgUpdateProgramParameters has run (here as at
// once: every draw reads the program's values), and misuse is an error.
TEST_F(CgDrawTest, DeferredParameterSetting) {
  EXPECT_EQ(cgGetParameterSettingMode(ctx), CG_IMMEDIATE_PARAMETER_SETTING);
  cgSetParameterSettingMode(ctx, CG_COMPILE_LAZY);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  EXPECT_EQ(cgGetParameterSettingMode(ctx), CG_IMMEDIATE_PARAMETER_SETTING);
  cgSetParameterSettingMode(ctx, CG_DEFERRED_PARAMETER_SETTING);
  EXPECT_NO_CG_ERROR();
  EXPECT_EQ(cgGetParameterSettingMode(ctx), CG_DEFERRED_PARAMETER_SETTING);
  CGprogram v = vertex(R"(
void main(float4 p : POSITION, out float4 pos : POSITION) { pos = p; })");
  CGprogram f = fragment(R"(
float4 main(uniform float4 tint) : COLOR { return tint; })");
  ASSERT_TRUE(v && f);
  cgVKSetParameterPointer(named(v, "p"), 4, 0, kQuad);
  cgVKSetFramebufferSize(ctx, 1, 1);
  cgVKSetFramebufferFormat(ctx, CG_VK_RGBA32F);
  cgSetParameter4f(named(f, "tint"), 0.25f, 0.5f, 0.75f, 1);
  cgUpdateProgramParameters(v);
  cgUpdateProgramParameters(f);
  EXPECT_NO_CG_ERROR();
  cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
  std::vector<float> px = pixels(1, 1);
  EXPECT_NO_CG_ERROR();
  EXPECT_EQ(px, (std::vector<float>{0.25f, 0.5f, 0.75f, 1}));
  cgUpdateProgramParameters(nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
  EXPECT_EQ(cgGetParameterSettingMode(nullptr), CG_UNKNOWN);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
}

TEST_F(CgDrawTest, PairsFollowTheirPrograms) {
  CGprogram v = vertex(), f = fragment(kFlat);
  ASSERT_TRUE(v && f);
  const float red[4] = {1, 0, 0, 1};
  bindQuad(v, red);
  cgVKSetFramebufferSize(ctx, 2, 2);
  cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  cgDestroyProgram(f);
  cgVKDrawProgramsIndexed(v, f, 6, kQuadIndices, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
  unsigned char px[16];
  cgVKReadPixelsub(ctx, px);  // a rejected draw changes nothing: the red picture stays
  EXPECT_NO_CG_ERROR();
  EXPECT_EQ(px[0], 255);

  CGprogram blue = fragment("float4 main(float4 c : COLOR) : COLOR { return float4(0, 0, c.x, 1); }");
  ASSERT_TRUE(blue);
  cgVKDrawProgramsIndexed(v, blue, 6, kQuadIndices, CG_TRIANGLE);
  cgVKReadPixelsub(ctx, px);
  EXPECT_NO_CG_ERROR();
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(std::vector<int>(px + i * 4, px + i * 4 + 4), (std::vector<int>{0, 0, 255, 255})) << i;
  // Rebinding a vertex array reaches the existing pair.
  const float green[4] = {0, 1, 0, 1};
  bindQuad(v, green);
  cgVKDrawProgramsIndexed(v, blue, 6, kQuadIndices, CG_TRIANGLE);
  cgVKReadPixelsub(ctx, px);
  EXPECT_EQ(px[2], 0);
}

TEST_F(CgDrawTest, PointsNeedPointSize) {
  CGprogram v = vertex(), f = fragment(kFlat);
  ASSERT_TRUE(v && f);
  const float white[4] = {1, 1, 1, 1};
  bindQuad(v, white);
  cgVKSetFramebufferSize(ctx, 4, 4);
  cgVKDrawPrograms(v, f, 4, CG_POINT);
  CGerror e = CG_NO_ERROR;
  std::string why = cgGetLastErrorString(&e);
  EXPECT_EQ(e, CG_PROGRAM_LOAD_ERROR);
  EXPECT_NE(why.find("PSIZE"), std::string::npos) << why;

  CGprogram sized = vertex(R"(
void main(float4 p : POSITION, out float4 pos : POSITION, out float4 col : COLOR, out float size : PSIZE) {
  pos = p; col = float4(1, 0.5, 0, 1); size = 1;
})");
  ASSERT_TRUE(sized);
  // A point at the centre of pixel (1, 2) of the 4 x 4 framebuffer.
  const float point[4] = {-0.25f, -0.25f, 0, 1};
  cgVKSetParameterPointer(named(sized, "p"), 4, 0, point);
  cgVKSetFramebufferFormat(ctx, CG_VK_RGBA32F);
  cgVKDrawPrograms(sized, f, 1, CG_POINT);
  std::vector<float> px = pixels(4, 4);
  EXPECT_NO_CG_ERROR();
  for (int row = 0; row < 4; ++row)
    for (int x = 0; x < 4; ++x) {
      const bool lit = row == 2 && x == 1;
      EXPECT_EQ(px[size_t(row * 4 + x) * 4], lit ? 1.0f : 0.0f) << row << "," << x;
      EXPECT_EQ(px[size_t(row * 4 + x) * 4 + 1], lit ? 0.5f : 0.0f) << row << "," << x;
    }
}

TEST_F(CgDrawTest, DrawingMisuse) {
  CGprogram v = vertex(), f = fragment(kTextured), flat = fragment(kFlat);
  ASSERT_TRUE(v && f && flat);
  float buffer[64] = {};
  unsigned char bytes[64] = {};

  // Framebuffer: sizes, formats, handles.
  for (auto [w, h] : {std::pair{0, 4}, {4, 0}, {-1, 4}, {16385, 1}, {1, 1 << 20}}) {
    cgVKSetFramebufferSize(ctx, w, h);
    EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR) << w << " x " << h;
  }
  int w = -1, h = -1;
  cgVKGetFramebufferSize(ctx, &w, &h);
  EXPECT_EQ(w, 0);
  EXPECT_EQ(h, 0);
  cgVKGetFramebufferSize(ctx, nullptr, nullptr);
  EXPECT_NO_CG_ERROR();
  cgVKGetFramebufferSize(nullptr, &w, &h);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  cgVKSetFramebufferSize(nullptr, 4, 4);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  cgVKSetFramebufferFormat(ctx, CG_VK_RUN_COMPUTE);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  cgVKSetFramebufferFormat(nullptr, CG_VK_RGBA8);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  cgVKSetClearColor(nullptr, 0, 0, 0, 0);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);

  // Textures: kinds, sizes, pointers, handles.
  CGparameter decal = named(f, "decal");
  cgVKSetTextureParameter(decal, 0, 1, buffer);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKSetTextureParameterub(decal, 1, 16385, bytes);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKSetTextureParameter(decal, 2, 2, nullptr);
  EXPECT_CG_ERROR(CG_INVALID_POINTER_ERROR);
  cgVKSetTextureParameterub(named(v, "p"), 2, 2, bytes);  // a varying
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_TYPE_ERROR);
  cgVKSetTextureParameter(nullptr, 2, 2, buffer);
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
  CGprogram cube = fragment(R"(
float4 main(float3 d : TEXCOORD0, uniform samplerCUBE env) : COLOR { return texCUBE(env, d); })");
  ASSERT_TRUE(cube);
  cgVKSetTextureParameter(named(cube, "env"), 2, 2, buffer);  // taken; the draw checks the face count
  EXPECT_NO_CG_ERROR();
  cgVKSetTextureParameterLayers(named(cube, "env"), 2, 2, 0, buffer);
  EXPECT_CG_ERROR(CG_INVALID_SIZE_ERROR);
  cgVKSetTextureParameterLayersub(named(cube, "env"), 2, 2, 6, nullptr);
  EXPECT_CG_ERROR(CG_INVALID_POINTER_ERROR);
  CGparameter uniform = named(cube, "env");
  cgDestroyProgram(cube);
  cgVKSetTextureParameter(uniform, 2, 2, buffer);  // stale
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);

  // Draws: what must be in place first.
  cgVKDrawPrograms(v, flat, 3, CG_TRIANGLE);  // no framebuffer
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKSetFramebufferSize(ctx, 4, 4);
  CGerror e = CG_NO_ERROR;
  cgVKDrawPrograms(v, flat, 3, CG_TRIANGLE);  // nothing bound
  std::string why = cgGetLastErrorString(&e);
  EXPECT_EQ(e, CG_INVALID_PARAMETER_ERROR);
  EXPECT_NE(why.find("has no data"), std::string::npos) << why;
  const float white[4] = {1, 1, 1, 1};
  bindQuad(v, white);
  cgVKDrawPrograms(v, f, 3, CG_TRIANGLE);  // no texture
  why = cgGetLastErrorString(&e);
  EXPECT_EQ(e, CG_INVALID_PARAMETER_ERROR);
  EXPECT_NE(why.find("decal"), std::string::npos) << why;

  // Draws: arguments.
  cgVKDrawPrograms(v, flat, 0, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKDrawPrograms(v, flat, -3, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKDrawPrograms(v, flat, 3, CG_TRIANGLE_ADJ);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  cgVKDrawPrograms(v, flat, 3, CG_SOURCE);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  cgVKDrawProgramsIndexed(v, flat, 3, nullptr, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_POINTER_ERROR);
  cgVKDrawProgramsIndexed(v, flat, 0, kQuadIndices, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);

  // Draws: handles and kinds.
  cgVKDrawPrograms(nullptr, flat, 3, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
  cgVKDrawPrograms(v, nullptr, 3, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
  cgVKDrawPrograms(flat, v, 3, CG_TRIANGLE);  // the wrong way round
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
  cgVKDrawPrograms(v, v, 3, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
  cgVKDrawPrograms(reinterpret_cast<CGprogram>(named(v, "p")), flat, 3, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
  CGcontext other = cgCreateContext();
  CGprogram foreign = cgCreateProgram(other, CG_SOURCE, kFlat, CG_PROFILE_SPIRVF, "main", nullptr);
  ASSERT_TRUE(foreign);
  cgVKDrawPrograms(v, foreign, 3, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgDestroyContext(other);
  cgVKDrawPrograms(v, foreign, 3, CG_TRIANGLE);  // stale
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
  cgSetAutoCompile(ctx, CG_COMPILE_MANUAL);
  CGprogram manual = cgCreateProgram(ctx, CG_SOURCE, kFlat, CG_PROFILE_SPIRVF, "main", nullptr);
  cgVKDrawPrograms(v, manual, 3, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_PROGRAM_NOT_LOADED_ERROR);
  // A fragment input no vertex output feeds does not link.
  CGprogram unlinked = fragment("float4 main(float4 c : TEXCOORD5) : COLOR { return c; }");
  cgCompileProgram(unlinked);
  cgVKDrawPrograms(v, unlinked, 3, CG_TRIANGLE);
  why = cgGetLastErrorString(&e);
  EXPECT_EQ(e, CG_PROGRAM_LOAD_ERROR);
  EXPECT_NE(why.find("TEXCOORD5"), std::string::npos) << why;

  // Reading pixels.
  cgVKReadPixels(ctx, buffer);  // no draw yet
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKDrawPrograms(v, flat, 3, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  cgVKReadPixels(ctx, nullptr);
  EXPECT_CG_ERROR(CG_INVALID_POINTER_ERROR);
  cgVKReadPixelsub(ctx, nullptr);
  EXPECT_CG_ERROR(CG_INVALID_POINTER_ERROR);
  cgVKReadPixels(nullptr, buffer);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  cgVKSetFramebufferSize(ctx, 2, 2);  // discards the picture
  cgVKReadPixelsub(ctx, bytes);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
}
