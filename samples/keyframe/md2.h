// A reader for Quake 2 MD2 models: every key frame, not only the first.
//
// assimp 5.2's MD2 importer builds one mesh from a single frame (chosen by
// AI_CONFIG_IMPORT_MD2_KEYFRAME, default 0) and exposes no animation
// meshes, so key-frame blending needs the frames read directly. The format
// (id Software's md2.h, 1997) is small: a header of 17 int32, texture
// coordinates (int16 s, t), triangles (uint16 vertex[3], st[3]) and frames
// (float scale[3], translate[3], char name[16], then per vertex uint8 x, y,
// z and a normal index). Normals here are computed from each frame's
// geometry rather than looked up in Quake's 162-entry normal table.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace keyframe {

struct Md2Frame {
  std::string name;              // "run1", "stand01"
  std::vector<float> positions;  // 3 per model vertex
};

// A model expanded for drawing: one vertex per distinct (position, texture
// coordinate) pair, so positions and normals of a frame are gathered through
// `sourceVertex`.
struct Md2Model {
  int skinWidth = 0, skinHeight = 0;
  std::vector<std::string> skins;  // names stored in the file (often .pcx paths)
  std::vector<Md2Frame> frames;
  uint32_t modelVertices = 0;
  std::vector<uint32_t> sourceVertex;  // draw vertex -> model vertex
  std::vector<float> texCoords;        // 2 per draw vertex, v = 0 at the skin's top row
  std::vector<uint32_t> indices;       // 3 per triangle, into draw vertices
};

// Reads the file; throws std::runtime_error naming the file and the problem.
Md2Model readMd2(const std::string& path);

// A frame's positions and unit normals per draw vertex (3 floats each).
// Normals are area-weighted averages of the faces around each model vertex,
// oriented away from the model's centre.
void frameAttributes(const Md2Model& model, size_t frame, std::vector<float>& positions, std::vector<float>& normals);

// Indices of the frames whose name is `prefix` followed by digits only
// ("run" -> run1..run6), in file order.
std::vector<size_t> sequenceFrames(const Md2Model& model, const std::string& prefix);

// Every sequence name in file order ("stand", "run", "attack", ...).
std::vector<std::string> sequenceNames(const Md2Model& model);

}  // namespace keyframe
