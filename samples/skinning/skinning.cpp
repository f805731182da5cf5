// samples/skinning: a tube bound to a chain of four bones, bent by rotating
// each bone about z, skinned on the device (skin4.cg). Each vertex has four
// weights (a tent function of its height around each bone's middle,
// normalized) and the bone indices 0..3. Bone matrix i is the bone's current
// world transform times the inverse of its bind transform (bone i bound at
// height i, unrotated). Writes OUT/strip.png and OUT/animation.png.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "cgvk/render.h"
#include "scene.h"

namespace {

constexpr float kPi = 3.14159265f;
constexpr int kBones = 4;

samples::Mat4 rotationZ(float a) {
  float c = std::cos(a), s = std::sin(a);
  return {c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

samples::Mat4 translationY(float y) { return {1, 0, 0, 0, 0, 1, 0, y, 0, 0, 1, 0, 0, 0, 0, 1}; }

// A tube of radius 0.35 from y = 0 to y = kBones, with its skinning data.
void tube(std::vector<float>& pos, std::vector<float>& nrm, std::vector<float>& weights, std::vector<float>& bones,
          std::vector<uint32_t>& idx) {
  constexpr uint32_t rings = 48, segments = 32;
  for (uint32_t r = 0; r <= rings; ++r) {
    float y = float(kBones) * float(r) / float(rings);
    float w[kBones], sum = 0;
    for (int b = 0; b < kBones; ++b) sum += w[b] = std::max(0.0f, 1.0f - std::fabs(y - (float(b) + 0.5f)));
    for (uint32_t s = 0; s <= segments; ++s) {
      float theta = 2 * kPi * float(s) / float(segments);
      pos.insert(pos.end(), {0.35f * std::cos(theta), y, 0.35f * std::sin(theta)});
      nrm.insert(nrm.end(), {std::cos(theta), 0, std::sin(theta)});
      for (int b = 0; b < kBones; ++b) weights.push_back(w[b] / sum);
      bones.insert(bones.end(), {0, 1, 2, 3});
    }
  }
  for (uint32_t r = 0; r < rings; ++r)
    for (uint32_t s = 0; s < segments; ++s) {
      uint32_t a = r * (segments + 1) + s, b = a + segments + 1;
      idx.insert(idx.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
}

// Bone matrices (3 rows of 4, row-major) for a bend of `angle` per joint.
std::vector<float> boneMatrices(float angle) {
  std::vector<float> out;
  samples::Mat4 world = translationY(0);
  for (int b = 0; b < kBones; ++b) {
    if (b > 0) world = samples::mul(world, translationY(1));
    world = samples::mul(world, rotationZ(angle));
    samples::Mat4 skin = samples::mul(world, translationY(-float(b)));  // times the inverse bind transform
    out.insert(out.end(), skin.begin(), skin.begin() + 12);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const samples::StripOptions opts = samples::parseStripOptions(argc, argv, "skinning");
    const std::string& out = opts.out;
    const uint32_t size = opts.size, frames = opts.frames, strip = opts.strip;
    const bool validation = opts.validation;
    cgvk::DeviceOptions d;
    d.validation = validation;
    auto device = cgvk::Device::create(d);
    const std::string dir = CGVK_SAMPLE_DIR;
    auto program = cgvk::RenderProgram::fromFiles(device, dir + "/skin4.cg", "skin4V", dir + "/skin4.cg", "colorF");
    std::vector<float> pos, nrm, weights, bones;
    std::vector<uint32_t> idx;
    tube(pos, nrm, weights, bones, idx);
    program->setInput("POSITION", pos, 3);
    program->setInput("NORMAL", nrm, 3);
    program->setInput("TEXCOORD1", weights, 4);
    program->setInput("TEXCOORD2", bones, 4);
    program->setIndices(idx);
    // Looking along -z at the chain's middle.
    samples::Mat4 view{1, 0, 0, 0, 0, 1, 0, -2.0f, 0, 0, 1, -7.0f, 0, 0, 0, 1};
    samples::Mat4 mvp = samples::mul(samples::perspective(45, 1, 1, 20), view);
    program->setUniform("modelViewProj", std::span<const float>(mvp));
    program->setUniform("lightDirection", {0, 0, 1});
    program->setUniform("Kd", {0.5f, 0.7f, 0.3f, 1});

    std::vector<cgvk::Image> pictures;
    cgvk::Image stripImage(size * strip, size);
    double ms = 0;
    for (uint32_t f = 0; f < frames; ++f) {
      // Frame 0 is the bind pose (angle 0); the bend swings +-0.3 rad per joint.
      float angle = 0.3f * std::sin(2 * kPi * float(f) / float(frames));
      std::vector<float> m = boneMatrices(angle);
      program->setUniform("boneMatrix", std::span<const float>(m));
      auto start = std::chrono::steady_clock::now();
      cgvk::Image img = program->draw(cgvk::Primitive::Triangles, uint32_t(idx.size()), size, size, {0.05f, 0.05f, 0.08f, 1});
      ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      if (f % (frames / strip) == 0 && f / (frames / strip) < strip) stripImage.blit(img, (f / (frames / strip)) * size, 0);
      pictures.push_back(std::move(img));
    }
    stripImage.savePng(out + "/strip.png");
    cgvk::saveAnimatedPng(out + "/animation.png", pictures, 60);
    std::printf("rendered a tube skinned to %d bones (%zu triangles), %u pictures of %ux%u: %.2f ms per picture on %s\n",
                kBones, idx.size() / 3, frames, size, size, ms / frames, device->info().name.c_str());
    std::printf("wrote %s/strip.png and %s/animation.png\n", out.c_str(), out.c_str());
    return 0;
  } catch (const cgvk::CompileError& e) {
    std::cerr << "skinning: " << e.what() << "\n" << cgvk::renderDiagnostics(e.diagnostics, cgvk::DiagnosticFormat::Cgc);
  } catch (const std::exception& e) {
    std::cerr << "skinning: " << e.what() << "\n";
  }
  return 1;
}
