/*
 * Drawing through cgVK in C: a quad whose colour is a linear function of
 * position, drawn as two triangles into an 8 x 8 framebuffer, with every
 * pixel checked against the value worked out by hand at its centre.
 *
 * The quad spans x from -0.5 to 0.5 and y from 0 to 0.75 in clip space. On
 * 8 pixels a side, pixel boundaries lie at multiples of 0.25, so it covers
 * the columns 2..5 and, with y = +1 at the top row, the rows 1..3. Its
 * colour is ((x + 1) / 2, (y + 1) / 2, blue, 1) with `blue` a uniform of the
 * fragment program; at the centre of column i and row j that is
 * ((2i + 1) / 16, 1 - (2j + 1) / 16). Every other pixel keeps the clear colour.
 */
#include <math.h>
#include <stdio.h>

#include <Cg/cg.h>
#include <Cg/cgVK.h>

#include "support/cg_check.h"

#define SIDE 8

static const char *vertexSource =
    "void main(float2 p : POSITION, out float4 pos : POSITION, out float4 col : COLOR) {\n"
    "  pos = float4(p, 0, 1);\n"
    "  col = float4((p + 1) / 2, 0, 1);\n"
    "}\n";
static const char *fragmentSource =
    "float4 main(float4 col : COLOR, uniform float blue) : COLOR { return float4(col.rg, blue, 1); }\n";

static void expected(int i, int j, float *want) {
  const int inside = i >= 2 && i <= 5 && j >= 1 && j <= 3;
  want[0] = inside ? (float)(2 * i + 1) / 16.0f : 0.125f;
  want[1] = inside ? 1.0f - (float)(2 * j + 1) / 16.0f : 0.0f;
  want[2] = inside ? 0.25f : 0.0f;
  want[3] = 1.0f;
}

int main(void) {
  /* Two triangles, counter-clockwise, sharing the diagonal. */
  static const float quad[] = {-0.5f, 0.0f, 0.5f, 0.0f, 0.5f, 0.75f, -0.5f, 0.0f, 0.5f, 0.75f, -0.5f, 0.75f};
  static float pixels[SIDE * SIDE * 4];
  static unsigned char bytes[SIDE * SIDE * 4];
  CGcontext context = cgCreateContext();
  CGprogram vertex, fragment;
  int i, j, k;

  cgVKSetValidation(context, CG_TRUE);
  vertex = cgCreateProgram(context, CG_SOURCE, vertexSource, cgGetProfile("spirvv"), "main", NULL);
  fragment = cgCreateProgram(context, CG_SOURCE, fragmentSource, cgGetProfile("spirvf"), "main", NULL);
  if (!vertex || !fragment) {
    fprintf(stderr, "FAIL compile: %s\n%s", cgGetLastErrorString(NULL), cgGetLastListing(context));
    return 1;
  }
  cgVKSetParameterPointer(cgGetNamedParameter(vertex, "p"), 2, 0, quad);
  cgSetParameter1f(cgGetNamedParameter(fragment, "blue"), 0.25f);
  cgVKSetFramebufferSize(context, SIDE, SIDE);
  cgVKSetFramebufferFormat(context, CG_VK_RGBA32F);
  cgVKSetClearColor(context, 0.125f, 0.0f, 0.0f, 1.0f);
  cgVKDrawPrograms(vertex, fragment, 6, CG_TRIANGLE);
  cgVKReadPixels(context, pixels);
  checkError("the float draw");
  for (j = 0; j < SIDE; ++j)
    for (i = 0; i < SIDE; ++i) {
      float want[4];
      expected(i, j, want);
      for (k = 0; k < 4; ++k)
        if (fabs(pixels[(j * SIDE + i) * 4 + k] - want[k]) > 1e-5 && failures++ < 10)
          fprintf(stderr, "FAIL float pixel (%d, %d).%d: %g, want %g\n", i, j, k, pixels[(j * SIDE + i) * 4 + k],
                  want[k]);
    }

  /* The same into an 8-bit target: each value rounds to the nearest n/255. */
  cgVKSetFramebufferFormat(context, CG_VK_RGBA8);
  cgVKDrawPrograms(vertex, fragment, 6, CG_TRIANGLE);
  cgVKReadPixelsub(context, bytes);
  checkError("the 8-bit draw");
  for (j = 0; j < SIDE; ++j)
    for (i = 0; i < SIDE; ++i) {
      float want[4];
      expected(i, j, want);
      for (k = 0; k < 4; ++k) {
        const int got = bytes[(j * SIDE + i) * 4 + k], near = (int)floor(want[k] * 255.0f + 0.5f);
        if (got < near - 1 || got > near + 1) {
          if (failures++ < 10) fprintf(stderr, "FAIL byte pixel (%d, %d).%d: %d, want %d\n", i, j, k, got, near);
        }
      }
    }
  cgDestroyContext(context);
  printf("%d x %d quad: %s\n", SIDE, SIDE, failures ? "FAILED" : "ok");
  return failures ? 1 : 0;
}
