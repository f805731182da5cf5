// sampler1D, sampler3D and samplerCUBE through RenderProgram::setTexture,
// each pixel checked against the picture the host made: every lookup is at
// a texel's centre (a cube face's centre), where linear filtering returns
// the texel itself.
#include "render_fixture.h"

namespace cgvk::test {
namespace {

using Rgba8 = std::array<uint8_t, 4>;

// The statement throws cgvk::Error whose message holds `part`.
#define CGVK_EXPECT_RENDER_ERROR(statement, part)                                       \
  do {                                                                                  \
    try {                                                                               \
      statement;                                                                        \
      ADD_FAILURE() << "expected an Error containing '" << (part) << "'";               \
    } catch (const Error& e) {                                                          \
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();       \
    }                                                                                   \
  } while (0)

std::shared_ptr<RenderProgram> kinds(const char* fragmentEntry) {
  auto p = RenderProgram::fromFiles(renderDevice(), programPath("kinds.cg"), "kindsV", programPath("kinds.cg"),
                                    fragmentEntry);
  p->setInput("POSITION", rect(-1, -1, 1, 1), 4);
  p->setInput("TEXCOORD0", std::vector<float>{0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1}, 2);
  return p;
}

// A 1x1 picture of one colour, from bytes.
Image solid(Rgba8 c) {
  Image img(1, 1);
  img.setPixel(0, 0, {c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, c[3] / 255.0f});
  return img;
}

Rgba8 colour(int i) { return Rgba8{uint8_t(40 * i + 20), uint8_t(230 - 40 * i), uint8_t(60 + 30 * i), 255}; }

TEST(TextureKinds, CubeFacesInOpenGlOrder) {
  auto p = kinds("cubeF");
  std::vector<Image> faces;
  for (int i = 0; i < 6; ++i) faces.push_back(solid(colour(i)));
  p->setTexture("env", faces, Sampling{});
  Image img = p->draw(Primitive::Triangles, 6, 6, 2);
  for (uint32_t y = 0; y < 2; ++y)
    for (uint32_t x = 0; x < 6; ++x) EXPECT_EQ(img.pixel8(x, y), colour(int(x))) << x << "," << y;
}

// One picture for a cube: a cross or a strip of 2x2 faces, each texel its
// own colour, sampled nearest at each quadrant's centre. The faces come out
// as cube_faces.h lays them out (the vertical cross's -Z turned half a
// turn), each texel where OpenGL's table puts it.
Rgba8 texelColour(int face, int quadrant) {
  return Rgba8{uint8_t(40 * face + 10 * quadrant), uint8_t(250 - 40 * face), uint8_t(20 + 60 * quadrant), 255};
}

void expectCubeQuadrants(const Image& picture, const char* layout) {
  auto p = kinds("cubeQuadrantsF");
  Sampling nearest;
  nearest.filter = Filter::Nearest;
  p->setTexture("env", picture, nearest);
  Image img = p->draw(Primitive::Triangles, 6, 24, 1);
  for (uint32_t x = 0; x < 24; ++x) EXPECT_EQ(img.pixel8(x, 0), texelColour(int(x / 4), int(x % 4))) << layout << " " << x;
}

// Paints face f of `picture` at cell (column, row) of 2x2 texels, quadrant q
// at (q % 2, q / 2) of the face as OpenGL orients it, or turned half a turn.
void paintFace(Image& picture, int f, uint32_t column, uint32_t row, bool halfTurn) {
  for (int q = 0; q < 4; ++q) {
    uint32_t x = uint32_t(q % 2), y = uint32_t(q / 2);
    if (halfTurn) x = 1 - x, y = 1 - y;
    Rgba8 c = texelColour(f, q);
    picture.setPixel(column * 2 + x, row * 2 + y, {c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1});
  }
}

TEST(TextureKinds, CubeFromACrossOrAStrip) {
  const uint32_t cross[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  Image horizontal(8, 6, {1, 0, 1, 1});
  for (int f = 0; f < 6; ++f) paintFace(horizontal, f, cross[f][0], cross[f][1], false);
  expectCubeQuadrants(horizontal, "horizontal cross");
  Image vertical(6, 8, {1, 0, 1, 1});
  for (int f = 0; f < 5; ++f) paintFace(vertical, f, cross[f][0], cross[f][1], false);
  paintFace(vertical, 5, 1, 3, true);
  expectCubeQuadrants(vertical, "vertical cross");
  Image strip(12, 2), column(2, 12);
  for (int f = 0; f < 6; ++f) paintFace(strip, f, uint32_t(f), 0, false), paintFace(column, f, 0, uint32_t(f), false);
  expectCubeQuadrants(strip, "horizontal strip");
  expectCubeQuadrants(column, "vertical strip");
  auto p = kinds("cubeF");
  CGVK_EXPECT_RENDER_ERROR(p->setTexture("env", Image(8, 5)),
                           "sampler 'env': a samplerCUBE from one picture takes a cross (4x3 or 3x4 square faces) "
                           "or a strip (6x1 or 1x6); the picture is 8x5");
}

TEST(TextureKinds, VolumeSlicesNearestFirst) {
  auto p = kinds("volumeF");
  std::vector<Image> slices;
  for (int k = 0; k < 5; ++k) slices.push_back(solid(colour(k)));
  p->setTexture("volume", slices, Sampling{});
  p->setUniform("slices", {5.0f});
  Image img = p->draw(Primitive::Triangles, 6, 5, 1);
  for (uint32_t x = 0; x < 5; ++x) EXPECT_EQ(img.pixel8(x, 0), colour(int(x))) << x;
}

TEST(TextureKinds, OneRowForSampler1D) {
  auto p = kinds("rampF");
  Image row(4, 1);
  for (uint32_t i = 0; i < 4; ++i) {
    Rgba8 c = colour(int(i));
    row.setPixel(i, 0, {c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1});
  }
  p->setTexture("ramp", row);
  Image img = p->draw(Primitive::Triangles, 6, 4, 3);
  for (uint32_t y = 0; y < 3; ++y)
    for (uint32_t x = 0; x < 4; ++x) EXPECT_EQ(img.pixel8(x, y), colour(int(x))) << x << "," << y;
}

// A shadow map takes its depths from the picture's red channel; a lookup
// is 1 where the reference is at most the depth (LEQUAL), else 0.
TEST(TextureKinds, ShadowMapComparesWithTheRedChannel) {
  auto p = kinds("shadowF");
  Image depths(4, 1);
  const float d[4] = {0.1f, 0.3f, 0.5f, 0.7f};
  for (uint32_t i = 0; i < 4; ++i) depths.setPixel(i, 0, {d[i], 0.9f, 0.9f, 1});
  p->setTexture("depth", depths);
  for (float ref : {0.0f, 0.3f, 0.45f, 0.8f}) {
    p->setUniform("ref", {ref});
    Image img = p->draw(Primitive::Triangles, 6, 4, 1);
    for (uint32_t x = 0; x < 4; ++x) {
      const uint8_t lit = ref <= d[x] ? 255 : 0;
      EXPECT_EQ(img.pixel8(x, 0), (Rgba8{lit, lit, lit, 255})) << "texel " << x << ", reference " << ref;
    }
  }
}

TEST(TextureKinds, PicturesThatDoNotFitAreNamed) {
  auto cube = kinds("cubeF");
  std::vector<Image> five(5, solid(colour(0)));
  CGVK_EXPECT_RENDER_ERROR(cube->setTexture("env", five, Sampling{}), "sampler 'env': a samplerCUBE takes six pictures; 5 given");
  std::vector<Image> oblong(6, Image(2, 1));
  CGVK_EXPECT_RENDER_ERROR(cube->setTexture("env", oblong, Sampling{}), "a samplerCUBE's faces are square; they are 2x1");
  auto ramp = kinds("rampF");
  CGVK_EXPECT_RENDER_ERROR(ramp->setTexture("ramp", Image(4, 2)), "sampler 'ramp': a sampler1D texture is one row; the picture has 2");
  auto volume = kinds("volumeF");
  std::vector<Image> mixed = {Image(1, 1), Image(2, 2)};
  CGVK_EXPECT_RENDER_ERROR(volume->setTexture("volume", mixed, Sampling{}), "a texture's pictures have one size: 2x2 after 1x1");
  CGVK_EXPECT_RENDER_ERROR(volume->setTexture("volume", std::vector<Image>{}, Sampling{}), "a texture needs at least one picture");
  // A sampler2D's pictures are its mipmap levels, each half the one before.
  auto decal = kinds("decalF");
  std::vector<Image> badLevel = {Image(4, 4), Image(3, 3)};
  CGVK_EXPECT_RENDER_ERROR(decal->setTexture("decal", badLevel, Sampling{}),
                           "sampler 'decal': mipmap level 1 of a 4x4 sampler2D is 2x2; the picture is 3x3");
  std::vector<Image> tooMany = {Image(2, 1), Image(1, 1), Image(1, 1)};
  CGVK_EXPECT_RENDER_ERROR(decal->setTexture("decal", tooMany, Sampling{}),
                           "sampler 'decal': a 2x1 sampler2D has 2 mipmap levels; 3 given");
}

}  // namespace
}  // namespace cgvk::test
