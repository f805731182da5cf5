// Varying linking; see link.h.
#include "render/link.h"

#include "cgvk/runtime.h"
#include "program/varyings.h"

namespace cgvk::render {
namespace {

bool isFloatLike(ScalarKind k) { return k == ScalarKind::Float || k == ScalarKind::Half || k == ScalarKind::Fixed; }

bool writesPosition(const Reflection& r) {
  for (const Varying& o : r.outputs)
    if (o.builtin == "Position") return true;
  return false;
}

// Every input of `consumer` with a location finds an output of `producer`
// there of the same scalar kind and shape. `narrowOnly`: an input wider
// than its output is an error (between vertex and geometry stages Vulkan
// fills no missing components).
// A tessellation program's per-patch value (PATCHn): its locations are
// the patch's own, apart from the control points'.
bool perPatch(const Varying& v) { return v.semantic.rfind("PATCH", 0) == 0; }

void checkVaryings(const Reflection& producer, const std::string& producerName, const std::vector<Varying>& inputs,
                   const std::string& consumerName, bool narrowOnly) {
  for (const Varying& in : inputs) {
    if (in.location < 0) continue;  // WPOS, FACE, PRIMITIVEID: built-ins the pipeline provides
    const Varying* match = nullptr;
    for (const Varying& o : producer.outputs)
      match = o.location == in.location && perPatch(o) == perPatch(in) ? &o : match;
    if (!match)
      throw Error(consumerName + " input " + program::describeVarying(in) + " has no " + producerName +
                  " output with semantic " + in.semantic + " (location " + std::to_string(in.location) + "); the " +
                  producerName + " program writes " + program::describeVaryings(producer.outputs));
    if (isFloatLike(match->type.scalar) != isFloatLike(in.type.scalar) ||
        (!isFloatLike(in.type.scalar) && match->type.scalar != in.type.scalar))
      throw Error(consumerName + " input " + program::describeVarying(in) + " and " + producerName + " output " +
                  program::describeVarying(*match) + " differ in scalar type");
    // A vector may be wider or narrower than what is written: the missing
    // components read (0, 0, 0, 1) as in OpenGL (4.6, 11.1.2.1), and the
    // extra ones are dropped (Vulkan 1.3, 15.1.3). Matrices match whole.
    if (match->type.matrix != in.type.matrix ||
        (in.type.matrix && (match->type.rows != in.type.rows || match->type.columns != in.type.columns)))
      throw Error(consumerName + " input " + program::describeVarying(in) + " and " + producerName + " output " +
                  program::describeVarying(*match) + " differ in shape: a matrix varying links only to a matrix "
                  "of the same size");
    if (narrowOnly && !in.type.matrix && in.type.components() > match->type.components())
      throw Error(consumerName + " input " + program::describeVarying(in) + " is wider than " + producerName +
                  " output " + program::describeVarying(*match) + "; a " + consumerName + " program's inputs read "
                  "no more components than the " + producerName + " program writes");
  }
}

void checkVertex(const Reflection& vertex) {
  if (vertex.stage != Stage::Vertex) throw Error("the first program of a render pair must be a vertex program");
  if (vertex.captureStride != 0 || vertex.computeLocalSize != 0)
    throw Error("the vertex program was compiled for capture or compute; render with VertexOutputMode::Graphics");
}

void checkFragment(const Reflection& fragment, const std::string& producerName, const Reflection& producer) {
  if (fragment.stage != Stage::Fragment)
    throw Error("the last program of a render pair must be a fragment program (compile it with Stage::Fragment)");
  checkVaryings(producer, producerName, fragment.inputs, "fragment", false);
  for (const Varying& o : fragment.outputs) {
    if (o.location > 0)
      throw Error("fragment output " + program::describeVarying(o) +
                  ": the renderer has one colour target, so only COLOR0 (and DEPTH) are drawn");
  }
}

}  // namespace

void checkLink(const Reflection& vertex, const Reflection& fragment) {
  checkVertex(vertex);
  if (!writesPosition(vertex)) throw Error("the vertex program writes no POSITION, so nothing can be rasterized");
  checkFragment(fragment, "vertex", vertex);
}

void checkLink(const Reflection& vertex, const Reflection& geometry, const Reflection& fragment) {
  checkVertex(vertex);
  if (geometry.stage != Stage::Geometry)
    throw Error("the middle program of a render triple must be a geometry program (compile it with Stage::Geometry)");
  for (const Varying& in : geometry.inputs)
    if (in.builtin == "Position" && !writesPosition(vertex))
      throw Error("geometry input " + program::describeVarying(in) + " reads POSITION, which the vertex program "
                  "does not write");
  checkVaryings(vertex, "vertex", geometry.inputs, "geometry", true);
  if (!writesPosition(geometry))
    throw Error("the geometry program emits no POSITION, so nothing can be rasterized");
  checkFragment(fragment, "geometry", geometry);
}

void checkLink(const std::vector<const Reflection*>& stages) {
  if (stages.size() < 2) throw Error("a render set needs a vertex and a fragment program");
  const Reflection& vertex = *stages.front();
  checkVertex(vertex);
  // The order of the stages between: tessellation control, evaluation, geometry.
  static constexpr Stage kOrder[] = {Stage::TessControl, Stage::TessEval, Stage::Geometry};
  size_t next = 0;
  for (size_t i = 1; i + 1 < stages.size(); ++i) {
    const Reflection& r = *stages[i];
    const Reflection& before = *stages[i - 1];
    while (next < 3 && kOrder[next] != r.stage) ++next;
    if (next == 3)
      throw Error(std::string("a ") + stageName(r.stage) + " program cannot be a middle program of a render set "
                  "here; the order is vertex, tessellation control, tessellation evaluation, geometry, fragment");
    ++next;
    if (r.stage == Stage::TessEval && before.stage != Stage::TessControl)
      throw Error("a tessellation evaluation program needs a tessellation control program before it");
    if (r.stage == Stage::TessControl && (i + 2 >= stages.size() || stages[i + 1]->stage != Stage::TessEval))
      throw Error("a tessellation control program needs a tessellation evaluation program after it");
    if (r.stage == Stage::TessEval && r.patchVertices != before.outputControlPoints)
      throw Error("the tessellation evaluation program reads patches of " + std::to_string(r.patchVertices) +
                  " control points (PATCH_" + std::to_string(r.patchVertices) + "); the control program writes " +
                  std::to_string(before.outputControlPoints));
    for (const Varying& in : r.inputs)
      if (in.builtin == "Position" && !writesPosition(before))
        throw Error(std::string(stageName(r.stage)) + " input " + program::describeVarying(in) +
                    " reads POSITION, which the " + stageName(before.stage) + " program does not write");
    checkVaryings(before, stageName(before.stage), r.inputs, stageName(r.stage), true);
  }
  const Reflection& last = *stages[stages.size() - 2];
  if (!writesPosition(last))
    throw Error(std::string("the ") + stageName(last.stage) + " program writes no POSITION, so nothing can be "
                "rasterized");
  checkFragment(*stages.back(), stageName(last.stage), last);
}

}  // namespace cgvk::render
