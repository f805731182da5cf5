// samples/bezier: a bicubic Bezier patch, its 16 control points drawn as one
// patch through tessellation control and evaluation programs (bezier.cg):
// the evaluation program computes each point of the surface and its normal
// from the control points. Over --frames pictures the tessellation level
// goes from 1 (the patch's 4 corners: a flat quad) up to 16:
// level = 16^(f / (frames - 1)). Writes OUT/strip.png and OUT/animation.png.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "cgvk/render.h"
#include "scene.h"

namespace {

// The control points' heights, row j (v) by column i (u); the points lie on
// the grid x = -1 + 2i/3, y = -1 + 2j/3, so the patch is a height field over
// the square -1..1 whose edges are straight (their heights are 0).
constexpr float kHeights[4][4] = {{0, 0, 0, 0}, {0, 2.2f, -1.8f, 0}, {0, -1.8f, 2.2f, 0}, {0, 0, 0, 0}};

// Seen from 3.6 away, tilted back 50 degrees about x.
samples::Mat4 viewOfPatch() {
  const float a = -50 * 3.14159265f / 180, c = std::cos(a), s = std::sin(a);
  return {1, 0, 0, 0, 0, c, -s, 0, 0, s, c, -3.6f, 0, 0, 0, 1};
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const samples::StripOptions opts = samples::parseStripOptions(argc, argv, "bezier");
    const std::string& out = opts.out;
    const uint32_t size = opts.size, frames = opts.frames;
    cgvk::DeviceOptions d;
    d.validation = opts.validation;
    auto device = cgvk::Device::create(d);
    const std::string file = std::string(CGVK_SAMPLE_DIR) + "/bezier.cg";
    cgvk::RenderFiles files;
    files.vertex = {file, "controlV"};
    files.tessControl = {file, "patchTC"};
    files.tessEval = {file, "patchTE"};
    files.fragment = {file, "colorF"};
    auto program = cgvk::RenderProgram::fromFiles(device, files);
    std::vector<float> points;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) points.insert(points.end(), {-1 + 2 * i / 3.0f, -1 + 2 * j / 3.0f, kHeights[j][i]});
    program->setInput("POSITION", points, 3);
    samples::Mat4 mvp = samples::mul(samples::perspective(40, 1, 1, 10), viewOfPatch());
    program->setUniform("modelViewProj", std::span<const float>(mvp));
    program->setUniform("lightDirection", {-0.7f, 0.5f, 0.5f});
    program->setUniform("Kd", {0.95f, 0.6f, 0.25f, 1});

    const double ms = samples::renderStrip(
        *program, opts, 16,
        [&](uint32_t f) { program->setUniform("level", {std::pow(16.0f, float(f) / float(frames - 1))}); },
        cgvk::Primitive::Patches);
    std::printf("rendered a bicubic Bezier patch tessellated at levels 1 to 16, %u pictures of %ux%u: %.2f ms per "
                "picture on %s\n",
                frames, size, size, ms, device->info().name.c_str());
    std::printf("wrote %s/strip.png and %s/animation.png\n", out.c_str(), out.c_str());
    return 0;
  } catch (const cgvk::CompileError& e) {
    std::cerr << "bezier: " << e.what() << "\n" << cgvk::renderDiagnostics(e.diagnostics, cgvk::DiagnosticFormat::Cgc);
  } catch (const std::exception& e) {
    std::cerr << "bezier: " << e.what() << "\n";
  }
  return 1;
}
