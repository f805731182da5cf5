// cgvk-run's rendering path: with --fragment it compiles a vertex+fragment
// pair, draws the job and writes a PNG instead of printing outputs.
//
//   cgvk-run V.cg -entry VNAME --fragment F.cg -fentry FNAME --job JOB.json --png OUT.png --size WxH
//
// With --geometry G.cg -gentry GNAME (or --geometry-spirv G.spv
// [--geometry-reflect G.json]) a geometry program runs between them; the
// job's primitive is then the one it reads.
//
// With --pixels OUT.json (instead of or beside --png) the target holds
// 32-bit floats and every pixel is written as JSON: {"width", "height",
// "pixels": [[r, g, b, a], ...]}, top row first; the conformance suite's
// fragment tests compare those values with host references.
//
// The job is cgvk-run's (uniforms of either program, inputs, vertexCount)
// plus "primitive" ("triangles", "points", "lines", "lines_adjacency",
// "triangles_adjacency"; default triangles),
// "indices" (a list of vertex indices), "textures" (sampler name -> image
// file, PNG or BMP, relative to the job's folder) and "clear" (RGBA,
// default transparent black).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace cgvk::run {

// -O0 .. -O3 (cgc's spelling) as a level; nullopt for any other argument.
inline std::optional<int> optimizationLevel(std::string_view a) {
  if (a.size() == 3 && a[0] == '-' && a[1] == 'O' && a[2] >= '0' && a[2] <= '3') return a[2] - '0';
  return std::nullopt;
}

// Whether the command line asks for rendering (it names --fragment or --geometry).
bool wantsRender(const std::vector<std::string_view>& args);

// Runs the rendering path; returns cgvk-run's exit status.
int renderMain(const std::vector<std::string_view>& args);

}  // namespace cgvk::run
