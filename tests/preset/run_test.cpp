// The project's own presets (tests/preset/presets) run on the test device
// (lavapipe unless CGVK_DEVICE picks another) with the validation layer on,
// each checked against pixels worked out by hand, and cgvk-preset's command
// line: options, exit status and diagnostics.
#include <gtest/gtest.h>

#include <array>

#include "preset/runner.h"
#include "support/device.h"
#include "support/floats.h"
#include "support/files.h"
#include "support/process.h"

namespace cgvk::preset {
namespace {

using Rgb = std::array<int, 3>;

std::shared_ptr<Device> device() { return test::sharedDevice(); }

std::string presetPath(const std::string& name) { return test::sourcePath("tests/preset/presets/" + name); }

Rgb rgb(const Image& img, uint32_t x, uint32_t y) {
  auto p = img.pixel8(x, y);
  return {p[0], p[1], p[2]};
}

// Whether `got` is what Vulkan may store for the colour `want` (unorm8Of).
testing::AssertionResult storesAs(const Rgb& got, std::array<double, 3> want) {
  for (int c = 0; c < 3; ++c)
    if (!test::unorm8Of(want[c], got[c]))
      return testing::AssertionFailure() << "{" << got[0] << ", " << got[1] << ", " << got[2] << "} is not {" << want[0]
                                         << ", " << want[1] << ", " << want[2] << "} * 255 rounded either way";
  return testing::AssertionSuccess();
}

// A w x h image of one colour.
Image flat(uint32_t w, uint32_t h, std::array<float, 4> c) { return Image(w, h, c); }

// Black and white, side by side.
Image blackWhite() {
  Image img(2, 1);
  img.setPixel(0, 0, {0, 0, 0, 1});
  img.setPixel(1, 0, {1, 1, 1, 1});
  return img;
}

Image run(const std::string& preset, const Image& input, RunOptions options = {},
          std::vector<std::pair<std::string, float>> params = {}) {
  PresetRunner runner(device(), loadPreset(presetPath(preset)));
  for (auto& [name, v] : params) overrideParameter(runner.parameters(), name, v);
  return runner.run(input, options);
}

TEST(PresetRun, OnePassWritesOneColourIntoTheViewport) {
  RunOptions o;
  o.viewport = Size{5, 3};
  Image out = run("solid.cgp", flat(2, 2, {0, 0, 0, 1}), o);
  ASSERT_EQ(out.width(), 5u);
  ASSERT_EQ(out.height(), 3u);
  // RED's default 0.25 (* 255 = 63.75), 0.5 (127.5) and 0.75 (191.25), each
  // stored as one of its two nearest integers.
  for (uint32_t y = 0; y < 3; ++y)
    for (uint32_t x = 0; x < 5; ++x) EXPECT_TRUE(storesAs(rgb(out, x, y), {0.25, 0.5, 0.75})) << x << "," << y;
  EXPECT_EQ(out.pixel8(0, 0)[3], 255);
}

TEST(PresetRun, ParameterFromThePresetAndFromTheCaller) {
  RunOptions o;
  o.viewport = Size{2, 2};
  EXPECT_TRUE(storesAs(rgb(run("parameters.cgp", flat(1, 1, {0, 0, 0, 1}), o), 1, 1), {0.5, 0.5, 0.75}));
  EXPECT_TRUE(storesAs(rgb(run("parameters.cgp", flat(1, 1, {0, 0, 0, 1}), o, {{"RED", 1.0f}}), 0, 0), {1, 0.5, 0.75}));
}

TEST(PresetRun, SourceScaleDoublesTheInput) {
  Image in(3, 2);
  for (uint32_t y = 0; y < 2; ++y)
    for (uint32_t x = 0; x < 3; ++x) in.setPixel(x, y, {x / 2.0f, y * 1.0f, 0.2f, 1});
  Image out = run("double.cgp", in);  // no --size: the chain's own 6x4
  ASSERT_EQ(out.width(), 6u);
  ASSERT_EQ(out.height(), 4u);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 6; ++x) EXPECT_EQ(out.pixel8(x, y), in.pixel8(x / 2, y / 2)) << x << "," << y;
}

TEST(PresetRun, GlTexturesArePowersOfTwoWithThePictureInTheirCorner) {
  Image in(3, 2);
  for (uint32_t y = 0; y < 2; ++y)
    for (uint32_t x = 0; x < 3; ++x) in.setPixel(x, y, {x / 2.0f, y * 1.0f, 0.2f, 1});
  RunOptions gl;
  gl.glTextures = true;
  // The picture is the same: the quad draws into the texture's corner and
  // samples its input's corner.
  Image out = run("double.cgp", in, gl);
  ASSERT_EQ(out.width(), 6u);
  ASSERT_EQ(out.height(), 4u);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 6; ++x) EXPECT_EQ(out.pixel8(x, y), in.pixel8(x / 2, y / 2)) << x << "," << y;
  // The frame texture is 256x256 (RetroArch's smallest), pass 0's output
  // texture 512x512 (twice the largest its input could be), its picture 6x4.
  Image sizes = run("texture-sizes.cgp", in, gl);
  EXPECT_TRUE(storesAs(rgb(sizes, 0, 0), {0.5, 0.5, 6 / 255.0}));
  Image exact = run("texture-sizes.cgp", in);
  EXPECT_TRUE(storesAs(rgb(exact, 0, 0), {6 / 1024.0, 4 / 1024.0, 6 / 255.0}));
}

TEST(PresetRun, AbsoluteScaleAndTheSizeUniforms) {
  Image out = run("absolute.cgp", flat(4, 4, {1, 1, 1, 1}));
  ASSERT_EQ(out.width(), 7u);
  ASSERT_EQ(out.height(), 5u);
  // IN.video_size = 7x5 (pass 0's output), IN.output_size.x = 7.
  EXPECT_EQ(rgb(out, 6, 4), (Rgb{7, 5, 7}));
}

TEST(PresetRun, PerAxisScaleTypes) {
  RunOptions o;
  o.viewport = Size{20, 10};
  Image out = run("axes.cgp", flat(4, 4, {1, 1, 1, 1}), o);
  ASSERT_EQ(out.width(), 20u);
  ASSERT_EQ(out.height(), 10u);
  // Pass 0: x absolute 9, y half the viewport's 10; pass 1 draws the viewport.
  EXPECT_EQ(rgb(out, 0, 0), (Rgb{9, 5, 20}));
}

// A 2x1 image (black, white) drawn 4 pixels wide: pixel i's centre is at
// u = (i + 0.5) / 4, texel coordinate 2u - 0.5 = -0.25, 0.25, 0.75, 1.25.
TEST(PresetRun, NearestAndLinearFiltering) {
  RunOptions o;
  o.viewport = Size{4, 1};
  Image nearest = run("filter-nearest.cgp", blackWhite(), o);
  Image linear = run("filter-linear.cgp", blackWhite(), o);
  const int wantNearest[] = {0, 0, 255, 255};
  // Linear with clamp_to_edge: 0, 0.25, 0.75, 1 of white.
  const int wantLinear[] = {0, 64, 191, 255};
  for (uint32_t x = 0; x < 4; ++x) {
    EXPECT_EQ(rgb(nearest, x, 0)[0], wantNearest[x]) << x;
    EXPECT_NEAR(rgb(linear, x, 0)[0], wantLinear[x], 1) << x;
  }
}

// shift.cg reads one texture width to the right: u = 1.25 and 1.75 for the
// two pixels of the (black, white) input.
TEST(PresetRun, WrapModes) {
  struct Case {
    const char* preset;
    int left, right;
  } cases[] = {
      {"wrap-clamp_to_border.cgp", 0, 0},      // transparent black outside
      {"wrap-clamp_to_edge.cgp", 255, 255},    // the last texel, white
      {"wrap-repeat.cgp", 0, 255},             // 0.25 and 0.75: the image again
      {"wrap-mirrored_repeat.cgp", 255, 0},    // 0.75 and 0.25: the image mirrored
  };
  for (const Case& c : cases) {
    Image out = run(c.preset, blackWhite());
    ASSERT_EQ(out.width(), 2u) << c.preset;
    EXPECT_EQ(rgb(out, 0, 0)[0], c.left) << c.preset;
    EXPECT_EQ(rgb(out, 1, 0)[0], c.right) << c.preset;
  }
}

TEST(PresetRun, FloatFramebufferKeepsValuesOverOne) {
  RunOptions o;
  o.viewport = Size{1, 1};
  const Image in = flat(1, 1, {0.8f, 0.25f, 0, 1});
  // Float: 0.8 * 2 = 1.6 kept, * 0.25 = 0.4 -> 102. 8-bit: 1.6 stored as 1, * 0.25 -> 64.
  // Green: 0.25 * 2 * 0.25 = 0.125 -> 32 either way.
  EXPECT_EQ(rgb(run("framebuffer-float.cgp", in, o), 0, 0), (Rgb{102, 32, 0}));
  EXPECT_EQ(rgb(run("framebuffer-plain.cgp", in, o), 0, 0), (Rgb{64, 32, 0}));
}

TEST(PresetRun, SrgbFramebufferStoresEncodedValues) {
  Image out = run("srgb.cgp", flat(1, 1, {0, 0, 0, 1}));
  // sRGB encoding (IEC 61966-2-1): 1.055 * v^(1/2.4) - 0.055.
  // 0.25 -> 0.5371 -> 137; 0.5 -> 0.7354 -> 188; 0.75 -> 0.8808 -> 225.
  Rgb got = rgb(out, 0, 0);
  EXPECT_NEAR(got[0], 137, 1);
  EXPECT_NEAR(got[1], 188, 1);
  EXPECT_NEAR(got[2], 225, 1);
}

TEST(PresetRun, FrameCountAfterSeveralFrames) {
  RunOptions o;
  o.viewport = Size{1, 1};
  o.frames = 3;
  EXPECT_EQ(rgb(run("frames.cgp", flat(1, 1, {0, 0, 0, 1}), o), 0, 0), (Rgb{2, 1, 0}));  // frames 0, 1, 2
  o.firstFrame = 10;
  o.frames = 4;
  EXPECT_EQ(rgb(run("frames.cgp", flat(1, 1, {0, 0, 0, 1}), o), 0, 0), (Rgb{13, 1, 0}));
  EXPECT_EQ(rgb(run("frame-count-mod.cgp", flat(1, 1, {0, 0, 0, 1}), o), 0, 0), (Rgb{3, 1, 0}));  // 13 mod 5
}

TEST(PresetRun, MipmapInput) {
  RunOptions o;
  o.viewport = Size{2, 2};
  Image in(2, 2);  // a black and white checker: its 1x1 level is mid grey
  for (uint32_t y = 0; y < 2; ++y)
    for (uint32_t x = 0; x < 2; ++x) in.setPixel(x, y, (x + y) % 2 ? std::array<float, 4>{1, 1, 1, 1} : std::array<float, 4>{0, 0, 0, 1});
  Image level1 = run("mipmap.cgp", in, o);
  Image level0 = run("mipmap.cgp", in, o, {{"LEVEL", 0.0f}});
  for (uint32_t y = 0; y < 2; ++y)
    for (uint32_t x = 0; x < 2; ++x) {
      EXPECT_NEAR(rgb(level1, x, y)[0], 128, 1) << x << "," << y;
      EXPECT_EQ(level0.pixel8(x, y), in.pixel8(x, y)) << x << "," << y;
    }
}

TEST(PresetRun, LibretroValuesInVaryingStructMembers) {
  RunOptions o;
  o.viewport = Size{2, 2};
  EXPECT_EQ(rgb(run("vertex-sizes.cgp", flat(5, 3, {0, 0, 0, 1}), o), 1, 1), (Rgb{5, 3, 0}));
}

TEST(PresetRun, ConnectorStructGivesPositionMvpAndTexture) {
  RunOptions o;
  o.viewport = Size{2, 1};
  Image out = run("connector.cgp", blackWhite(), o);
  EXPECT_EQ(rgb(out, 0, 0), (Rgb{0, 0, 0}));
  EXPECT_EQ(rgb(out, 1, 0), (Rgb{255, 255, 255}));
}

TEST(PresetRun, AliasesAreDefinedAsRetroArchDefinesThem) {
  RunOptions o;
  o.viewport = Size{2, 2};
  EXPECT_EQ(rgb(run("alias-define.cgp", flat(2, 2, {0, 0, 0, 1}), o), 1, 1), (Rgb{255, 255, 255}));
}

TEST(PresetRun, LookupTexture) {
  RunOptions o;
  o.viewport = Size{4, 1};
  Image out = run("lookup.cgp", flat(1, 1, {0, 0, 0, 1}), o);
  // lut.png is red, blue; nearest over 4 pixels: red, red, blue, blue.
  EXPECT_EQ(rgb(out, 0, 0), (Rgb{255, 0, 0}));
  EXPECT_EQ(rgb(out, 1, 0), (Rgb{255, 0, 0}));
  EXPECT_EQ(rgb(out, 2, 0), (Rgb{0, 0, 255}));
  EXPECT_EQ(rgb(out, 3, 0), (Rgb{0, 0, 255}));
}

TEST(PresetRun, OrigPassPrevAndAliasInputs) {
  RunOptions o;
  o.viewport = Size{2, 2};
  // Input red 0.8 (204); pass 0 halves it (102), pass 1 inverts that (153).
  Image out = run("passes.cgp", flat(2, 2, {0.8f, 0, 0, 1}), o);
  EXPECT_EQ(rgb(out, 1, 1), (Rgb{204, 102, 153}));
}

TEST(PresetRun, PreviousFramesAndPassSizes) {
  RunOptions o;
  o.viewport = Size{3, 1};
  const Image in = flat(1, 1, {0.8f, 0, 0, 1});
  // One frame: no earlier frames yet, PREV and PREV6 are black; PASS1 is 3 wide.
  EXPECT_EQ(rgb(run("history.cgp", in, o), 0, 0), (Rgb{0, 0, 3}));
  o.frames = 7;  // PREV holds frame 5's original; PREV6 would be frame -1
  EXPECT_EQ(rgb(run("history.cgp", in, o), 0, 0), (Rgb{204, 0, 3}));
  o.frames = 8;
  EXPECT_EQ(rgb(run("history.cgp", in, o), 0, 0), (Rgb{204, 204, 3}));
}

// cgvk-preset's command line.
struct Cli {
  int status = 0;
  std::string err;
};

// A temporary file of the running test's own, in the test program's folder.
std::string tempFile(const std::string& suffix) {
  static const test::TempDir dir("preset");
  return dir.path(std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) + suffix);
}

Cli cgvkPreset(const std::string& args) {
  test::ToolRun run = test::runTool(test::binPath("cgvk-preset") + " " + args);
  return {run.status, run.err};
}

std::string inputPng() {
  std::string p = tempFile("_in.png");
  flat(2, 2, {0.8f, 0.2f, 0.4f, 1}).savePng(p);
  return p;
}

TEST(PresetCli, SizeFramesAndParam) {
  std::string out = tempFile("_out.png");
  Cli r = cgvkPreset(presetPath("solid.cgp") + " " + inputPng() + " " + out + " --size 3x2 --param RED=1 --validation");
  ASSERT_EQ(r.status, 0) << r.err;
  Image img = Image::load(out);
  EXPECT_EQ(img.width(), 3u);
  EXPECT_EQ(img.height(), 2u);
  EXPECT_TRUE(storesAs(rgb(img, 2, 1), {1, 0.5, 0.75}));
  r = cgvkPreset(presetPath("frames.cgp") + " " + inputPng() + " " + out + " --size=1x1 --frames 3 --frame-count=5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(rgb(Image::load(out), 0, 0), (Rgb{7, 1, 0}));
}

TEST(PresetCli, WarnsAboutParametersNoPassDeclares) {
  Cli r = cgvkPreset(presetPath("parameters.cgp") + " " + inputPng() + " " + tempFile("_out.png"));
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.err.find("parameters.cgp(7) : warning: parameter 'UNUSED' is set, but no pass declares it"),
            std::string::npos)
      << r.err;
}

TEST(PresetCli, Diagnostics) {
  const std::string out = " " + tempFile("_out.png");
  struct Case {
    std::string args, message;
    int status;
  } cases[] = {
      {presetPath("bad/missing-shader.cgp") + " " + inputPng() + out,
       "missing-shader.cgp(3) : error: shader1: cannot open '" + presetPath("shaders/no-such-shader.cg") + "'", 1},
      {presetPath("bad/bad-scale-type.cgp") + " " + inputPng() + out,
       "bad-scale-type.cgp(3) : error: scale_type0: 'sideways' is not one of source, viewport, absolute", 1},
      {presetPath("bad/bad-bool.cgp") + " " + inputPng() + out,
       "bad-bool.cgp(3) : error: filter_linear0: 'maybe' is not true or false", 1},
      {presetPath("bad/missing-texture.cgp") + " " + inputPng() + out,
       "missing-texture.cgp(4) : error: lookup texture 'LUT': cannot load image", 1},
      {presetPath("bad/no-shaders.cgp") + " " + inputPng() + out, "no-shaders.cgp : error: the preset does not say", 1},
      {presetPath("bad/absolute-without-size.cgp") + " " + inputPng() + out,
       "absolute-without-size.cgp(3) : error: scale_type0 is absolute, but neither scale0 nor scale_x0", 1},
      {presetPath("no-such.cgp") + " " + inputPng() + out, "no-such.cgp : error: cannot open the preset", 1},
      {presetPath("solid.cgp") + " /no/such/input.png" + out, "cgvk-preset: cannot load image '/no/such/input.png'", 1},
      {presetPath("solid.cgp") + " " + inputPng() + out + " --param NOPE=1",
       "--param NOPE: no pass declares a parameter 'NOPE'; the parameters are RED", 2},
      {presetPath("solid.cgp") + " " + inputPng() + out + " --size 0x4", "--size takes a whole number from 1", 2},
      {presetPath("solid.cgp") + " " + inputPng() + out + " --frames", "--frames needs a value", 2},
      {presetPath("solid.cgp") + " " + inputPng(), "expected PRESET.cgp IN.png OUT.png", 2},
  };
  for (const Case& c : cases) {
    Cli r = cgvkPreset(c.args);
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
}

TEST(PresetCli, CompileErrorsAreTheCompilersMessages) {
  std::string dir = tempFile("_");
  test::writeFile(dir + "broken.cg", "float4 main_fragment() : COLOR { return undefined_name; }\n");
  test::writeFile(dir + "broken.cgp", "shaders = 1\nshader0 = " + dir + "broken.cg\n");
  Cli r = cgvkPreset(dir + "broken.cgp " + inputPng() + " " + dir + "broken.png");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("pass 0: cannot compile main_vertex"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace cgvk::preset
