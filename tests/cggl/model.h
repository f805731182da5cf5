/*
 * The key-frame model for the cgGL tests, in C: a Quake 2 MD2 file's two
 * key frames and an 8-bit BMP skin, expanded to one vertex per triangle
 * corner with interleaved attributes, as C6E4v_litKeyFrame reads them.
 * Normals are the area-weighted averages of the faces around each model
 * vertex, turned away from the model's centre (as samples/keyframe does).
 */
#ifndef CGVK_TESTS_CGGL_MODEL_H
#define CGVK_TESTS_CGGL_MODEL_H

/* Floats a vertex: positionA (3), normalA (3), positionB (3), normalB (3), texCoord (2). */
#define MODEL_FLOATS 14

typedef struct {
  float *vertices;   /* MODEL_FLOATS a vertex */
  int vertexCount;   /* 3 a triangle */
  float centre[3], radius;  /* of key frame A */
  unsigned char *skin;      /* RGBA, top row first */
  int skinWidth, skinHeight;
} Model;

/* Reads frames `frameA` and `frameB` ("run1", "run2") and the skin; 0 on
 * success, else nonzero with the reason in `why`. */
int loadModel(const char *md2, const char *bmp, const char *frameA, const char *frameB, Model *model, char *why,
              unsigned whySize);
void freeModel(Model *model);

#endif
