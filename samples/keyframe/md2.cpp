// MD2 reading; see md2.h.
#include "md2.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>

namespace keyframe {
namespace {

// Header fields, in file order (md2.h's dmdl_t).
enum Field {
  kIdent, kVersion, kSkinWidth, kSkinHeight, kFrameSize, kNumSkins, kNumVertices, kNumSt, kNumTris, kNumGlCmds,
  kNumFrames, kOfsSkins, kOfsSt, kOfsTris, kOfsFrames, kOfsGlCmds, kOfsEnd, kHeaderInts
};
constexpr int32_t kMagic = 'I' | ('D' << 8) | ('P' << 16) | ('2' << 24);
constexpr int32_t kVersion8 = 8;
// Quake 2's own limits (MAX_VERTS, MAX_TRIANGLES, MAX_FRAMES in qfiles.h).
constexpr int32_t kMaxVerts = 2048, kMaxTris = 4096, kMaxFrames = 512;

template <typename T>
T read(const std::vector<char>& bytes, size_t offset, const std::string& path) {
  if (offset + sizeof(T) > bytes.size()) throw std::runtime_error(path + ": truncated MD2 file");
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));  // MD2 is little-endian, as is every host we run on
  return v;
}

std::string trailingDigitsRemoved(const std::string& name) {
  size_t end = name.size();
  while (end > 0 && std::isdigit(static_cast<unsigned char>(name[end - 1]))) --end;
  return name.substr(0, end);
}

}  // namespace

Md2Model readMd2(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot open '" + path + "'");
  std::vector<char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  int32_t h[kHeaderInts];
  for (int i = 0; i < kHeaderInts; ++i) h[i] = read<int32_t>(bytes, size_t(i) * 4, path);
  if (h[kIdent] != kMagic || h[kVersion] != kVersion8) throw std::runtime_error(path + ": not an MD2 (IDP2 version 8) file");
  if (h[kNumVertices] <= 0 || h[kNumVertices] > kMaxVerts || h[kNumTris] <= 0 || h[kNumTris] > kMaxTris ||
      h[kNumFrames] <= 0 || h[kNumFrames] > kMaxFrames || h[kNumSt] <= 0 || h[kFrameSize] < 40 + 4 * h[kNumVertices])
    throw std::runtime_error(path + ": MD2 header counts out of range");

  Md2Model m;
  m.skinWidth = h[kSkinWidth];
  m.skinHeight = h[kSkinHeight];
  if (m.skinWidth <= 0 || m.skinHeight <= 0) throw std::runtime_error(path + ": bad skin size");
  m.modelVertices = uint32_t(h[kNumVertices]);
  for (int i = 0; i < h[kNumSkins]; ++i) {
    size_t at = size_t(h[kOfsSkins]) + size_t(i) * 64;
    if (at + 64 > bytes.size()) throw std::runtime_error(path + ": truncated skin names");
    m.skins.emplace_back(bytes.data() + at, strnlen(bytes.data() + at, 64));
  }
  for (int i = 0; i < h[kNumFrames]; ++i) {
    size_t at = size_t(h[kOfsFrames]) + size_t(i) * size_t(h[kFrameSize]);
    float scale[3], translate[3];
    for (int k = 0; k < 3; ++k) {
      scale[k] = read<float>(bytes, at + 4 * size_t(k), path);
      translate[k] = read<float>(bytes, at + 12 + 4 * size_t(k), path);
    }
    Md2Frame frame;
    if (at + 40 > bytes.size()) throw std::runtime_error(path + ": truncated frame");
    frame.name.assign(bytes.data() + at + 24, strnlen(bytes.data() + at + 24, 16));
    for (uint32_t v = 0; v < m.modelVertices; ++v)
      for (int k = 0; k < 3; ++k)
        frame.positions.push_back(read<uint8_t>(bytes, at + 40 + 4 * size_t(v) + size_t(k), path) * scale[k] +
                                  translate[k]);
    m.frames.push_back(std::move(frame));
  }
  // One draw vertex per distinct (vertex, st) pair of the triangles' corners.
  std::map<std::pair<uint16_t, uint16_t>, uint32_t> drawVertex;
  for (int t = 0; t < h[kNumTris]; ++t) {
    size_t at = size_t(h[kOfsTris]) + size_t(t) * 12;
    for (int c = 0; c < 3; ++c) {
      uint16_t v = read<uint16_t>(bytes, at + 2 * size_t(c), path);
      uint16_t st = read<uint16_t>(bytes, at + 6 + 2 * size_t(c), path);
      if (v >= m.modelVertices || st >= h[kNumSt]) throw std::runtime_error(path + ": triangle index out of range");
      auto [it, fresh] = drawVertex.emplace(std::make_pair(v, st), uint32_t(m.sourceVertex.size()));
      if (fresh) {
        m.sourceVertex.push_back(v);
        size_t sat = size_t(h[kOfsSt]) + size_t(st) * 4;
        m.texCoords.push_back((read<int16_t>(bytes, sat, path) + 0.5f) / float(m.skinWidth));
        m.texCoords.push_back((read<int16_t>(bytes, sat + 2, path) + 0.5f) / float(m.skinHeight));
      }
      m.indices.push_back(it->second);
    }
  }
  return m;
}

void frameAttributes(const Md2Model& m, size_t frame, std::vector<float>& positions, std::vector<float>& normals) {
  const std::vector<float>& p = m.frames.at(frame).positions;
  std::vector<double> n(p.size(), 0.0);
  double centre[3] = {0, 0, 0};
  for (size_t i = 0; i < p.size(); ++i) centre[i % 3] += p[i] / m.modelVertices;
  double outward = 0;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    uint32_t a = m.sourceVertex[m.indices[t]], b = m.sourceVertex[m.indices[t + 1]], c = m.sourceVertex[m.indices[t + 2]];
    double e1[3], e2[3];
    for (int k = 0; k < 3; ++k) {
      e1[k] = p[3 * b + k] - p[3 * a + k];
      e2[k] = p[3 * c + k] - p[3 * a + k];
    }
    // The cross product's length is twice the area: the weighting.
    double f[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    for (uint32_t v : {a, b, c})
      for (int k = 0; k < 3; ++k) n[3 * v + k] += f[k];
    for (int k = 0; k < 3; ++k) outward += f[k] * (p[3 * a + k] - centre[k]);
  }
  // MD2 files wind front faces clockwise; rather than trust that, face the
  // normals the way that points away from the centre on the whole.
  const double sign = outward < 0 ? -1.0 : 1.0;
  positions.clear();
  normals.clear();
  for (uint32_t v : m.sourceVertex) {
    double len = std::sqrt(n[3 * v] * n[3 * v] + n[3 * v + 1] * n[3 * v + 1] + n[3 * v + 2] * n[3 * v + 2]);
    for (int k = 0; k < 3; ++k) {
      positions.push_back(p[3 * v + k]);
      normals.push_back(len > 0 ? float(sign * n[3 * v + k] / len) : (k == 2 ? 1.0f : 0.0f));
    }
  }
}

std::vector<size_t> sequenceFrames(const Md2Model& m, const std::string& prefix) {
  std::vector<size_t> out;
  for (size_t i = 0; i < m.frames.size(); ++i) {
    const std::string& name = m.frames[i].name;
    if (name.size() > prefix.size() && trailingDigitsRemoved(name) == prefix) out.push_back(i);
  }
  return out;
}

std::vector<std::string> sequenceNames(const Md2Model& m) {
  std::vector<std::string> out;
  for (const Md2Frame& f : m.frames) {
    std::string s = trailingDigitsRemoved(f.name);
    if (out.empty() || out.back() != s) out.push_back(s);
  }
  return out;
}

}  // namespace keyframe
