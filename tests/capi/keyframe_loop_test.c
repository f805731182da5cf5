/*
 * The seed's animation loop, in C against the Cg runtime API and cgVK: the
 * key-frame weight rises to 1 in steps; then key frame B becomes A, the
 * weight resets to 0 and the next key frame of the sequence becomes B. Every
 * step's outputs are checked against lerp and the matrix product computed
 * here, and at each hand-over the last pose of one segment must equal the
 * first pose of the next.
 *
 * usage: keyframe_loop_test C6E3v_keyFrame.cg
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <Cg/cg.h>
#include <Cg/cgVK.h>

#include "support/cg_check.h"

#define VERTICES 6
#define FRAMES 4    /* key frames in the looping sequence */
#define SEGMENTS 6  /* hand-overs to run: more than FRAMES, so the sequence wraps */
#define STEPS 4     /* weight steps per segment: 0, 1/4, ..., 1 */

static void check(int ok, const char *what, int segment, int step, int vertex) {
  if (!ok && failures++ < 20)
    fprintf(stderr, "FAIL %s (segment %d, step %d, vertex %d)\n", what, segment, step, vertex);
}

/* Key frame f, vertex v: a pose that differs per frame and per vertex. */
static void pose(int f, int v, float *p) {
  p[0] = (float)(v - 2) * (1.0f + 0.5f * (float)f);
  p[1] = (float)(f * f) - 0.25f * (float)v;
  p[2] = (float)((f + v) % 3) - 1.0f;
}

/* A row-major model-view-projection that is not symmetric. */
static const float mvp[16] = {1.0f, 0.5f, 0.0f, -1.0f, 0.0f, 2.0f, -0.5f, 0.25f,
                              0.75f, 0.0f, 1.0f, 3.0f, 0.0f, -1.0f, 0.5f, 1.0f};

static int near(double got, double want) { return fabs(got - want) <= 1e-5 * (1.0 + fabs(want)); }

int main(int argc, char **argv) {
  float frames[FRAMES][VERTICES * 3], color[VERTICES * 4], uv[VERTICES * 2];
  float clip[VERTICES * 4], texOut[VERTICES * 2], colorOut[VERTICES * 4], previous[VERTICES * 4];
  CGcontext context;
  CGprogram program;
  CGparameter positionA, positionB, blend;
  int f, v, k, segment, step, a = 0, b = 1;

  if (argc != 2) {
    fprintf(stderr, "usage: %s C6E3v_keyFrame.cg\n", argv[0]);
    return 2;
  }
  for (f = 0; f < FRAMES; ++f)
    for (v = 0; v < VERTICES; ++v) pose(f, v, &frames[f][v * 3]);
  for (v = 0; v < VERTICES; ++v) {
    for (k = 0; k < 4; ++k) color[v * 4 + k] = 0.125f * (float)(v + k);
    uv[v * 2] = (float)v;
    uv[v * 2 + 1] = -(float)v;
  }

  context = cgCreateContext();
  cgVKSetValidation(context, CG_TRUE);
  program = cgCreateProgramFromFile(context, CG_SOURCE, argv[1], cgGetProfile("spirvv"), "C6E3v_keyFrame", NULL);
  if (!program) {
    const char *listing = cgGetLastListing(context);
    fprintf(stderr, "FAIL compile: %s\n%s", cgGetLastErrorString(NULL), listing ? listing : "");
    return 1;
  }
  positionA = cgGetNamedParameter(program, "positionA");
  positionB = cgGetNamedParameter(program, "positionB");
  blend = cgGetNamedParameter(program, "keyFrameBlend");
  cgVKSetParameterPointer(cgGetNamedParameter(program, "color"), 4, 0, color);
  cgVKSetParameterPointer(cgGetNamedParameter(program, "texCoord"), 2, 0, uv);
  cgSetMatrixParameterfr(cgGetNamedParameter(program, "modelViewProj"), mvp);
  checkError("setup");
  printf("device: %s\n", cgVKGetDeviceString(context));

  for (segment = 0; segment < SEGMENTS; ++segment) {
    cgVKSetParameterPointer(positionA, 3, 0, frames[a]);
    cgVKSetParameterPointer(positionB, 3, 0, frames[b]);
    for (step = 0; step <= STEPS; ++step) {
      float w = (float)step / STEPS;
      cgSetParameter1f(blend, w);
      cgVKRunVertexProgram(program, VERTICES);
      cgVKGetParameterOutput(cgGetNamedParameter(program, "oPosition"), 4, 0, clip);
      cgVKGetParameterOutput(cgGetNamedParameter(program, "oTexCoord"), 2, 0, texOut);
      cgVKGetParameterOutput(cgGetNamedParameter(program, "oColor"), 4, 0, colorOut);
      checkError("a run");
      for (v = 0; v < VERTICES; ++v) {
        float p[3];
        for (k = 0; k < 3; ++k) p[k] = frames[a][v * 3 + k] + w * (frames[b][v * 3 + k] - frames[a][v * 3 + k]);
        for (k = 0; k < 4; ++k) {
          double want = (double)mvp[k * 4] * p[0] + (double)mvp[k * 4 + 1] * p[1] + (double)mvp[k * 4 + 2] * p[2] +
                        mvp[k * 4 + 3];
          check(near(clip[v * 4 + k], want), "oPosition = mul(modelViewProj, lerp(A, B, w))", segment, step, v);
          check(colorOut[v * 4 + k] == color[v * 4 + k], "oColor passes through", segment, step, v);
        }
        check(texOut[v * 2] == uv[v * 2] && texOut[v * 2 + 1] == uv[v * 2 + 1], "oTexCoord passes through",
              segment, step, v);
        /* The first pose of a segment is the last pose of the one before. */
        if (segment > 0 && step == 0)
          for (k = 0; k < 4; ++k)
            check(near(clip[v * 4 + k], previous[v * 4 + k]), "continuity at the hand-over", segment, step, v);
      }
      if (step == STEPS)
        for (k = 0; k < VERTICES * 4; ++k) previous[k] = clip[k];
    }
    /* The weight reached 1: B becomes A, and the sequence's next frame is B. */
    a = b;
    b = (b + 1) % FRAMES;
  }
  cgDestroyContext(context);
  checkError("teardown");
  printf("%d segments of %d steps: %s\n", SEGMENTS, STEPS + 1, failures ? "FAILED" : "ok");
  return failures ? 1 : 0;
}
