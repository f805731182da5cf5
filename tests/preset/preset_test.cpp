// The preset format and pass planning, without a device: key = value
// lines, every key of preset_keys.def with its defaults and bad values,
// libretro's texture names, #pragma parameter lines and the sizes,
// formats and sampling of each pass, worked out by hand.
#include <gtest/gtest.h>

#include "preset/bindings.h"
#include "preset/names.h"
#include "preset/parameters.h"
#include "preset/plan.h"
#include "preset/preset.h"

namespace cgvk::preset {
namespace {

Preset read(const std::string& text) { return readPreset(Config::parse(text, "test.cgp")); }

// The message of the PresetError that reading `text` throws.
std::string errorOf(const std::string& text) {
  try {
    read(text);
  } catch (const PresetError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PresetConfig, QuotesCommentsAndBlankLines) {
  Config c = Config::parse("# a comment\n\n  shaders = \"2\"  # two\nshader0=a.cg\r\nname = \"a # b\"\n", "p.cgp");
  EXPECT_EQ(c.find("shaders")->value, "2");
  EXPECT_EQ(c.find("shaders")->line, 3u);
  EXPECT_EQ(c.find("shader0")->value, "a.cg");
  EXPECT_EQ(c.find("name")->value, "a # b");
  EXPECT_EQ(c.find("missing"), nullptr);
}

TEST(PresetConfig, OtherLinesAreSkippedAsRetroArchSkipsThem) {
  Config c = Config::parse("/*\nA note = with words\nshaders 2\n*/\nshader0 = a.cg // the first pass\nalias0 = \"\"\n",
                           "p.cgp");
  EXPECT_EQ(c.find("shaders"), nullptr);
  EXPECT_EQ(c.find("shader0")->value, "a.cg");
  EXPECT_EQ(c.find("alias0")->value, "");
  try {
    Config::parse("shaders = 1\nshader0 = \"a.cg\n", "p.cgp");
    FAIL();
  } catch (const PresetError& e) {
    EXPECT_EQ(std::string(e.what()), "p.cgp(2) : error: the value of 'shader0' has no closing quote");
  }
}

TEST(PresetKeys, DefaultsAreRetroArchs) {
  Preset p = read("shaders = 1\nshader0 = shaders/a.cg\n");
  ASSERT_EQ(p.passes.size(), 1u);
  const Pass& a = p.passes[0];
  EXPECT_EQ(a.shaderPath, "shaders/a.cg");
  EXPECT_FALSE(a.filterLinear.has_value());
  EXPECT_EQ(a.wrap, Wrap::ClampToBorder);
  EXPECT_FALSE(a.floatFramebuffer || a.srgbFramebuffer || a.mipmapInput || a.scaled);
  EXPECT_EQ(a.frameCountMod, 0u);
  EXPECT_EQ(a.x.type, ScaleType::Source);
  EXPECT_EQ(a.x.scale, 1.0f);
}

TEST(PresetKeys, EveryPassKeyIsRead) {
  Preset p = read(
      "shaders = 2\nshader0 = a.cg\nshader1 = /abs\\b.cg\n"
      "filter_linear0 = true\nwrap_mode0 = mirrored_repeat\nfloat_framebuffer0 = 1\nsrgb_framebuffer1 = true\n"
      "mipmap_input1 = true\nframe_count_mod0 = 3\nalias0 = FIRST\n"
      "scale_type_x0 = viewport\nscale_x0 = 0.5\nscale_type_y0 = absolute\nscale_y0 = 20\n"
      "scale_type1 = source\nscale1 = 3\nscale_x1 = 7\n");
  const Pass& a = p.passes[0];
  const Pass& b = p.passes[1];
  EXPECT_EQ(a.shaderPath, "a.cg");
  EXPECT_EQ(b.shaderPath, "/abs/b.cg");
  EXPECT_EQ(a.filterLinear, std::optional<bool>(true));
  EXPECT_EQ(a.wrap, Wrap::MirroredRepeat);
  EXPECT_TRUE(a.floatFramebuffer);
  EXPECT_TRUE(b.srgbFramebuffer);
  EXPECT_TRUE(b.mipmapInput);
  EXPECT_EQ(a.frameCountMod, 3u);
  EXPECT_EQ(a.alias, "FIRST");
  EXPECT_TRUE(a.scaled);
  EXPECT_EQ(a.x.type, ScaleType::Viewport);
  EXPECT_EQ(a.x.scale, 0.5f);
  EXPECT_EQ(a.y.type, ScaleType::Absolute);
  EXPECT_EQ(a.y.size, 20u);
  // scaleN overrides scale_xN, as in RetroArch.
  EXPECT_EQ(b.x.scale, 3.0f);
  EXPECT_EQ(b.y.scale, 3.0f);
}

TEST(PresetKeys, LookupTexturesAndParameters) {
  Preset p = read(
      "shaders = 1\nshader0 = s/a.cg\ntextures = \"LUT; MASK\"\nLUT = img/lut.png\nLUT_linear = false\n"
      "LUT_wrap_mode = repeat\nMASK = m.png\nMASK_mipmap = true\nparameters = \"A;B;C\"\nA = 0.5\nC = -2\n");
  ASSERT_EQ(p.textures.size(), 2u);
  EXPECT_EQ(p.textures[0].name, "LUT");
  EXPECT_EQ(p.textures[0].path, "img/lut.png");
  EXPECT_FALSE(p.textures[0].linear);
  EXPECT_EQ(p.textures[0].wrap, Wrap::Repeat);
  EXPECT_TRUE(p.textures[1].linear);
  EXPECT_EQ(p.textures[1].wrap, Wrap::ClampToBorder);
  EXPECT_TRUE(p.textures[1].mipmap);
  ASSERT_EQ(p.parameters.size(), 2u);  // B has no value: the shader's default stays
  EXPECT_EQ(p.parameters[0].name, "A");
  EXPECT_EQ(p.parameters[0].value, 0.5f);
  EXPECT_EQ(p.parameters[1].value, -2.0f);
}

TEST(PresetKeys, BadValuesNameTheKeyAndLine) {
  EXPECT_EQ(errorOf("shaders = 1\nshader0 = a.cg\nscale_type0 = sideways\n"),
            "test.cgp(3) : error: scale_type0: 'sideways' is not one of source, viewport, absolute");
  EXPECT_EQ(errorOf("shaders = 1\nshader0 = a.cg\nwrap_mode0 = clamp\n"),
            "test.cgp(3) : error: wrap_mode0: 'clamp' is not one of clamp_to_border, clamp_to_edge, repeat, "
            "mirrored_repeat");
  EXPECT_EQ(errorOf("shaders = 1\nshader0 = a.cg\nfilter_linear0 = maybe\n"),
            "test.cgp(3) : error: filter_linear0: 'maybe' is not true or false");
  EXPECT_EQ(errorOf("shaders = 1\nshader0 = a.cg\nframe_count_mod0 = -1\n"),
            "test.cgp(3) : error: frame_count_mod0: '-1' is not a whole number");
  EXPECT_EQ(errorOf("shaders = 1\nshader0 = a.cg\nscale_type0 = source\nscale0 = 0\n"),
            "test.cgp(4) : error: scale0: '0' is not a positive scale");
  EXPECT_EQ(errorOf("shaders = 1\nshader0 = a.cg\nscale_type0 = absolute\nscale0 = 2.5\n"),
            "test.cgp(4) : error: scale0: '2.5' is not a size in pixels (a whole number from 1 to 65536)");
  EXPECT_EQ(errorOf("shaders = 1\nshader0 = a.cg\nscale_type_y0 = absolute\n"),
            "test.cgp(3) : error: scale_type_y0 is absolute, but neither scale0 nor scale_y0 gives the size in pixels");
  EXPECT_EQ(errorOf("shaders = 1\nshader0 = a.cg\nalias0 = \"two words\"\n"),
            "test.cgp(3) : error: alias0: 'two words' is not a name (letters, digits, _)");
  EXPECT_EQ(errorOf("shaders = 1\nshader0 = a.cg\nparameters = X\nX = lots\n"),
            "test.cgp(4) : error: X: 'lots' is not a number");
}

TEST(PresetKeys, MissingPassesAndTextures) {
  EXPECT_EQ(errorOf("shader0 = a.cg\n"), "test.cgp : error: the preset does not say how many passes it has ('shaders = N')");
  EXPECT_EQ(errorOf("shaders = 0\n"), "test.cgp(1) : error: shaders: '0' is not a number of passes from 1 to 64");
  EXPECT_EQ(errorOf("shaders = 2\nshader0 = a.cg\n"), "test.cgp(1) : error: the preset has 2 passes, but shader1 is not set");
  EXPECT_EQ(errorOf("shaders = 1\nshader0 = a.cg\ntextures = LUT\n"),
            "test.cgp(3) : error: lookup texture 'LUT' has no file ('LUT = FILE')");
}

TEST(PresetNames, TexturesAsEachPassSeesThem) {
  using K = TextureRef::Kind;
  const std::vector<std::string> aliases = {"FIRST", "", "THIRD"};
  EXPECT_EQ(resolveTextureName("ORIG", 0, aliases), (TextureRef{K::Original, 0}));
  EXPECT_EQ(resolveTextureName("PREV", 0, aliases), (TextureRef{K::Previous, 0}));
  EXPECT_EQ(resolveTextureName("PREV6", 2, aliases), (TextureRef{K::Previous, 6}));
  EXPECT_FALSE(resolveTextureName("PREV7", 2, aliases));
  // PASSn is pass n - 1's output, seen from later passes only.
  EXPECT_EQ(resolveTextureName("PASS1", 1, aliases), (TextureRef{K::PassOutput, 0}));
  EXPECT_EQ(resolveTextureName("PASS2", 3, aliases), (TextureRef{K::PassOutput, 1}));
  EXPECT_FALSE(resolveTextureName("PASS2", 1, aliases));
  EXPECT_FALSE(resolveTextureName("PASS0", 3, aliases));
  // PASSPREVn is n passes back: PASSPREV1 is the pass's own input.
  EXPECT_EQ(resolveTextureName("PASSPREV1", 3, aliases), (TextureRef{K::PassOutput, 2}));
  EXPECT_EQ(resolveTextureName("PASSPREV3", 3, aliases), (TextureRef{K::PassOutput, 0}));
  EXPECT_EQ(resolveTextureName("PASSPREV4", 3, aliases), (TextureRef{K::Original, 0}));  // before the first pass
  EXPECT_FALSE(resolveTextureName("PASSPREV5", 3, aliases));
  EXPECT_EQ(resolveTextureName("FIRST", 1, aliases), (TextureRef{K::PassOutput, 0}));
  EXPECT_FALSE(resolveTextureName("FIRST", 0, aliases));  // its own output
  EXPECT_FALSE(resolveTextureName("THIRD", 2, aliases));
  EXPECT_FALSE(resolveTextureName("decal", 2, aliases));
}

TEST(PresetBindings, SamplersByName) {
  Reflection vertex, fragment;
  for (const char* path : {"decal", "ORIG.texture", "LUT", "PASS1.texture", "IN.texture"}) {
    Sampler s;
    s.path = path;
    fragment.samplers.push_back(s);
  }
  PassBindings b = bindPass(vertex, fragment, 1, {""}, {"LUT"}, {});
  using W = SamplerBinding::What;
  ASSERT_EQ(b.samplers.size(), 5u);
  EXPECT_EQ(b.samplers[0].what, W::Source);
  EXPECT_EQ(b.samplers[1].what, W::Texture);
  EXPECT_EQ(b.samplers[1].texture, (TextureRef{TextureRef::Kind::Original, 0}));
  EXPECT_EQ(b.samplers[2].what, W::Lookup);
  EXPECT_EQ(b.samplers[3].texture, (TextureRef{TextureRef::Kind::PassOutput, 0}));
  EXPECT_EQ(b.samplers[4].what, W::Source);  // a second unnamed sampler reads the input, with a warning
  ASSERT_EQ(b.warnings.size(), 1u);
  EXPECT_NE(b.warnings[0].find("'IN.texture'"), std::string::npos);
}

TEST(PresetParameters, PragmaLinesAsRetroArchReadsThem) {
  auto ps = scanParameters(
      "#pragma parameter A \"Label A\" 0.5 0.0 1.0 0.05\n"
      "  #  pragma   parameter B \"B, with spaces\" -8 -20 0 // default, minimum, maximum\n"
      "#pragma once\n#pragma parameter C \"C\" 2 1 3\n",
      "s.cg");
  ASSERT_EQ(ps.size(), 3u);
  EXPECT_EQ(ps[0].name, "A");
  EXPECT_EQ(ps[0].label, "Label A");
  EXPECT_EQ(ps[0].value, 0.5f);
  EXPECT_EQ(ps[0].step, 0.05f);
  EXPECT_EQ(ps[1].initial, -8.0f);
  EXPECT_EQ(ps[1].minimum, -20.0f);
  EXPECT_EQ(ps[1].label, "B, with spaces");
  EXPECT_FLOAT_EQ(ps[2].step, 0.2f);  // a tenth of the range when left out
  try {
    scanParameters("\n#pragma parameter D \"D\" 1\n", "s.cg");
    FAIL();
  } catch (const PresetError& e) {
    EXPECT_EQ(e.line, 2u);
  }
}

TEST(PresetParameters, PresetValuesAndOverrides) {
  auto ps = scanParameters("#pragma parameter A \"A\" 1 0 2 0.1\n#pragma parameter B \"B\" 3 0 4 1\n", "s.cg");
  mergeParameters(ps, scanParameters("#pragma parameter A \"again\" 9 0 9 1\n", "t.cg"));
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_EQ(ps[0].value, 1.0f);  // the first declaration wins
  Preset preset = read("shaders = 1\nshader0 = a.cg\nparameters = B;Z\nB = 0.5\nZ = 1\n");
  auto warnings = applyPresetValues(ps, preset);
  EXPECT_EQ(ps[1].value, 0.5f);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("test.cgp(5) : warning: parameter 'Z'"), std::string::npos);
  overrideParameter(ps, "A", 1.5f);
  EXPECT_EQ(ps[0].value, 1.5f);
  EXPECT_THROW(overrideParameter(ps, "NOPE", 1), Error);
}

TEST(PresetPlan, SizesOfEveryScaleType) {
  Preset p = read(
      "shaders = 4\nshader0 = a\nshader1 = b\nshader2 = c\nshader3 = d\n"
      "scale_type0 = source\nscale0 = 2\n"                                      // 10x6 -> 20x12
      "scale_type_x1 = absolute\nscale_x1 = 7\nscale_type_y1 = source\nscale_y1 = 1.5\n"  // 7x18
      "scale_type2 = viewport\nscale2 = 0.5\n");                                // half of 100x40
  Plan plan = planPasses(p, {10, 6}, Size{100, 40});
  ASSERT_EQ(plan.passes.size(), 4u);
  EXPECT_EQ(plan.passes[0].size, (Size{20, 12}));
  EXPECT_EQ(plan.passes[1].size, (Size{7, 18}));
  EXPECT_EQ(plan.passes[2].size, (Size{50, 20}));
  EXPECT_EQ(plan.passes[3].size, (Size{100, 40}));  // no scale: the viewport
  EXPECT_FALSE(plan.finalBlit);
}

TEST(PresetPlan, AnUnscaledPassBeforeTheLastIsItsInputsSize) {
  // tvout+interlacing: pass 0 scales x to the viewport, pass 1 has no scale
  // (RetroArch's GL driver: source 1.0), the last draws into the viewport.
  Plan plan = planPasses(read("shaders = 3\nshader0 = a\nscale_type_x0 = viewport\nscale_type_y0 = source\n"
                              "shader1 = b\nshader2 = c\n"),
                         {10, 6}, Size{40, 24});
  ASSERT_EQ(plan.passes.size(), 3u);
  EXPECT_EQ(plan.passes[0].size, (Size{40, 6}));
  EXPECT_EQ(plan.passes[1].size, (Size{40, 6}));
  EXPECT_EQ(plan.passes[2].size, (Size{40, 24}));
}

TEST(PresetPlan, GlTexturesFollowRetroArchsRenderChain) {
  // A 64x48 frame: a 256x256 texture; source 2.0 holds 512 a side; viewport
  // 1.0 (x) of a 300-wide viewport holds 512 (x) and source 1.0 (y) 512;
  // absolute 100x10: 128x16; the last pass, unscaled, is the viewport.
  Plan plan = planPasses(read("shaders = 4\nshader0 = a\nscale_type0 = source\nscale0 = 2\n"
                              "shader1 = b\nscale_type_x1 = viewport\nscale_type_y1 = source\n"
                              "shader2 = c\nscale_type2 = absolute\nscale_x2 = 100\nscale_y2 = 10\nshader3 = d\n"),
                         {64, 48}, Size{300, 200}, true);
  EXPECT_EQ(plan.inputTexture, (Size{256, 256}));
  ASSERT_EQ(plan.passes.size(), 4u);
  EXPECT_EQ(plan.passes[0].size, (Size{128, 96}));
  EXPECT_EQ(plan.passes[0].texture, (Size{512, 512}));
  EXPECT_EQ(plan.passes[1].size, (Size{300, 96}));
  EXPECT_EQ(plan.passes[1].texture, (Size{512, 512}));
  EXPECT_EQ(plan.passes[2].texture, (Size{128, 16}));
  EXPECT_EQ(plan.passes[3].texture, (Size{300, 200}));
  // A frame larger than 256: the next power of two over its larger side.
  EXPECT_EQ(planPasses(read("shaders = 1\nshader0 = a\n"), {320, 240}, Size{640, 480}, true).inputTexture,
            (Size{512, 512}));
  // Without them, every texture is its picture's size.
  Plan exact = planPasses(read("shaders = 1\nshader0 = a\nscale_type0 = source\nscale0 = 2\n"), {64, 48}, std::nullopt);
  EXPECT_EQ(exact.passes[0].texture, (Size{128, 96}));
  EXPECT_EQ(exact.inputTexture, (Size{64, 48}));
}

TEST(PresetPlan, DefaultViewport) {
  // Nothing depends on the viewport: the chain's own size, no blit.
  Plan own = planPasses(read("shaders = 1\nshader0 = a\nscale_type0 = source\nscale0 = 3\n"), {10, 6}, std::nullopt);
  EXPECT_EQ(own.viewport, (Size{30, 18}));
  EXPECT_FALSE(own.finalBlit);
  // The last pass draws into the viewport: three times the input.
  Plan three = planPasses(read("shaders = 1\nshader0 = a\n"), {10, 6}, std::nullopt);
  EXPECT_EQ(three.viewport, (Size{30, 18}));
  // A last pass of its own size under another viewport is blitted into it.
  Plan blit = planPasses(read("shaders = 1\nshader0 = a\nscale_type0 = source\n"), {10, 6}, Size{20, 12});
  EXPECT_TRUE(blit.finalBlit);
  EXPECT_EQ(blit.passes[0].size, (Size{10, 6}));
}

TEST(PresetPlan, FormatsAndSamplingBelongToTheReader) {
  Preset p = read(
      "shaders = 3\nshader0 = a\nshader1 = b\nshader2 = c\n"
      "filter_linear0 = false\nwrap_mode0 = repeat\nfloat_framebuffer0 = true\nsrgb_framebuffer0 = true\n"
      "filter_linear1 = true\nwrap_mode1 = clamp_to_edge\nmipmap_input1 = true\nsrgb_framebuffer1 = true\n"
      "srgb_framebuffer2 = true\n");
  Plan plan = planPasses(p, {8, 8}, Size{16, 16});
  EXPECT_EQ(plan.originalSampling.filter, Filter::Nearest);
  EXPECT_EQ(plan.originalSampling.wrap, Wrap::Repeat);
  EXPECT_EQ(plan.passes[0].format, ColorFormat::RGBA32F);  // float wins over sRGB
  EXPECT_EQ(plan.passes[0].sampling.filter, Filter::Linear);  // as pass 1 reads it
  EXPECT_EQ(plan.passes[0].sampling.wrap, Wrap::ClampToEdge);
  EXPECT_TRUE(plan.passes[0].mipmaps);
  EXPECT_EQ(plan.passes[1].format, ColorFormat::SRGBA8);
  EXPECT_EQ(plan.passes[1].sampling.filter, Filter::Linear);  // pass 2 leaves it unset: RetroArch's smooth default
  EXPECT_EQ(plan.passes[2].format, ColorFormat::RGBA8);  // the viewport is the 8-bit screen
}

TEST(PresetPlan, HugePassesAreRefused) {
  Preset p = read("shaders = 1\nshader0 = a\nscale_type0 = source\nscale0 = 1000\n");
  EXPECT_THROW(planPasses(p, {64, 48}, std::nullopt), PresetError);
}

}  // namespace
}  // namespace cgvk::preset
