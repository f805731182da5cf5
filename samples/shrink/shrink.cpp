// samples/shrink: a UV sphere drawn through a geometry program (shrink.cg)
// that shrinks every triangle toward its centroid and lights it by its face
// normal. Over --frames pictures the factor goes from 1 (the whole sphere)
// down to 0.1 and back: shrink = 0.55 + 0.45 cos(2 pi f / frames).
// Writes OUT/strip.png and OUT/animation.png.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "cgvk/render.h"
#include "scene.h"

namespace {

constexpr float kPi = 3.14159265f;

}  // namespace

int main(int argc, char** argv) {
  try {
    const samples::StripOptions opts = samples::parseStripOptions(argc, argv, "shrink");
    const std::string& out = opts.out;
    const uint32_t size = opts.size, frames = opts.frames;
    cgvk::DeviceOptions d;
    d.validation = opts.validation;
    auto device = cgvk::Device::create(d);
    const std::string file = std::string(CGVK_SAMPLE_DIR) + "/shrink.cg";
    auto program = cgvk::RenderProgram::fromFiles(device, file, "sphereV", file, "shrinkG", file, "colorF");
    std::vector<float> pos;
    std::vector<uint32_t> idx;
    samples::sphere(12, 16, pos, idx);
    program->setInput("POSITION", pos, 3);
    program->setIndices(idx);
    samples::Mat4 view{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -4.2f, 0, 0, 0, 1};
    samples::Mat4 mvp = samples::mul(samples::perspective(40, 1, 1, 10), view);
    program->setUniform("modelViewProj", std::span<const float>(mvp));
    program->setUniform("lightDirection", {0.4f, 0.6f, 1});
    program->setUniform("Kd", {0.3f, 0.6f, 0.95f, 1});

    const double ms = samples::renderStrip(*program, opts, uint32_t(idx.size()), [&](uint32_t f) {
      program->setUniform("shrink", {0.55f + 0.45f * std::cos(2 * kPi * float(f) / float(frames))});
    });
    std::printf("rendered a sphere of shrinking triangles (%zu), %u pictures of %ux%u: %.2f ms per picture on %s\n",
                idx.size() / 3, frames, size, size, ms, device->info().name.c_str());
    std::printf("wrote %s/strip.png and %s/animation.png\n", out.c_str(), out.c_str());
    return 0;
  } catch (const cgvk::CompileError& e) {
    std::cerr << "shrink: " << e.what() << "\n" << cgvk::renderDiagnostics(e.diagnostics, cgvk::DiagnosticFormat::Cgc);
  } catch (const std::exception& e) {
    std::cerr << "shrink: " << e.what() << "\n";
  }
  return 1;
}
