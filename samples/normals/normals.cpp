// samples/normals: a UV sphere lit, with the normal of each face that faces
// the eye drawn as a line by a geometry program (normals.cg, normalsG:
// triangles in, LINE_OUT segments out). Over --frames pictures the sphere
// turns about its tilted axis by one of its 16 segments (22.5 degrees),
// after which it looks as it began, under a light fixed to the eye: the
// animation loops. Each picture is two draws:
// the sphere (litV, colorF), and the normals (litV, normalsG, colorF) on
// transparent black, laid over it where they drew; a convex surface hides
// no part of the normals of the faces that face the eye.
// Writes OUT/strip.png and OUT/animation.png.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "cgvk/render.h"
#include "scene.h"

namespace {

constexpr float kPi = 3.14159265f;

// The sphere turned by `yaw` about y, tilted 25 degrees toward the eye, 4.2 away.
samples::Mat4 modelView(float yaw) {
  const float c = std::cos(yaw), s = std::sin(yaw), t = 25 * kPi / 180, ct = std::cos(t), st = std::sin(t);
  samples::Mat4 turn{c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1};
  samples::Mat4 tilt{1, 0, 0, 0, 0, ct, -st, 0, 0, st, ct, 0, 0, 0, 0, 1};
  samples::Mat4 back{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -4.2f, 0, 0, 0, 1};
  return samples::mul(back, samples::mul(tilt, turn));
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const samples::StripOptions opts = samples::parseStripOptions(argc, argv, "normals");
    cgvk::DeviceOptions d;
    d.validation = opts.validation;
    auto device = cgvk::Device::create(d);
    const std::string file = std::string(CGVK_SAMPLE_DIR) + "/normals.cg";
    auto surface = cgvk::RenderProgram::fromFiles(device, file, "litV", file, "colorF");
    auto normals = cgvk::RenderProgram::fromFiles(device, file, "litV", file, "normalsG", file, "colorF");
    std::vector<float> pos;
    std::vector<uint32_t> idx;
    samples::sphere(12, 16, pos, idx);
    for (auto* p : {surface.get(), normals.get()}) {
      p->setInput("POSITION", pos, 3);
      p->setIndices(idx);
      p->setUniform("Kd", {0.3f, 0.6f, 0.95f, 1});
    }
    normals->setUniform("length", {0.35f});
    normals->setUniform("base", {1, 0.75f, 0.1f, 1});
    normals->setUniform("tip", {1, 1, 0.85f, 1});

    std::vector<cgvk::Image> pictures;
    cgvk::Image strip(opts.size * opts.strip, opts.size);
    const uint32_t every = opts.frames / opts.strip;
    double ms = 0;
    for (uint32_t f = 0; f < opts.frames; ++f) {
      const samples::Mat4 mv = modelView(2 * kPi / 16 * float(f) / float(opts.frames));
      const samples::Mat4 mvp = samples::mul(samples::perspective(40, 1, 1, 10), mv);
      const samples::Mat4 toObject = samples::rigidInverse(mv);
      const auto eye = samples::apply(toObject, {0, 0, 0});
      // The light's direction (0.4, 0.6, 1) in eye space, carried into object space.
      const auto tip = samples::apply(toObject, {0.4f, 0.6f, 1});
      const float light[3] = {tip[0] - eye[0], tip[1] - eye[1], tip[2] - eye[2]};
      for (auto* p : {surface.get(), normals.get()}) {
        p->setUniform("modelViewProj", std::span<const float>(mvp));
        p->setUniform("lightDirection", std::span<const float>(light));
      }
      normals->setUniform("eyePosition", std::span<const float>(eye));
      auto start = std::chrono::steady_clock::now();
      cgvk::Image img = surface->draw(cgvk::Primitive::Triangles, uint32_t(idx.size()), opts.size, opts.size,
                                      {0.05f, 0.05f, 0.08f, 1});
      const cgvk::Image lines = normals->draw(cgvk::Primitive::Triangles, uint32_t(idx.size()), opts.size, opts.size);
      ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      for (uint32_t y = 0; y < opts.size; ++y)
        for (uint32_t x = 0; x < opts.size; ++x)
          if (lines.pixel(x, y)[3] > 0) img.setPixel(x, y, lines.pixel(x, y));
      if (f % every == 0 && f / every < opts.strip) strip.blit(img, (f / every) * opts.size, 0);
      pictures.push_back(std::move(img));
    }
    strip.savePng(opts.out + "/strip.png");
    cgvk::saveAnimatedPng(opts.out + "/animation.png", pictures, 60);
    std::printf("rendered a sphere (%zu triangles) with its face normals as lines, %u pictures of %ux%u: "
                "%.2f ms per picture (two draws) on %s\n",
                idx.size() / 3, opts.frames, opts.size, opts.size, ms / opts.frames, device->info().name.c_str());
    std::printf("wrote %s/strip.png and %s/animation.png\n", opts.out.c_str(), opts.out.c_str());
    return 0;
  } catch (const cgvk::CompileError& e) {
    std::cerr << "normals: " << e.what() << "\n" << cgvk::renderDiagnostics(e.diagnostics, cgvk::DiagnosticFormat::Cgc);
  } catch (const std::exception& e) {
    std::cerr << "normals: " << e.what() << "\n";
  }
  return 1;
}
