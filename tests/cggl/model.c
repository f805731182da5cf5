/* See model.h. The MD2 layout: a header of 17 little-endian int32 (ident,
 * version, skin width and height, frame size, then the counts of skins,
 * vertices, texture coordinates, triangles, GL commands and frames, then
 * the offsets of skins, texture coordinates, triangles, frames, GL commands
 * and the end); texture coordinates as int16 s, t; triangles as uint16
 * vertex[3], st[3]; frames as float scale[3], translate[3], char name[16],
 * then x, y, z, normal index bytes per vertex. */
#include "model.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned char *readAll(const char *path, long *size) {
  FILE *f = fopen(path, "rb");
  unsigned char *data;
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  *size = ftell(f);
  fseek(f, 0, SEEK_SET);
  data = (unsigned char *)malloc((size_t)*size);
  if (data && fread(data, 1, (size_t)*size, f) != (size_t)*size) {
    free(data);
    data = NULL;
  }
  fclose(f);
  return data;
}

static int i32(const unsigned char *p) { return (int)((unsigned)p[0] | (unsigned)p[1] << 8 | (unsigned)p[2] << 16 | (unsigned)p[3] << 24); }
static int u16(const unsigned char *p) { return p[0] | p[1] << 8; }
static float f32(const unsigned char *p) {
  unsigned u = (unsigned)i32(p);
  float f;
  memcpy(&f, &u, sizeof f);
  return f;
}

/* A frame's positions (3 floats a model vertex) and normals. */
static int framePositions(const unsigned char *md2, long size, const char *name, float *pos, float *nrm) {
  const int vertices = i32(md2 + 24), tris = i32(md2 + 32), frames = i32(md2 + 40);
  const int frameSize = i32(md2 + 16), ofsTris = i32(md2 + 52), ofsFrames = i32(md2 + 56);
  int f, v, t, k;
  double centre[3] = {0, 0, 0}, outward = 0;
  for (f = 0; f < frames; ++f) {
    const unsigned char *fr = md2 + ofsFrames + (long)f * frameSize;
    if (fr + 40 + 4L * vertices > md2 + size) return 1;
    if (strncmp((const char *)fr + 24, name, 16) != 0) continue;
    for (v = 0; v < vertices; ++v)
      for (k = 0; k < 3; ++k) pos[3 * v + k] = fr[40 + 4 * v + k] * f32(fr + 4 * k) + f32(fr + 12 + 4 * k);
    memset(nrm, 0, sizeof(float) * 3 * (size_t)vertices);
    for (t = 0; t < tris; ++t) {
      const unsigned char *tr = md2 + ofsTris + 12L * t;
      const int a = u16(tr), b = u16(tr + 2), c = u16(tr + 4);
      float e1[3], e2[3], n[3];
      for (k = 0; k < 3; ++k) e1[k] = pos[3 * b + k] - pos[3 * a + k], e2[k] = pos[3 * c + k] - pos[3 * a + k];
      n[0] = e1[1] * e2[2] - e1[2] * e2[1];
      n[1] = e1[2] * e2[0] - e1[0] * e2[2];
      n[2] = e1[0] * e2[1] - e1[1] * e2[0];
      for (k = 0; k < 3; ++k) nrm[3 * a + k] += n[k], nrm[3 * b + k] += n[k], nrm[3 * c + k] += n[k];
    }
    for (v = 0; v < vertices; ++v)
      for (k = 0; k < 3; ++k) centre[k] += pos[3 * v + k] / vertices;
    for (v = 0; v < vertices; ++v)
      for (k = 0; k < 3; ++k) outward += nrm[3 * v + k] * (pos[3 * v + k] - centre[k]);
    for (v = 0; v < vertices; ++v) {
      float *n = nrm + 3 * v;
      const float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (k = 0; k < 3; ++k) n[k] = len > 0 ? (outward < 0 ? -n[k] : n[k]) / len : (k == 2 ? 1.0f : 0.0f);
    }
    return 0;
  }
  return 1;
}

static int loadSkin(const char *path, Model *m) {
  long size = 0;
  unsigned char *bmp = readAll(path, &size);
  int x, y, width, height, bits, offset, stride;
  if (!bmp || size < 54 || bmp[0] != 'B' || bmp[1] != 'M') {
    free(bmp);
    return 1;
  }
  offset = i32(bmp + 10);
  width = i32(bmp + 18);
  height = i32(bmp + 22);
  bits = u16(bmp + 28);
  stride = ((width * bits / 8) + 3) & ~3;
  if ((bits != 8 && bits != 24) || width <= 0 || height <= 0 || offset + (long)stride * height > size) {
    free(bmp);
    return 1;
  }
  m->skinWidth = width;
  m->skinHeight = height;
  m->skin = (unsigned char *)malloc((size_t)width * (size_t)height * 4);
  for (y = 0; y < height; ++y) {
    const unsigned char *row = bmp + offset + (long)stride * (height - 1 - y); /* rows are stored bottom up */
    for (x = 0; x < width; ++x) {
      const unsigned char *bgr = bits == 8 ? bmp + 54 + 4 * row[x] : row + 3 * x;
      unsigned char *out = m->skin + 4 * ((size_t)y * (size_t)width + (size_t)x);
      out[0] = bgr[2];
      out[1] = bgr[1];
      out[2] = bgr[0];
      out[3] = 255;
    }
  }
  free(bmp);
  return 0;
}

int loadModel(const char *md2Path, const char *bmpPath, const char *frameA, const char *frameB, Model *m, char *why,
              unsigned n) {
  long size = 0;
  unsigned char *md2 = readAll(md2Path, &size);
  int vertices, tris, ofsSt, ofsTris, t, c, k, v;
  float *posA, *nrmA, *posB, *nrmB, lo[3], hi[3];
  memset(m, 0, sizeof *m);
  if (!md2 || size < 68 || i32(md2) != 0x32504449 /* IDP2 */ || i32(md2 + 4) != 8) {
    snprintf(why, n, "cannot read the MD2 model '%s'", md2Path);
    free(md2);
    return 1;
  }
  vertices = i32(md2 + 24);
  tris = i32(md2 + 32);
  ofsSt = i32(md2 + 48);
  ofsTris = i32(md2 + 52);
  posA = (float *)malloc(sizeof(float) * 3 * (size_t)vertices);
  nrmA = (float *)malloc(sizeof(float) * 3 * (size_t)vertices);
  posB = (float *)malloc(sizeof(float) * 3 * (size_t)vertices);
  nrmB = (float *)malloc(sizeof(float) * 3 * (size_t)vertices);
  if (framePositions(md2, size, frameA, posA, nrmA) || framePositions(md2, size, frameB, posB, nrmB) ||
      ofsTris + 12L * tris > size) {
    snprintf(why, n, "'%s' lacks the frames %s and %s", md2Path, frameA, frameB);
    free(md2), free(posA), free(nrmA), free(posB), free(nrmB);
    return 1;
  }
  m->vertexCount = 3 * tris;
  m->vertices = (float *)malloc(sizeof(float) * MODEL_FLOATS * (size_t)m->vertexCount);
  for (t = 0; t < tris; ++t)
    for (c = 0; c < 3; ++c) {
      const unsigned char *tr = md2 + ofsTris + 12L * t;
      const int vi = u16(tr + 2 * c), st = u16(tr + 6 + 2 * c);
      float *out = m->vertices + MODEL_FLOATS * (3 * t + c);
      for (k = 0; k < 3; ++k) {
        out[k] = posA[3 * vi + k];
        out[3 + k] = nrmA[3 * vi + k];
        out[6 + k] = posB[3 * vi + k];
        out[9 + k] = nrmB[3 * vi + k];
      }
      out[12] = (float)(short)u16(md2 + ofsSt + 4L * st) / (float)i32(md2 + 8);
      out[13] = (float)(short)u16(md2 + ofsSt + 4L * st + 2) / (float)i32(md2 + 12);
    }
  for (k = 0; k < 3; ++k) lo[k] = hi[k] = posA[k];
  for (v = 0; v < vertices; ++v)
    for (k = 0; k < 3; ++k) {
      if (posA[3 * v + k] < lo[k]) lo[k] = posA[3 * v + k];
      if (posA[3 * v + k] > hi[k]) hi[k] = posA[3 * v + k];
    }
  m->radius = 0;
  for (k = 0; k < 3; ++k) {
    m->centre[k] = (lo[k] + hi[k]) / 2;
    m->radius += (hi[k] - lo[k]) * (hi[k] - lo[k]) / 4;
  }
  m->radius = sqrtf(m->radius);
  free(md2), free(posA), free(nrmA), free(posB), free(nrmB);
  if (loadSkin(bmpPath, m)) {
    snprintf(why, n, "cannot read the BMP skin '%s'", bmpPath);
    freeModel(m);
    return 1;
  }
  return 0;
}

void freeModel(Model *m) {
  free(m->vertices);
  free(m->skin);
  memset(m, 0, sizeof *m);
}
