/*
 * The seed's lit, textured key-frame model drawn through cgGL, as an
 * OpenGL application written against NVIDIA's cgGL API draws it, in a
 * headless EGL context, and compared pixel by pixel with cgVK's picture of
 * the same draw (the same programs, data, matrices and light, through
 * cgVKDrawPrograms on Vulkan).
 *
 * Two GL draws: a core context fed from a vertex buffer object (pointers
 * as offsets), the matrix set with cgGLSetMatrixParameterfr; and a
 * compatibility context fed from client memory, the matrix read from the
 * context's own modelview and projection stacks with
 * cgGLSetStateMatrixParameter. Each must match cgVK's picture within
 * TOLERANCE in every channel of every pixel but at most MAX_OFF of them.
 *
 * Usage: cgvk_cggl_keyframe SAMPLES_DIR MODEL.md2 SKIN.bmp [OUT.ppm]
 * (OUT.ppm: the core context's picture, to look at).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gl_context.h"
#include "model.h"

#include <Cg/cg.h>
#include <Cg/cgGL.h>
#include <Cg/cgVK.h>

#define SIZE 160
#define TOLERANCE 3   /* of 255, in one channel */
#define MAX_OFF 16    /* pixels beyond TOLERANCE: where triangle edges round apart */
#define KEY_BLEND 0.375f

static char vertexPath[1024], fragmentPath[1024];
static Model model;
static float mvp[16]; /* row-major, as Cg's mul(modelViewProj, p) reads it */
static float eye[3];

/* The model turned Z-up to Y-up, moved to the origin, seen from 2.5 radii
 * through a 40-degree perspective (depth range inside Vulkan's and GL's). */
static void makeMatrices(void) {
  const float r = model.radius, *c = model.centre, d = 2.5f * r;
  const float n = 0.5f * r, f = 6.0f * r, t = 1.0f / tanf(20.0f * 3.14159265f / 180.0f);
  /* view * model: x' = x - cx, y' = z - cz, z' = -(y - cy) - d */
  float vm[16] = {1, 0, 0, -c[0], 0, 0, 1, -c[2], 0, -1, 0, c[1] - d, 0, 0, 0, 1};
  float p[16] = {t, 0, 0, 0, 0, t, 0, 0, 0, 0, -(f + n) / (f - n), -2 * f * n / (f - n), 0, 0, -1, 0};
  int i, j, k;
  for (i = 0; i < 4; ++i)
    for (j = 0; j < 4; ++j) {
      float s = 0;
      for (k = 0; k < 4; ++k) s += p[4 * i + k] * vm[4 * k + j];
      mvp[4 * i + j] = s;
    }
  /* The eye in object space: view space's origin. */
  eye[0] = c[0];
  eye[1] = c[1] - d;
  eye[2] = c[2];
}

static int check(const char *what) {
  CGerror e = cgGetError();
  if (e == CG_NO_ERROR) return 0;
  fprintf(stderr, "FAIL %s: %s: %s\n", what, cgGetErrorString(e), cgGetLastErrorString(NULL));
  return 1;
}

static void setUniforms(CGprogram v) {
  cgGLSetParameter1f(cgGetNamedParameter(v, "keyFrameBlend"), KEY_BLEND);
  cgGLSetParameter3f(cgGetNamedParameter(v, "light.eyePosition"), eye[0], eye[1], eye[2]);
  cgGLSetParameter3f(cgGetNamedParameter(v, "light.lightPosition"), eye[0] + model.radius, eye[1],
                     eye[2] + 2 * model.radius);
  cgGLSetParameter4f(cgGetNamedParameter(v, "light.lightColor"), 0.55f, 0.5f, 0.45f, 1.0f);
  cgGLSetParameter1f(cgGetNamedParameter(v, "light.specularExponent"), 12.0f);
  cgGLSetParameter1f(cgGetNamedParameter(v, "light.ambient"), 0.15f);
}

static const char *kInputs[] = {"positionA", "normalA", "positionB", "normalB", "texCoord"};
static const int kSizes[] = {3, 3, 3, 3, 2};
static const int kOffsets[] = {0, 3, 6, 9, 12};

/* Draws through cgGL into the current context; the picture bottom row first. */
static int drawGL(int core, unsigned char *pixels) {
  CGcontext ctx = cgCreateContext();
  CGprofile vp = cgGLGetLatestProfile(CG_GL_VERTEX), fp = cgGLGetLatestProfile(CG_GL_FRAGMENT);
  CGprogram v, f;
  GLuint texture, buffer = 0, vertexArray = 0;
  int i, failed = 0;
  if (!cgGLIsProfileSupported(vp) || !cgGLIsProfileSupported(fp)) {
    fprintf(stderr, "FAIL the context supports no GLSL profiles\n");
    return 1;
  }
  cgGLSetOptimalOptions(vp);
  cgGLSetOptimalOptions(fp);
  v = cgCreateProgramFromFile(ctx, CG_SOURCE, vertexPath, vp, "C6E4v_litKeyFrame", NULL);
  f = cgCreateProgramFromFile(ctx, CG_SOURCE, fragmentPath, fp, "texturedLit", NULL);
  if (!v || !f) {
    fprintf(stderr, "FAIL compile: %s\n%s", cgGetLastErrorString(NULL), cgGetLastListing(ctx));
    return 1;
  }
  cgGLLoadProgram(v);
  cgGLLoadProgram(f);
  if (check("cgGLLoadProgram") || !cgGLIsProgramLoaded(v) || !cgGLIsProgramLoaded(f)) return 1;

  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, model.skinWidth, model.skinHeight, 0, GL_RGBA, GL_UNSIGNED_BYTE, model.skin);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  cgGLSetTextureParameter(cgGetNamedParameter(f, "skin"), texture);
  cgGLEnableTextureParameter(cgGetNamedParameter(f, "skin"));

  cgGLBindProgram(v);
  cgGLEnableProfile(vp);
  cgGLBindProgram(f);
  cgGLEnableProfile(fp);
  setUniforms(v);
  if (core) {
    cgGLSetMatrixParameterfr(cgGetNamedParameter(v, "modelViewProj"), mvp);
    glGenVertexArrays(1, &vertexArray);
    glBindVertexArray(vertexArray);
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(float) * MODEL_FLOATS * (size_t)model.vertexCount), model.vertices,
                 GL_STATIC_DRAW);
  } else {
    /* The same matrix from the context's stacks: GL's matrices are column-major. */
    float projection[16] = {0}, modelview[16];
    const float r = model.radius, d = 2.5f * r, n = 0.5f * r, fa = 6.0f * r;
    const float t = 1.0f / tanf(20.0f * 3.14159265f / 180.0f);
    const float vm[16] = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, -model.centre[0], -model.centre[2], model.centre[1] - d, 1};
    memcpy(modelview, vm, sizeof vm);
    projection[0] = t;
    projection[5] = t;
    projection[10] = -(fa + n) / (fa - n);
    projection[11] = -1;
    projection[14] = -2 * fa * n / (fa - n);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(modelview);
    cgGLSetStateMatrixParameter(cgGetNamedParameter(v, "modelViewProj"), CG_GL_MODELVIEW_PROJECTION_MATRIX,
                                CG_GL_MATRIX_IDENTITY);
  }
  for (i = 0; i < 5; ++i) {
    CGparameter p = cgGetNamedParameter(v, kInputs[i]);
    const void *at = core ? (const void *)(sizeof(float) * (size_t)kOffsets[i]) : (const void *)(model.vertices + kOffsets[i]);
    cgGLSetParameterPointer(p, kSizes[i], GL_FLOAT, (GLsizei)(sizeof(float) * MODEL_FLOATS), at);
    cgGLEnableClientState(p);
  }
  if (check("binding and setting")) return 1;

  glClearColor(0.1f, 0.12f, 0.16f, 1.0f);
  glClearDepth(1.0);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLES, 0, model.vertexCount);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  if (glGetError() != GL_NO_ERROR) {
    fprintf(stderr, "FAIL a GL error in the %s draw\n", core ? "core" : "compatibility");
    failed = 1;
  }

  for (i = 0; i < 5; ++i) cgGLDisableClientState(cgGetNamedParameter(v, kInputs[i]));
  cgGLDisableTextureParameter(cgGetNamedParameter(f, "skin"));
  cgGLUnbindProgram(vp);
  cgGLUnbindProgram(fp);
  cgGLDisableProfile(vp);
  cgGLDisableProfile(fp);
  failed |= check("unbinding");
  cgDestroyContext(ctx);
  glDeleteTextures(1, &texture);
  if (buffer) glDeleteBuffers(1, &buffer);
  if (vertexArray) glDeleteVertexArrays(1, &vertexArray);
  return failed;
}

/* The same draw through cgVK; the picture top row first. */
static int drawVK(unsigned char *pixels) {
  CGcontext ctx = cgCreateContext();
  CGprogram v = cgCreateProgramFromFile(ctx, CG_SOURCE, vertexPath, cgGetProfile("spirvv"), "C6E4v_litKeyFrame", NULL);
  CGprogram f = cgCreateProgramFromFile(ctx, CG_SOURCE, fragmentPath, cgGetProfile("spirvf"), "texturedLit", NULL);
  int i, failed;
  if (!v || !f) {
    fprintf(stderr, "FAIL compile for cgVK: %s\n%s", cgGetLastErrorString(NULL), cgGetLastListing(ctx));
    return 1;
  }
  setUniforms(v);
  cgSetMatrixParameterfr(cgGetNamedParameter(v, "modelViewProj"), mvp);
  for (i = 0; i < 5; ++i)
    cgVKSetParameterPointer(cgGetNamedParameter(v, kInputs[i]), kSizes[i], (int)(sizeof(float) * MODEL_FLOATS),
                            model.vertices + kOffsets[i]);
  cgVKSetTextureParameterub(cgGetNamedParameter(f, "skin"), model.skinWidth, model.skinHeight, model.skin);
  cgVKSetFramebufferSize(ctx, SIZE, SIZE);
  cgVKSetFramebufferFormat(ctx, CG_VK_RGBA8);
  cgVKSetClearColor(ctx, 0.1f, 0.12f, 0.16f, 1.0f);
  cgVKDrawPrograms(v, f, model.vertexCount, CG_TRIANGLE);
  cgVKReadPixelsub(ctx, pixels);
  failed = check("the cgVK draw");
  cgDestroyContext(ctx);
  return failed;
}

/* GL's rows run bottom up, cgVK's top down. */
static int compare(const char *what, const unsigned char *gl, const unsigned char *vk) {
  int x, y, k, maxDiff = 0, off = 0, covered = 0;
  for (y = 0; y < SIZE; ++y)
    for (x = 0; x < SIZE; ++x) {
      const unsigned char *a = gl + 4 * ((SIZE - 1 - y) * SIZE + x), *b = vk + 4 * (y * SIZE + x);
      int worst = 0;
      for (k = 0; k < 4; ++k) {
        const int d = abs((int)a[k] - (int)b[k]);
        if (d > worst) worst = d;
      }
      if (worst > maxDiff) maxDiff = worst;
      if (worst > TOLERANCE) ++off;
      if (b[0] != 26 || b[1] != 31 || b[2] != 41) ++covered; /* not the clear colour */
    }
  printf("%s: max difference %d of 255, %d of %d pixels beyond %d, model covers %d pixels\n", what, maxDiff, off,
         SIZE * SIZE, TOLERANCE, covered);
  if (covered < SIZE * SIZE / 8) {
    fprintf(stderr, "FAIL %s: the model covers too little of the picture to compare\n", what);
    return 1;
  }
  if (off > MAX_OFF) {
    fprintf(stderr, "FAIL %s: %d pixels differ from cgVK's by more than %d\n", what, off, TOLERANCE);
    return 1;
  }
  return 0;
}

/* A GL picture (bottom row first) as a binary PPM, top row first. */
static void writePpm(const char *path, const unsigned char *gl) {
  FILE *f = fopen(path, "wb");
  int x, y;
  if (!f) return;
  fprintf(f, "P6\n%d %d\n255\n", SIZE, SIZE);
  for (y = SIZE - 1; y >= 0; --y)
    for (x = 0; x < SIZE; ++x) fwrite(gl + 4 * (y * SIZE + x), 1, 3, f);
  fclose(f);
}

int main(int argc, char **argv) {
  static unsigned char vk[SIZE * SIZE * 4], gl[SIZE * SIZE * 4];
  char why[256];
  int failures = 0, core;
  if (argc != 4 && argc != 5) {
    fprintf(stderr, "usage: %s SAMPLES_DIR MODEL.md2 SKIN.bmp [OUT.ppm]\n", argv[0]);
    return 2;
  }
  snprintf(vertexPath, sizeof vertexPath, "%s/C6E4v_litKeyFrame.cg", argv[1]);
  snprintf(fragmentPath, sizeof fragmentPath, "%s/textured.cg", argv[1]);
  if (loadModel(argv[2], argv[3], "run1", "run2", &model, why, sizeof why)) {
    fprintf(stderr, "FAIL %s\n", why);
    return 1;
  }
  makeMatrices();
  if (drawVK(vk)) return 1;
  for (core = 1; core >= 0; --core) {
    const char *what = core ? "core context, buffer object" : "compatibility context, client memory, state matrices";
    if (glTestContext(core, SIZE, SIZE, why, sizeof why)) {
      printf("SKIP %s: %s\n", what, why);
      return SKIP_CODE;
    }
    printf("%s: %s, OpenGL %s\n", what, (const char *)glGetString(GL_RENDERER), (const char *)glGetString(GL_VERSION));
    if (drawGL(core, gl)) ++failures;
    else failures += compare(what, gl, vk);
    if (core && argc == 5) writePpm(argv[4], gl);
    glTestContextDone();
  }
  printf("%d triangles of %s: %s\n", model.vertexCount / 3, argv[2], failures ? "FAILED" : "ok");
  freeModel(&model);
  return failures ? 1 : 0;
}
