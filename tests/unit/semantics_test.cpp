// The semantic table as cg-facts states it: spellings in any case, aliases,
// indices, and what an unknown or misplaced semantic reports.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "cgvk/semantics.h"
#include "sema/semantics.h"

namespace cgvk {
namespace {

struct Resolved {
  bool found = false;
  bool known = false;
  std::string canonical;
  int32_t location = -1;
  std::string builtin;
};

Resolved resolve(std::string_view written, SemanticUse use) {
  Resolved r;
  auto info = resolveSemantic(written, use, &r.known);
  r.found = info.has_value();
  if (info) r.canonical = info->canonical, r.location = info->location, r.builtin = info->builtin;
  return r;
}

TEST(Semantics, GenericAttributeLocationsInAnyCase) {
  // cg-facts, "Semantics": POSITION 0, NORMAL 2, COLOR0 3, TEXCOORD0..7 8..15.
  EXPECT_EQ(resolve("POSITION", SemanticUse::VertexIn).location, 0);
  EXPECT_EQ(resolve("normal", SemanticUse::VertexIn).location, 2);
  Resolved color = resolve("Color", SemanticUse::VertexIn);
  EXPECT_EQ(color.canonical, "COLOR0");
  EXPECT_EQ(color.location, 3);
  Resolved tc = resolve("texcoord7", SemanticUse::VertexIn);
  EXPECT_EQ(tc.canonical, "TEXCOORD7");
  EXPECT_EQ(tc.location, 15);
  EXPECT_EQ(resolve("POSITION", SemanticUse::VertexOut).builtin, "Position");
}

TEST(Semantics, AliasesNameTheCanonicalSemantic) {
  Resolved diffuse = resolve("DIFFUSE", SemanticUse::VertexIn);
  EXPECT_EQ(diffuse.canonical, "COLOR0");
  EXPECT_EQ(diffuse.location, 3);
  EXPECT_EQ(resolve("specular", SemanticUse::VertexIn).canonical, "COLOR1");
  Resolved tex = resolve("TEX3", SemanticUse::VertexIn);  // a base alias keeps its index
  EXPECT_EQ(tex.canonical, "TEXCOORD3");
  EXPECT_EQ(tex.location, 11);
  EXPECT_EQ(resolve("HPOS", SemanticUse::VertexOut).builtin, "Position");
}

TEST(Semantics, UnknownMisplacedAndOutOfRange) {
  Resolved depth = resolve("DEPTH", SemanticUse::VertexIn);  // a fragment output
  EXPECT_FALSE(depth.found);
  EXPECT_TRUE(depth.known);
  Resolved past = resolve("TEXCOORD8", SemanticUse::VertexIn);
  EXPECT_FALSE(past.found);
  EXPECT_EQ(semanticIndexRange("texcoord8", SemanticUse::VertexIn), "TEXCOORD0-7");
  EXPECT_EQ(semanticIndexRange("POSITION", SemanticUse::VertexIn), "");
  for (std::string_view bad : {"TEXCOORD0001", "TEXCOORD99999999999999999999", "NOSUCH", "", "7"}) {
    Resolved r = resolve(bad, SemanticUse::VertexIn);
    EXPECT_FALSE(r.found) << bad;
    EXPECT_FALSE(r.known) << bad;
  }
  // Longer than any semantic: nothing, however it ends.
  std::string longName(200, 'A');
  EXPECT_FALSE(resolve(longName + "0", SemanticUse::VertexIn).found);
  EXPECT_EQ(semanticIndexRange(longName, SemanticUse::VertexIn), "");
  EXPECT_FALSE(resolve("TEXCOORD" + std::string(40, ' '), SemanticUse::VertexIn).found);
}

// The public lookups the runtime uses (cgvk/semantics.h). Expected values:
// cg-facts' profile-page tables ("Varying input semantics -> generic
// attributes", "Output semantics"); VPOS and DEPR are the window position's
// and the depth output's other spellings in NVIDIA's fragment profile pages.
TEST(SemanticNames, AliasesFoldWhateverTheStage) {
  const std::pair<const char*, const char*> kCases[] = {
      {"POSITION0", "POSITION"}, {"position", "POSITION"}, {"HPOS", "POSITION"},   {"hpos", "POSITION"},
      {"COLOR", "COLOR0"},       {"Col1", "COLOR1"},       {"COL0", "COLOR0"},     {"DIFFUSE", "COLOR0"},
      {"specular", "COLOR1"},    {"TEX3", "TEXCOORD3"},    {"tex0", "TEXCOORD0"},  {"texcoord", "TEXCOORD0"},
      {"PSIZ", "PSIZE"},         {"FOGC", "FOG"},          {"FOGCOORD", "FOG"},    {"VPOS", "WPOS"},
      {"vpos", "WPOS"},          {"DEPR", "DEPTH"},        {"Depr", "DEPTH"},      {"WPOS", "WPOS"},
      {"BCOL1", "BCOL1"},        {"CLP5", "CLP5"},         {"ATTR12", "ATTR12"},   {"TANGENT", "TANGENT"},
  };
  for (const auto& [written, canonical] : kCases) {
    EXPECT_EQ(canonicalSemantic(written), canonical) << written;
    EXPECT_TRUE(nameSemantic(written).known) << written;
  }
  // Names the table lacks keep their spelling, upper-cased, aliases folded.
  EXPECT_EQ(canonicalSemantic("MySemantic"), "MYSEMANTIC");
  EXPECT_FALSE(nameSemantic("MySemantic").known);
  EXPECT_EQ(canonicalSemantic("tex9"), "TEXCOORD9");
  EXPECT_FALSE(nameSemantic("TEX9").known);
  EXPECT_EQ(canonicalSemantic("POSITION1"), "POSITION1");
  EXPECT_EQ(canonicalSemantic(std::string(40, 'a')), std::string(40, 'A'));
  SemanticName tex = nameSemantic("tex3");
  EXPECT_EQ(tex.base, "TEXCOORD");
  EXPECT_EQ(tex.index, 3u);
}

TEST(SemanticNames, AliasesResolveWhereTheirSemanticLives) {
  EXPECT_EQ(resolve("COL1", SemanticUse::VertexIn).location, 4);      // COLOR1, SPECULAR: attribute 4
  EXPECT_EQ(resolve("FOGCOORD", SemanticUse::VertexIn).location, 5);  // TESSFACTOR, FOGCOORD: 5
  EXPECT_EQ(resolve("POSITION0", SemanticUse::VertexIn).location, 0);
  EXPECT_EQ(resolve("POSITION0", SemanticUse::VertexIn).canonical, "POSITION");
  EXPECT_EQ(resolve("hpos", SemanticUse::VertexOut).builtin, "Position");
  EXPECT_EQ(resolve("PSIZ", SemanticUse::VertexOut).builtin, "PointSize");
  Resolved vpos = resolve("VPOS", SemanticUse::FragmentIn);
  EXPECT_EQ(vpos.builtin, "FragCoord");
  EXPECT_EQ(vpos.canonical, "WPOS");
  Resolved depr = resolve("DEPR", SemanticUse::FragmentOut);
  EXPECT_EQ(depr.builtin, "FragDepth");
  EXPECT_EQ(depr.canonical, "DEPTH");
  EXPECT_FALSE(resolve("DEPR", SemanticUse::VertexOut).found);
  EXPECT_TRUE(resolve("DEPR", SemanticUse::VertexOut).known);
  EXPECT_EQ(resolve("tex7", SemanticUse::VertexIn).location, 15);  // TEXCOORD0..7: 8..15
}

TEST(SemanticNames, BuiltinsAndLocationsNameTheirSemantic) {
  EXPECT_EQ(builtinSemantic("Position", SemanticUse::VertexOut), "POSITION");
  EXPECT_EQ(builtinSemantic("PointSize", SemanticUse::VertexOut), "PSIZE");
  EXPECT_EQ(builtinSemantic("FragCoord", SemanticUse::FragmentIn), "WPOS");
  EXPECT_EQ(builtinSemantic("FrontFacing", SemanticUse::FragmentIn), "FACE");
  EXPECT_EQ(builtinSemantic("FragDepth", SemanticUse::FragmentOut), "DEPTH");
  EXPECT_EQ(builtinSemantic("FragDepth", SemanticUse::VertexOut), "");
  EXPECT_EQ(builtinSemantic("VertexIndex", SemanticUse::VertexIn), "");
  EXPECT_EQ(builtinSemantic("", SemanticUse::VertexIn), "");
  // Fragment outputs COLOR0-3 are render targets 0-3.
  EXPECT_EQ(semanticAtLocation(0, SemanticUse::FragmentOut), "COLOR0");
  EXPECT_EQ(semanticAtLocation(3, SemanticUse::FragmentOut), "COLOR3");
  EXPECT_EQ(semanticAtLocation(4, SemanticUse::FragmentOut), "");
  EXPECT_EQ(semanticAtLocation(-1, SemanticUse::FragmentOut), "");
  EXPECT_EQ(semanticAtLocation(9, SemanticUse::VertexIn), "TEXCOORD1");
  EXPECT_EQ(semanticAtLocation(2, SemanticUse::VertexIn), "NORMAL");
  EXPECT_EQ(semanticUse(Stage::Fragment, true), SemanticUse::FragmentOut);
  EXPECT_EQ(semanticUse(Stage::Vertex, false), SemanticUse::VertexIn);
}

}  // namespace
}  // namespace cgvk
