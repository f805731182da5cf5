// Linking separately compiled vertex and fragment programs by semantic.
#include "render_fixture.h"

namespace cgvk::test {
namespace {

TEST(RenderLink, MissingVertexOutputNamesTheSemantic) {
  try {
    flatPair("unlinkedF");
    FAIL() << "expected a link error";
  } catch (const Error& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("TEXCOORD3"), std::string::npos) << m;
    EXPECT_NE(m.find("t (TEXCOORD3"), std::string::npos) << m;
  }
}

// The two programs come from separate compiles of separate sources; the
// fragment program names its input differently, and only the semantic
// (hence the location) joins them.
TEST(RenderLink, SeparateCompilesLinkBySemantic) {
  CompileOptions vo;
  vo.entry = "flatV";
  CompileResult v = compileFile(programPath("flat.cg"), vo);
  ASSERT_TRUE(v.ok());
  CompileOptions fo;
  fo.entry = "main";
  fo.stage = Stage::Fragment;
  CompileResult f = compile("float4 main(float2 coords : TEXCOORD0) : COLOR { return float4(coords, 0, 1); }",
                            "other.cg", fo);
  ASSERT_TRUE(f.ok());
  auto p = RenderProgram::fromCompiled(renderDevice(), v, f);
  p->setInput("POSITION", rect(-1, -1, 1, 1), 4);
  p->setInput("COLOR0", repeat({0, 0, 0, 1}, 6), 4);
  p->setInput("TEXCOORD0", repeat({0.25f, 0.75f}, 6), 2);
  Image img = p->draw(Primitive::Triangles, 6, 4, 4);
  // 0.25 * 255 = 63.75 -> 64; 0.75 * 255 = 191.25 -> 191.
  EXPECT_EQ(img.pixel8(2, 2), (std::array<uint8_t, 4>{64, 191, 0, 255}));
}

TEST(RenderLink, CaptureModeVertexProgramIsRejected) {
  CompileOptions vo;
  vo.entry = "flatV";
  vo.vertexMode = VertexOutputMode::TransformFeedback;
  CompileOptions fo;
  fo.entry = "flatF";
  fo.stage = Stage::Fragment;
  EXPECT_THROW(RenderProgram::fromCompiled(renderDevice(), compileFile(programPath("flat.cg"), vo),
                                           compileFile(programPath("flat.cg"), fo)),
               Error);
}

}  // namespace
}  // namespace cgvk::test
