// samples/bulge: a sphere whose vertices pulse along their normals
// (bulge.cg), drawn at --frames moments of one period. The mesh is a UV
// sphere made here, indexed; only the time uniform changes per picture.
// Writes OUT/strip.png and OUT/animation.png.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "cgvk/render.h"
#include "scene.h"

namespace {

constexpr float kPi = 3.14159265f;

}  // namespace

int main(int argc, char** argv) {
  try {
    const samples::StripOptions opts = samples::parseStripOptions(argc, argv, "bulge");
    const std::string& out = opts.out;
    const uint32_t size = opts.size, frames = opts.frames;
    const bool validation = opts.validation;
    cgvk::DeviceOptions d;
    d.validation = validation;
    auto device = cgvk::Device::create(d);
    const std::string dir = CGVK_SAMPLE_DIR;
    auto program = cgvk::RenderProgram::fromFiles(device, dir + "/bulge.cg", "bulgeV", dir + "/bulge.cg", "colorF");
    std::vector<float> pos, nrm;
    std::vector<uint32_t> idx;
    samples::sphere(48, 64, pos, idx);
    nrm = pos;  // a unit sphere's normals
    program->setInput("POSITION", pos, 3);
    program->setInput("NORMAL", nrm, 3);
    program->setIndices(idx);
    samples::Mat4 view{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -4.2f, 0, 0, 0, 1};
    samples::Mat4 mvp = samples::mul(samples::perspective(40, 1, 1, 10), view);
    program->setUniform("modelViewProj", std::span<const float>(mvp));
    program->setUniform("frequency", {7.0f});
    program->setUniform("scaleFactor", {0.4f});
    program->setUniform("Kd", {0.9f, 0.45f, 0.2f, 1});
    program->setUniform("shininess", {32.0f});
    program->setUniform("eyePosition", {0, 0, 4.2f});  // the view is a translation, so object space is eye space shifted
    program->setUniform("lightPosition", {3, 4, 5});
    program->setUniform("lightColor", {1, 1, 1});

    const double ms = samples::renderStrip(*program, opts, uint32_t(idx.size()), [&](uint32_t f) {
      program->setUniform("time", {2 * kPi * float(f) / float(frames)});
    });
    std::printf("rendered a bulging sphere (%zu triangles), %u pictures of %ux%u: %.2f ms per picture on %s\n",
                idx.size() / 3, frames, size, size, ms, device->info().name.c_str());
    std::printf("wrote %s/strip.png and %s/animation.png\n", out.c_str(), out.c_str());
    return 0;
  } catch (const cgvk::CompileError& e) {
    std::cerr << "bulge: " << e.what() << "\n" << cgvk::renderDiagnostics(e.diagnostics, cgvk::DiagnosticFormat::Cgc);
  } catch (const std::exception& e) {
    std::cerr << "bulge: " << e.what() << "\n";
  }
  return 1;
}
