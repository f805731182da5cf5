// The semantic table as cg-facts states it: spellings in any case, aliases,
// indices, and what an unknown or misplaced semantic reports.
#include <gtest/gtest.h>

#include <string>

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

}  // namespace
}  // namespace cgvk
