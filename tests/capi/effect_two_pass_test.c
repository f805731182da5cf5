/*
 * A two-pass CgFX technique drawn through NVIDIA's effect API plus cgVK, in
 * C: pass `opaque` fills the 4 x 2 framebuffer with colour A, pass `over`
 * draws colour B over its left half with BlendFunc = (SrcAlpha,
 * OneMinusSrcAlpha). With auto-clear off the second pass blends over the
 * first, so by OpenGL's blend equation (OpenGL 4.6, 17.3.6.1) the left half
 * holds B * B.a + A * (1 - B.a) in every channel and the right half A.
 *
 * A = (0.2, 0.4, 0.6, 1) and B = (1, 0, 0, 0.25): the left half is
 * (1 * 0.25 + 0.2 * 0.75, 0 + 0.4 * 0.75, 0 + 0.6 * 0.75, 0.25 * 0.25 + 0.75)
 * = (0.4, 0.3, 0.45, 0.8125).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <Cg/cg.h>
#include <Cg/cgVK.h>

#include "support/cg_check.h"

#define W 4
#define H 2

static const char *effectSource =
    "float4 colorA = {0.2, 0.4, 0.6, 1.0};\n"
    "float4 colorB = {1.0, 0.0, 0.0, 0.25};\n"
    "void vmain(float4 p : POSITION, out float4 pos : POSITION) { pos = p; }\n"
    "float4 fmain(uniform float4 c) : COLOR { return c; }\n"
    "technique TwoPass {\n"
    "  pass opaque {\n"
    "    VertexProgram = compile vp40 vmain();\n"
    "    FragmentProgram = compile fp40 fmain(colorA);\n"
    "    DepthTestEnable = false;\n"
    "  }\n"
    "  pass over {\n"
    "    VertexProgram = compile vp40 vmain();\n"
    "    FragmentProgram = compile fp40 fmain(colorB);\n"
    "    BlendEnable = true;\n"
    "    BlendFunc = int2(SrcAlpha, OneMinusSrcAlpha);\n"
    "  }\n"
    "}\n";

/* Two triangles over clip x0..x1, y -1..1. */
static void rect(float x0, float x1, float *out) {
  const float v[24] = {x0, -1, 0, 1, x1, -1, 0, 1, x1, 1, 0, 1, x0, -1, 0, 1, x1, 1, 0, 1, x0, 1, 0, 1};
  memcpy(out, v, sizeof v);
}

int main(void) {
  static const float a[4] = {0.2f, 0.4f, 0.6f, 1.0f}, b[4] = {1.0f, 0.0f, 0.0f, 0.25f};
  static float full[24], left[24], pixels[W * H * 4];
  CGcontext context = cgCreateContext();
  CGeffect effect;
  CGtechnique technique;
  CGpass pass;
  int i, j, k, passes = 0;

  cgVKSetValidation(context, CG_TRUE);
  effect = cgCreateEffect(context, effectSource, NULL);
  if (!effect) {
    fprintf(stderr, "FAIL effect: %s\n%s", cgGetLastErrorString(NULL), cgGetLastListing(context));
    return 1;
  }
  technique = cgGetFirstTechnique(effect);
  if (!cgValidateTechnique(technique)) {
    fprintf(stderr, "FAIL validate: %s\n", cgGetLastListing(context));
    return 1;
  }
  rect(-1, 1, full);
  rect(-1, 0, left);
  cgVKSetFramebufferSize(context, W, H);
  cgVKSetFramebufferFormat(context, CG_VK_RGBA32F);
  cgVKSetAutoClear(context, CG_FALSE);
  cgVKClear(context);
  checkError("the set-up");
  for (pass = cgGetFirstPass(technique); pass; pass = cgGetNextPass(pass), ++passes) {
    CGprogram vertex = cgGetPassProgram(pass, CG_VERTEX_DOMAIN);
    cgVKSetParameterPointer(cgGetNamedParameter(vertex, "p"), 4, 0, passes == 0 ? full : left);
    cgSetPassState(pass);
    cgVKDrawPass(pass, 6, CG_TRIANGLE);
    cgResetPassState(pass);
    checkError(cgGetPassName(pass));
  }
  cgVKReadPixels(context, pixels);
  checkError("reading the picture");
  for (j = 0; j < H; ++j)
    for (i = 0; i < W; ++i)
      for (k = 0; k < 4; ++k) {
        const float want = i < W / 2 ? b[k] * b[3] + a[k] * (1.0f - b[3]) : a[k];
        const float got = pixels[(j * W + i) * 4 + k];
        if (fabs(got - want) > 1e-6 && failures++ < 10)
          fprintf(stderr, "FAIL pixel (%d, %d).%d: %g, want %g\n", i, j, k, got, want);
      }
  if (passes != 2 && failures++ < 10) fprintf(stderr, "FAIL %d passes, want 2\n", passes);
  cgDestroyEffect(effect);
  cgDestroyContext(context);
  printf("two-pass blend: %s\n", failures ? "FAILED" : "ok");
  return failures ? 1 : 0;
}
