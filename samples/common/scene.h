// What the model samples share: 4x4 matrices (row-major, as setUniform
// takes them), a camera that frames an MD2 model, and the lighting
// uniforms of C6E4v_litKeyFrame's Light struct, which lights in object space.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cgvk/render.h"

namespace samples {

// The command line of the samples that render an animation strip:
// `NAME [--out DIR] [--size N] [--frames N] [--validation]`; creates DIR.
struct StripOptions {
  std::string out;
  uint32_t size = 128, frames = 16, strip = 4;
  bool validation = false;
};

inline StripOptions parseStripOptions(int argc, char** argv, const std::string& name) {
  StripOptions o;
  o.out = name + "-out";
  for (int i = 1; i < argc; ++i) {
    std::string k = argv[i];
    if (k == "--validation") o.validation = true;
    else if (i + 1 < argc && k == "--out") o.out = argv[++i];
    else if (i + 1 < argc && k == "--size") o.size = uint32_t(std::stoul(argv[++i]));
    else if (i + 1 < argc && k == "--frames") o.frames = uint32_t(std::stoul(argv[++i]));
    else throw std::runtime_error("usage: cgvk_" + name + " [--out DIR] [--size N] [--frames N] [--validation]");
  }
  if (o.size < 16 || o.size > 2048 || o.frames < o.strip || o.frames > 1000)
    throw std::runtime_error("--size 16..2048, --frames 4..1000");
  std::filesystem::create_directories(o.out);
  return o;
}

// Draws o.frames pictures of an indexed triangle list, or `count` vertices
// of another primitive (setFrame(f) before picture f), writes
// o.out/strip.png (o.strip of them side by side) and o.out/animation.png;
// returns the mean milliseconds a picture took.
inline double renderStrip(cgvk::RenderProgram& program, const StripOptions& o, uint32_t indices,
                          const std::function<void(uint32_t)>& setFrame,
                          cgvk::Primitive primitive = cgvk::Primitive::Triangles) {
  std::vector<cgvk::Image> pictures;
  cgvk::Image stripImage(o.size * o.strip, o.size);
  const uint32_t every = o.frames / o.strip;
  double ms = 0;
  for (uint32_t f = 0; f < o.frames; ++f) {
    setFrame(f);
    auto start = std::chrono::steady_clock::now();
    cgvk::Image img = program.draw(primitive, indices, o.size, o.size, {0.05f, 0.05f, 0.08f, 1});
    ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (f % every == 0 && f / every < o.strip) stripImage.blit(img, (f / every) * o.size, 0);
    pictures.push_back(std::move(img));
  }
  stripImage.savePng(o.out + "/strip.png");
  cgvk::saveAnimatedPng(o.out + "/animation.png", pictures, 60);
  return ms / o.frames;
}

// A unit sphere (its positions are its normals): (rings + 1) x (segments +
// 1) vertices, two triangles per quad (those at the poles degenerate to
// nothing).
inline void sphere(uint32_t rings, uint32_t segments, std::vector<float>& pos, std::vector<uint32_t>& idx) {
  const float pi = 3.14159265f;
  for (uint32_t r = 0; r <= rings; ++r) {
    float phi = pi * float(r) / float(rings);
    for (uint32_t s = 0; s <= segments; ++s) {
      float theta = 2 * pi * float(s) / float(segments);
      pos.insert(pos.end(), {std::sin(phi) * std::cos(theta), std::cos(phi), std::sin(phi) * std::sin(theta)});
    }
  }
  for (uint32_t r = 0; r < rings; ++r)
    for (uint32_t s = 0; s < segments; ++s) {
      uint32_t a = r * (segments + 1) + s, b = a + segments + 1;
      idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
}

using Mat4 = std::array<float, 16>;

inline Mat4 mul(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (size_t i = 0; i < 4; ++i)
    for (size_t j = 0; j < 4; ++j)
      for (size_t k = 0; k < 4; ++k) r[4 * i + j] += a[4 * i + k] * b[4 * k + j];
  return r;
}

inline std::array<float, 3> apply(const Mat4& m, std::array<float, 3> p) {
  std::array<float, 3> r{};
  for (size_t i = 0; i < 3; ++i) r[i] = m[4 * i] * p[0] + m[4 * i + 1] * p[1] + m[4 * i + 2] * p[2] + m[4 * i + 3];
  return r;
}

// The inverse of a rotation-plus-translation matrix: [R^T | -R^T t].
inline Mat4 rigidInverse(const Mat4& m) {
  Mat4 r{};
  for (size_t i = 0; i < 3; ++i)
    for (size_t j = 0; j < 3; ++j) r[4 * i + j] = m[4 * j + i];
  for (size_t i = 0; i < 3; ++i) r[4 * i + 3] = -(r[4 * i] * m[3] + r[4 * i + 1] * m[7] + r[4 * i + 2] * m[11]);
  r[15] = 1;
  return r;
}

// gluPerspective: OpenGL's clip z from -w (near) to w (far).
inline Mat4 perspective(float fovyDegrees, float aspect, float zNear, float zFar) {
  float f = 1.0f / std::tan(fovyDegrees * 3.14159265f / 360.0f);
  return {f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (zFar + zNear) / (zNear - zFar), 2 * zFar * zNear / (zNear - zFar),
          0, 0, -1, 0};
}

// Frames a z-up model (MD2) whose positions are `positions` (3 per vertex):
// turns it to OpenGL's y-up, about y by `yawDegrees`, and backs off so that
// its bounding sphere fills most of a 45-degree view. Sets modelViewProj
// and the Light struct (eye and light carried into object space).
inline void frameModel(cgvk::RenderProgram& program, const std::vector<float>& positions, float yawDegrees) {
  float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
  for (size_t i = 0; i < positions.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], positions[i]);
    hi[i % 3] = std::max(hi[i % 3], positions[i]);
  }
  const float radius = 0.5f * std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                        (hi[2] - lo[2]) * (hi[2] - lo[2]));
  const float yaw = yawDegrees * 3.14159265f / 180.0f, c = std::cos(yaw), s = std::sin(yaw);
  Mat4 centre{1, 0, 0, -(lo[0] + hi[0]) / 2, 0, 1, 0, -(lo[1] + hi[1]) / 2, 0, 0, 1, -(lo[2] + hi[2]) / 2, 0, 0, 0, 1};
  Mat4 zUpToYUp{1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1};
  Mat4 turn{c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1};
  Mat4 back{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -2.2f * radius, 0, 0, 0, 1};
  Mat4 modelView = mul(back, mul(turn, mul(zUpToYUp, centre)));
  Mat4 mvp = mul(perspective(45, 1, 0.5f * radius, 6 * radius), modelView);
  Mat4 toObject = rigidInverse(modelView);
  auto eye = apply(toObject, {0, 0, 0});
  auto light = apply(toObject, {2 * radius, 3 * radius, 1 * radius});
  program.setUniform("modelViewProj", std::span<const float>(mvp));
  program.setUniform("light.eyePosition", std::span<const float>(eye));
  program.setUniform("light.lightPosition", std::span<const float>(light));
  program.setUniform("light.lightColor", {1.0f, 0.95f, 0.9f, 1.0f});
  program.setUniform("light.specularExponent", {24.0f});
  program.setUniform("light.ambient", {0.35f});
}

}  // namespace samples
