// samples/particles: a fountain of PSIZE points. The particles are made
// once (deterministic pseudo-random velocities in an upward cone and start
// times spread over one lifetime); each picture only sets globalTime.
// Writes OUT/strip.png (--frames pictures side by side) and OUT/animation.png.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>

#include "cgvk/render.h"
#include "scene.h"

int main(int argc, char** argv) {
  try {
    std::string out = "particles-out";
    uint32_t size = 128, frames = 24, count = 1200, strip = 4;
    bool validation = false;
    for (int i = 1; i < argc; ++i) {
      std::string k = argv[i];
      if (k == "--validation") validation = true;
      else if (i + 1 < argc && k == "--out") out = argv[++i];
      else if (i + 1 < argc && k == "--size") size = uint32_t(std::stoul(argv[++i]));
      else if (i + 1 < argc && k == "--frames") frames = uint32_t(std::stoul(argv[++i]));
      else if (i + 1 < argc && k == "--particles") count = uint32_t(std::stoul(argv[++i]));
      else throw std::runtime_error("usage: cgvk_particles [--out DIR] [--size N] [--frames N] [--particles N] [--validation]");
    }
    if (size < 16 || size > 2048 || frames == 0 || frames > 1000 || count == 0 || count > 1000000)
      throw std::runtime_error("--size 16..2048, --frames 1..1000, --particles 1..1000000");
    std::filesystem::create_directories(out);
    cgvk::DeviceOptions d;
    d.validation = validation;
    auto device = cgvk::Device::create(d);
    cgvk::RenderOptions o;
    o.blend = cgvk::Blend::Additive;
    o.depthTest = false;  // additive points need no ordering
    const std::string dir = CGVK_SAMPLE_DIR;
    auto program = cgvk::RenderProgram::fromFiles(device, dir + "/particle.cg", "fountainV", dir + "/particle.cg",
                                                  "fountainF", o);
    const float lifetime = 1.6f;  // seconds: long enough to fall back to about the nozzle
    std::mt19937 rng(1234);  // fixed seed: the same fountain every run
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<float> p0, v0, t0;
    for (uint32_t i = 0; i < count; ++i) {
      float angle = 6.2831853f * unit(rng), spread = 0.35f * std::sqrt(unit(rng)), speed = 2.6f + 0.4f * unit(rng);
      p0.insert(p0.end(), {0, 0, 0, 1});
      v0.insert(v0.end(), {spread * std::cos(angle) * speed, speed, spread * std::sin(angle) * speed, 0});
      t0.push_back(lifetime * unit(rng));
    }
    program->setInput("POSITION", p0, 4);
    program->setInput("TEXCOORD0", v0, 4);
    program->setInput("TEXCOORD1", t0, 1);
    program->setUniform("lifetime", {lifetime});
    program->setUniform("acceleration", {0, -3.4f, 0, 0});
    // The nozzle at the bottom centre; the arc peaks at about 1 unit.
    samples::Mat4 view{1, 0, 0, 0, 0, 1, 0, -0.9f, 0, 0, 1, -3.2f, 0, 0, 0, 1};
    samples::Mat4 mvp = samples::mul(samples::perspective(40, 1, 0.5f, 10), view);
    program->setUniform("modelViewProj", std::span<const float>(mvp));

    std::vector<cgvk::Image> pictures;
    cgvk::Image stripImage(size * std::min(strip, frames), size);
    double ms = 0;
    for (uint32_t f = 0; f < frames; ++f) {
      program->setUniform("globalTime", {lifetime * float(f) / float(frames)});
      auto start = std::chrono::steady_clock::now();
      cgvk::Image img = program->draw(cgvk::Primitive::Points, count, size, size, {0.02f, 0.02f, 0.05f, 1});
      ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      if (f % std::max(1u, frames / strip) == 0 && f / std::max(1u, frames / strip) < strip)
        stripImage.blit(img, (f / std::max(1u, frames / strip)) * size, 0);
      pictures.push_back(std::move(img));
    }
    stripImage.savePng(out + "/strip.png");
    cgvk::saveAnimatedPng(out + "/animation.png", pictures, 1000 * 2 / frames);
    std::printf("rendered %u particles as PSIZE points, %u pictures of %ux%u: %.2f ms per picture on %s\n", count,
                frames, size, size, ms / frames, device->info().name.c_str());
    std::printf("wrote %s/strip.png and %s/animation.png\n", out.c_str(), out.c_str());
    return 0;
  } catch (const cgvk::CompileError& e) {
    std::cerr << "particles: " << e.what() << "\n" << cgvk::renderDiagnostics(e.diagnostics, cgvk::DiagnosticFormat::Cgc);
  } catch (const std::exception& e) {
    std::cerr << "particles: " << e.what() << "\n";
  }
  return 1;
}
