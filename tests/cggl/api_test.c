/*
 * cgGL's calls against values worked out by hand, in a headless core
 * context: the profiles before and after a context is current; a quad
 * drawn with NVIDIA's OpenGL profile names (arbvp1, arbfp1) from client
 * memory, its matrix an inverted state matrix, its colour from a
 * normalized byte colour attribute, a uniform array element picked by an
 * int uniform and a 2x2 matrix; values changed after the bind (cgGL's and
 * cg.h's setters) reaching the next draw; the getters; texture units and
 * objects; a varying's current value; the GL program's id.
 *
 * The quad spans clip space; the modelview matrix scales by 2 and the
 * program gets its inverse, so the quad covers x, y in [-0.5, 0.5]: on 8 x 8
 * pixels the columns and rows 2..5. Its colour is
 *   (colour.r * tint[pick].r, mul(w, (1, 2)), tint[pick].a)
 * with colour.r = 255/255 and w = ((0.1, 0.2), (0.05, 0.1)): (t, 0.5, 0.25, 1)
 * (a transposed w would give green 0.2 and blue 0.4).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gl_context.h"

#include <Cg/cg.h>
#include <Cg/cgGL.h>

#define SIDE 8

static int failures;

#define EXPECT(cond)                                                     \
  do {                                                                   \
    if (!(cond)) {                                                       \
      fprintf(stderr, "FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond);    \
      ++failures;                                                        \
    }                                                                    \
  } while (0)

static const char *vertexSource =
    "void main(float2 p : POSITION, float4 c : COLOR0, out float4 pos : POSITION, out float4 col : COLOR0,\n"
    "          uniform float4x4 m) {\n"
    "  pos = mul(m, float4(p, 0, 1));\n"
    "  col = c;\n"
    "}\n";
static const char *fragmentSource =
    "float4 main(float4 col : COLOR0, uniform float4 tint[3], uniform float2x2 w, uniform int pick) : COLOR {\n"
    "  float2 gb = mul(w, float2(1, 2));\n"
    "  return float4(col.r * tint[pick].r, gb, tint[pick].a);\n"
    "}\n";
/* Passes each triangle through, its colour halved (gp4gp, NVIDIA's geometry profile). */
static const char *geometrySource =
    "TRIANGLE TRIANGLE_OUT void main(AttribArray<float4> position : POSITION, AttribArray<float4> colour : COLOR0) {\n"
    "  for (int i = 0; i < 3; ++i) emitVertex(position[i] : POSITION, float4(colour[i].rgb * 0.5, colour[i].a) : COLOR0);\n"
    "}\n";
static const char *matricesSource =
    "void main(float4 p : POSITION, out float4 o : POSITION, uniform float2x3 ms[2]) { o = p + float4(ms[1][0], 0); }\n";
static const char *samplersSource =
    "float4 main(float2 uv : TEXCOORD0, uniform sampler2D a, uniform sampler2D b) : COLOR {\n"
    "  return tex2D(a, uv) + tex2D(b, uv);\n"
    "}\n";

/* Every pixel against the quad of red `red` (of 255) inside, the clear colour outside. */
static void checkQuad(const char *what, int red) {
  unsigned char px[SIDE * SIDE * 4];
  int i, j, k, bad = 0;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, SIDE, SIDE, GL_RGBA, GL_UNSIGNED_BYTE, px);
  for (j = 0; j < SIDE; ++j)
    for (i = 0; i < SIDE; ++i) {
      const int inside = i >= 2 && i <= 5 && j >= 2 && j <= 5;
      const int want[4] = {inside ? red : 0, inside ? 128 : 0, inside ? 64 : 32, 255};
      for (k = 0; k < 4; ++k)
        if (abs(px[4 * (j * SIDE + i) + k] - want[k]) > 1 && bad++ < 4)
          fprintf(stderr, "FAIL %s: pixel (%d, %d).%d is %d, want %d\n", what, i, j, k, px[4 * (j * SIDE + i) + k],
                  want[k]);
    }
  if (bad) ++failures;
}

static int cgError(void) { return (int)cgGetError(); }

int main(void) {
  static const float quad[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  static const unsigned char colours[] = {255, 128, 0, 255, 255, 128, 0, 255, 255, 128, 0, 255,
                                          255, 128, 0, 255, 255, 128, 0, 255, 255, 128, 0, 255};
  static const float tints[] = {0.9f, 0, 0, 1, 0.5f, 0, 0, 1, 0.75f, 0, 0, 1};
  static const float w[] = {0.1f, 0.2f, 0.05f, 0.1f}; /* row-major */
  static const float scale2[] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
  float got[16], attrib[4];
  char why[256];
  CGcontext ctx = cgCreateContext();
  CGprogram v, f, s;
  CGprofile vp = cgGetProfile("arbvp1"), fp = cgGetProfile("arbfp1");
  CGparameter position, colour, tint;
  GLuint id;

  /* No context: nothing is supported, nothing loads. */
  EXPECT(!cgGLIsProfileSupported(CG_PROFILE_GLSLV));
  EXPECT(cgGLGetLatestProfile(CG_GL_VERTEX) == CG_PROFILE_UNKNOWN);
  v = cgCreateProgram(ctx, CG_SOURCE, vertexSource, vp, "main", NULL);
  f = cgCreateProgram(ctx, CG_SOURCE, fragmentSource, fp, "main", NULL);
  s = cgCreateProgram(ctx, CG_SOURCE, samplersSource, cgGetProfile("glslf"), "main", NULL);
  if (!v || !f || !s) {
    fprintf(stderr, "FAIL compile: %s\n%s", cgGetLastErrorString(NULL), cgGetLastListing(ctx));
    return 1;
  }
  cgGLLoadProgram(v);
  EXPECT(cgError() == CG_PROGRAM_LOAD_ERROR);
  EXPECT(!cgGLIsProgramLoaded(v));

  if (glTestContext(1, SIDE, SIDE, why, sizeof why)) {
    printf("SKIP %s\n", why);
    return SKIP_CODE;
  }
  EXPECT(cgGLIsProfileSupported(CG_PROFILE_GLSLV) && cgGLIsProfileSupported(vp) && cgGLIsProfileSupported(fp));
  EXPECT(!cgGLIsProfileSupported(CG_PROFILE_SPIRVV) && !cgGLIsProfileSupported(CG_PROFILE_HLSLV));
  EXPECT(cgGLGetLatestProfile(CG_GL_VERTEX) == CG_PROFILE_GLSLV);
  EXPECT(cgGLGetLatestProfile(CG_GL_FRAGMENT) == CG_PROFILE_GLSLF);
  EXPECT(cgGLGetLatestProfile(CG_GL_GEOMETRY) == CG_PROFILE_GLSLG);
  EXPECT(cgGLGetLatestProfile(CG_GL_MATRIX_INVERSE) == CG_PROFILE_UNKNOWN && cgError() == CG_INVALID_ENUMERANT_ERROR);

  /* Binding needs loading. */
  cgGLBindProgram(v);
  EXPECT(cgError() == CG_PROGRAM_BIND_ERROR);
  cgGLLoadProgram(v);
  cgGLLoadProgram(f);
  cgGLLoadProgram(s);
  EXPECT(cgError() == CG_NO_ERROR && cgGLIsProgramLoaded(v) && cgGLIsProgramLoaded(f));

  /* Values set before the bind. */
  tint = cgGetNamedParameter(f, "tint");
  cgGLSetParameterArray4f(tint, 0, 0, tints);
  cgGLSetMatrixParameterfr(cgGetNamedParameter(f, "w"), w);
  cgSetParameter1i(cgGetNamedParameter(f, "pick"), 1);
  cgGLSetStateMatrix(CG_GL_MODELVIEW_MATRIX, scale2);
  cgGLSetStateMatrixParameter(cgGetNamedParameter(v, "m"), CG_GL_MODELVIEW_PROJECTION_MATRIX, CG_GL_MATRIX_INVERSE);
  cgGLGetMatrixParameterfc(cgGetNamedParameter(v, "m"), got);
  EXPECT(fabsf(got[0] - 0.5f) < 1e-6f && fabsf(got[5] - 0.5f) < 1e-6f && fabsf(got[10] - 0.5f) < 1e-6f &&
         got[15] == 1.0f && got[1] == 0.0f && got[12] == 0.0f);
  cgGLSetStateMatrixParameter(cgGetNamedParameter(f, "w"), CG_GL_MODELVIEW_MATRIX, CG_GL_MATRIX_IDENTITY);
  EXPECT(cgError() == CG_NOT_4x4_MATRIX_ERROR);
  cgGLGetParameterArray4f(tint, 1, 2, got);
  EXPECT(got[0] == 0.5f && got[3] == 1.0f && got[4] == 0.75f);
  cgGLSetParameterArray4f(tint, 2, 2, tints);
  EXPECT(cgError() == CG_OUT_OF_ARRAY_BOUNDS_ERROR);

  /* Client memory on a core context: copied, six vertices. */
  position = cgGetNamedParameter(v, "p");
  colour = cgGetNamedParameter(v, "c");
  cgGLSetParameterPointer(position, 2, GL_FLOAT, 0, quad);
  EXPECT(cgError() == CG_INVALID_PARAMETER_ERROR); /* no vertex count yet */
  cgGLSetPointerVertexCount(6);
  cgGLSetParameterPointer(position, 2, GL_FLOAT, 0, quad);
  cgGLSetParameterPointer(colour, 4, GL_UNSIGNED_BYTE, 0, colours);
  cgGLEnableClientState(position);
  cgGLEnableClientState(colour);
  cgGLSetParameterPointer(cgGetNamedParameter(v, "m"), 4, GL_FLOAT, 0, quad);
  EXPECT(cgError() == CG_INVALID_PARAMETER_ERROR); /* a uniform */

  cgGLBindProgram(v);
  cgGLBindProgram(f);
  cgGLEnableProfile(vp);
  cgGLEnableProfile(fp);
  EXPECT(cgError() == CG_NO_ERROR);
  id = cgGLGetProgramID(v);
  EXPECT(id != 0 && glIsProgram(id) && cgGLGetProgramID(f) == id);
  glClearColor(0, 0, 0.125f, 1);
  checkQuad("tint[1]", 128);

  /* Changed while bound: cgGL's setter, then cg.h's. */
  {
    const float quarter[] = {0.25f, 0, 0, 1};
    cgGLSetParameterArray4f(tint, 1, 1, quarter);
    checkQuad("tint[1] = 0.25", 64);
  }
  cgSetParameter1i(cgGetNamedParameter(f, "pick"), 2);
  checkQuad("pick = 2", 191);

  /* Another fragment program links another GL program; back again reuses the first. */
  cgGLBindProgram(s);
  EXPECT(cgGLGetProgramID(s) != id && cgGLGetProgramID(s) != 0);
  cgGLBindProgram(f);
  EXPECT(cgGLGetProgramID(f) == id);
  checkQuad("rebound", 191);

  /* A geometry program between them: another link, the red halved. */
  {
    CGprogram g = cgCreateProgram(ctx, CG_SOURCE, geometrySource, cgGetProfile("gp4gp"), "main", NULL);
    CGprofile gp = cgGetProfile("gp4gp");
    EXPECT(g != NULL && cgGLIsProfileSupported(gp));
    cgGLSetDebugMode(getenv("CGGL_DEBUG") != NULL);
    cgGLLoadProgram(g);
    cgGLBindProgram(g);
    cgGLEnableProfile(gp);
    EXPECT(cgError() == CG_NO_ERROR && cgGLGetProgramID(g) != id);
    checkQuad("geometry program", 96); /* 0.75 * 0.5 of 255 */
    cgGLDisableProfile(gp);
    EXPECT(cgGLGetProgramID(f) == id);
    cgDestroyProgram(g);
  }

  /* A varying's value: its attribute's current value. */
  cgGLDisableClientState(colour);
  cgGLSetParameter3f(colour, 0.5f, 0.25f, 0.125f);
  glGetVertexAttribfv(3, GL_CURRENT_VERTEX_ATTRIB, attrib); /* COLOR0 is attribute 3 */
  EXPECT(attrib[0] == 0.5f && attrib[1] == 0.25f && attrib[2] == 0.125f && attrib[3] == 1.0f);
  checkQuad("constant colour", 96); /* 0.5 * 0.75 of 255 */

  /* Textures: a fragment program's samplers at units 0 and 1, in order. */
  {
    CGparameter a = cgGetNamedParameter(s, "a"), b = cgGetNamedParameter(s, "b");
    GLuint textures[2];
    GLint bound = 0;
    glGenTextures(2, textures);
    EXPECT(cgGLGetTextureEnum(a) == GL_TEXTURE0 && cgGLGetTextureEnum(b) == GL_TEXTURE1);
    cgGLSetTextureParameter(a, textures[0]);
    cgGLSetTextureParameter(b, textures[1]);
    EXPECT(cgGLGetTextureParameter(a) == textures[0] && cgGLGetTextureParameter(b) == textures[1]);
    cgGLEnableTextureParameter(b);
    glActiveTexture(GL_TEXTURE1);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    EXPECT((GLuint)bound == textures[1]);
    cgGLDisableTextureParameter(b);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    EXPECT(bound == 0);
    glActiveTexture(GL_TEXTURE0);
    EXPECT(cgGLGetManageTextureParameters(ctx));
    cgGLSetManageTextureParameters(ctx, CG_FALSE);
    EXPECT(!cgGLGetManageTextureParameters(ctx));
    cgGLGetTextureEnum(position);
    EXPECT(cgError() == CG_INVALID_PARAMETER_ERROR);
    glDeleteTextures(2, textures);
  }

  /* A program's profiles at once. */
  cgGLDisableProgramProfiles(v);
  cgGLDisableProgramProfiles(f);
  EXPECT(cgError() == CG_NO_ERROR);
  EXPECT(cgGLGetProgramID(v) == id); /* the set it was last current in */
  cgGLEnableProgramProfiles(v);
  cgGLEnableProgramProfiles(f);
  checkQuad("profiles enabled again", 96);

  /* The GLSL version calls: NVIDIA's strings; Mesa's GLSL 4.50 reaches 1.20. */
  EXPECT(cgGLGetContextGLSLVersion(ctx) == CG_GL_GLSL_DEFAULT);
  cgGLSetContextGLSLVersion(ctx, CG_GL_GLSL_110);
  EXPECT(cgGLGetContextGLSLVersion(ctx) == CG_GL_GLSL_110);
  EXPECT(strcmp(cgGLGetGLSLVersionString(CG_GL_GLSL_120), "120") == 0 && cgGLGetGLSLVersion("100") == CG_GL_GLSL_100);
  EXPECT(cgGLGetGLSLVersion("330") == CG_GL_GLSL_DEFAULT && cgGLGetGLSLVersionString(CG_GL_GLSL_DEFAULT) == NULL);
  EXPECT(cgGLDetectGLSLVersion() == CG_GL_GLSL_120);
  EXPECT(cgGLGetContextOptimalOptions(ctx, vp)[0] == NULL);

  /* Getters of one element, matrix arrays, a transposed state matrix. */
  cgGLGetParameter4f(cgGetArrayParameter(tint, 2), got);
  EXPECT(got[0] == 0.75f && got[1] == 0.0f && got[3] == 1.0f);
  {
    static const float twoByThree[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}; /* two 2x3, row-major */
    static const float projection[] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1}; /* x + 3 */
    CGprogram mats = cgCreateProgram(ctx, CG_SOURCE, matricesSource, CG_PROFILE_GLSLV, "main", NULL);
    CGparameter ms = cgGetNamedParameter(mats, "ms");
    cgGLSetMatrixParameterArrayfr(ms, 0, 2, twoByThree);
    cgGLGetMatrixParameterArrayfc(ms, 1, 1, got); /* element 1, column-major: 7 10 8 11 9 12 */
    EXPECT(got[0] == 7 && got[1] == 10 && got[2] == 8 && got[3] == 11 && got[4] == 9 && got[5] == 12);
    cgGLSetStateMatrix(CG_GL_PROJECTION_MATRIX, projection);
    cgGLSetStateMatrix(CG_GL_MODELVIEW_MATRIX, scale2);
    cgGLSetStateMatrixParameter(cgGetNamedParameter(v, "m"), CG_GL_PROJECTION_MATRIX, CG_GL_MATRIX_IDENTITY);
    cgGLGetMatrixParameterfr(cgGetNamedParameter(v, "m"), got);
    EXPECT(got[3] == 3 && got[12] == 0);
    cgGLSetStateMatrixParameter(cgGetNamedParameter(v, "m"), CG_GL_PROJECTION_MATRIX, CG_GL_MATRIX_TRANSPOSE);
    cgGLGetMatrixParameterfr(cgGetNamedParameter(v, "m"), got);
    EXPECT(got[3] == 0 && got[12] == 3);
    /* projection * modelview, inverted and transposed: row 3 of the inverse's transpose is (-1.5, 0, 0, 1). */
    cgGLSetStateMatrixParameter(cgGetNamedParameter(v, "m"), CG_GL_MODELVIEW_PROJECTION_MATRIX,
                                CG_GL_MATRIX_INVERSE_TRANSPOSE);
    cgGLGetMatrixParameterfr(cgGetNamedParameter(v, "m"), got);
    EXPECT(fabsf(got[0] - 0.5f) < 1e-6f && fabsf(got[12] + 1.5f) < 1e-6f && got[3] == 0 && got[15] == 1);
    cgGLSetStateMatrixParameter(cgGetNamedParameter(v, "m"), (CGGLenum)99, CG_GL_MATRIX_IDENTITY);
    EXPECT(cgError() == CG_INVALID_ENUMERANT_ERROR);
    cgDestroyProgram(mats);
  }

  /* Unbinding and unloading. */
  cgGLUnbindProgram(fp);
  cgGLUnloadProgram(s);
  EXPECT(!cgGLIsProgramLoaded(s) && cgGLIsProgramLoaded(f));
  cgGLUnbindProgram(CG_PROFILE_SPIRVV);
  EXPECT(cgError() == CG_INVALID_PROFILE_ERROR);
  cgGLDisableProfile(vp);
  cgGLDisableProfile(fp);
  EXPECT(glGetError() == GL_NO_ERROR);
  glTestContextDone();

  /* OpenGL ES is not driven yet: nothing is supported, nothing loads, saying why. */
  if (glTestContextES(SIDE, SIDE, why, sizeof why) == 0) {
    CGerror error;
    EXPECT(!cgGLIsProfileSupported(CG_PROFILE_GLSLV) && cgGLGetLatestProfile(CG_GL_VERTEX) == CG_PROFILE_UNKNOWN);
    cgGLLoadProgram(v);
    EXPECT(strstr(cgGetLastErrorString(&error), "desktop OpenGL 3.3") != NULL && error == CG_PROGRAM_LOAD_ERROR);
    EXPECT(!cgGLIsProgramLoaded(v));
    glTestContextDone();
  } else {
    printf("no OpenGL ES context to check the refusal on: %s\n", why);
  }
  cgDestroyContext(ctx);
  printf("cgGL calls: %s\n", failures ? "FAILED" : "ok");
  return failures ? 1 : 0;
}
