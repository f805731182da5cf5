// cgvk-run's geometry output: with --geometry and no fragment program or
// picture, the job's vertices go through the vertex and geometry programs
// with nothing rasterized, and what the geometry program emitted is
// captured by transform feedback (VK_EXT_transform_feedback captures the
// last stage before rasterization) and printed in the document cgvk-run
// prints for vertex programs, with the emitted primitives' kind and count:
//
//   {"device": "...", "primitive": "triangles", "primitives": 2, "outputs": [
//     {"name": "POSITION", "semantic": "POSITION", "type": "float4", "values": [
//       [x, y, z, w], ...]}, ...]}
//
// Each output's values are one a vertex, in the order emitted, the
// primitives one after another: transform feedback records a strip as the
// separate primitives it makes (a strip of n vertices as n - 2 triangles of
// 3 vertices, in the order Vulkan gives a strip's triangles their vertices;
// n - 1 lines of 2), so the values hold
// "primitives" times 3 (triangles), 2 (lines) or 1 (points) vertices. Values
// are what the program emitted, before any clip-space convention.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cgvk/render.h"
#include "job/job.h"

namespace cgvk::run {

// Runs `job` through `vertex` (compiled with VertexOutputMode::Graphics)
// and `geometry` (Stage::Geometry), drawn as `primitive` (the one the
// geometry program reads), non-indexed or through `indices`; returns the
// document above. Throws cgvk::Error for a program the capture cannot run
// (samplers, Cg buffers, matrix inputs), a geometry input no vertex output
// feeds, another primitive, or a device failure.
std::string runEmitted(const std::shared_ptr<Device>& device, CompileResult vertex, CompileResult geometry,
                       const Job& job, Primitive primitive, const std::vector<uint32_t>& indices);

}  // namespace cgvk::run
