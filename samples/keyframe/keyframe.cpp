// samples/keyframe: the seed's key-frame animation of a real model.
//
// Loads a Quake 2 MD2 character (faerie.md2 from Debian's assimp-testmodels
// by default) and its BMP skin, and runs C6E4v_litKeyFrame with the
// texturing fragment program textured.cg: within each key-frame pair
// keyFrameBlend goes from 0 towards 1 over --steps pictures, then key
// frame B becomes the new A and the next frame of the sequence the new B,
// looping the named sequence (run, stand, attack, ...). The blend happens on
// the device; the host only swaps which frames feed positionA/positionB.
//
// Writes OUT/frames.png (a grid: one row per key frame, one column per
// blend step) and OUT/animation.png (an APNG that loops), and prints what
// it drew and how fast.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "cgvk/render.h"
#include "md2.h"
#include "scene.h"

namespace {

namespace fs = std::filesystem;

struct Args {
  std::string model = "/usr/share/assimp/models/MD2/faerie.md2";
  std::string skin;  // default: a .bmp beside the model whose name starts like the model's
  std::string sequence = "run";
  std::string out = "keyframe-out";
  uint32_t steps = 4, size = 160, loops = 1, delayMs = 60;
  float yaw = -60;  // degrees about the vertical axis; -90 faces the camera
  bool validation = false;
};

uint32_t number(const char* s, const char* what) {
  char* end = nullptr;
  unsigned long v = std::strtoul(s, &end, 10);
  if (!*s || *end || v == 0 || v > 4096) throw std::runtime_error(std::string(what) + " expects 1..4096, got '" + s + "'");
  return uint32_t(v);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    std::string k = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) throw std::runtime_error(k + " needs a value");
      return argv[++i];
    };
    if (k == "--model") a.model = next();
    else if (k == "--skin") a.skin = next();
    else if (k == "--sequence") a.sequence = next();
    else if (k == "--out") a.out = next();
    else if (k == "--steps") a.steps = number(next(), "--steps");
    else if (k == "--size") a.size = number(next(), "--size");
    else if (k == "--loops") a.loops = number(next(), "--loops");
    else if (k == "--delay") a.delayMs = number(next(), "--delay");
    else if (k == "--yaw") a.yaw = std::stof(next());
    else if (k == "--validation") a.validation = true;
    else throw std::runtime_error("unknown option '" + k + "' (see samples/keyframe/keyframe.cpp or docs/samples.md)");
  }
  return a;
}

std::string findSkin(const std::string& model) {
  fs::path p(model);
  std::string stem = p.stem().string();
  for (const auto& e : fs::directory_iterator(p.parent_path())) {
    std::string name = e.path().filename().string(), ext = e.path().extension().string();
    if ((ext == ".bmp" || ext == ".BMP" || ext == ".png") && name.rfind(stem, 0) == 0) return e.path().string();
  }
  throw std::runtime_error("no .bmp or .png skin beside '" + model + "' whose name starts with '" + stem +
                           "' (Debian's package ships no PCX skins' conversions other than these); pass --skin");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Args args = parse(argc, argv);
    keyframe::Md2Model model = keyframe::readMd2(args.model);
    std::vector<size_t> seq = keyframe::sequenceFrames(model, args.sequence);
    if (seq.size() < 2) {
      std::string names;
      for (const std::string& s : keyframe::sequenceNames(model)) names += " " + s;
      throw std::runtime_error("'" + args.model + "' has no sequence '" + args.sequence + "' of 2 or more frames; it has" + names);
    }
    if (args.skin.empty()) args.skin = findSkin(args.model);
    fs::create_directories(args.out);

    cgvk::DeviceOptions d;
    d.validation = args.validation;
    auto device = cgvk::Device::create(d);
    const std::string dir = CGVK_SAMPLE_DIR;
    auto program = cgvk::RenderProgram::fromFiles(device, dir + "/C6E4v_litKeyFrame.cg", "C6E4v_litKeyFrame",
                                                  dir + "/textured.cg", "texturedLit");
    program->setTexture("skin", cgvk::Image::load(args.skin));
    program->setInput("TEXCOORD0", model.texCoords, 2);
    program->setIndices(model.indices);

    // Frame the model by its first frame's bounds (samples/common/scene.h).
    std::vector<float> posA, nrmA, posB, nrmB;
    keyframe::frameAttributes(model, seq[0], posA, nrmA);
    samples::frameModel(*program, posA, args.yaw);

    const uint32_t keys = uint32_t(seq.size()) * args.loops;
    std::vector<cgvk::Image> frames;
    cgvk::Image grid(args.size * args.steps, args.size * std::min<uint32_t>(keys, uint32_t(seq.size())));
    double drawMs = 0;
    size_t a = 0, b = 1;  // indices into seq: key frames A and B
    for (uint32_t k = 0; k < keys; ++k) {
      keyframe::frameAttributes(model, seq[a], posA, nrmA);
      keyframe::frameAttributes(model, seq[b], posB, nrmB);
      program->setInput("positionA", posA, 3);
      program->setInput("normalA", nrmA, 3);
      program->setInput("positionB", posB, 3);
      program->setInput("normalB", nrmB, 3);
      for (uint32_t step = 0; step < args.steps; ++step) {
        program->setUniform("keyFrameBlend", {float(step) / float(args.steps)});
        auto t0 = std::chrono::steady_clock::now();
        cgvk::Image img = program->draw(cgvk::Primitive::Triangles, uint32_t(model.indices.size()), args.size,
                                        args.size, {0.1f, 0.12f, 0.16f, 1.0f});
        drawMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (k < seq.size()) grid.blit(img, step * args.size, k * args.size);
        frames.push_back(std::move(img));
      }
      a = b;  // B becomes the new A; the next frame of the sequence the new B
      b = (b + 1) % seq.size();
    }
    grid.savePng(args.out + "/frames.png");
    cgvk::saveAnimatedPng(args.out + "/animation.png", frames, args.delayMs);
    std::printf("rendered %s '%s': %zu key frames (%s..%s) x %u blend steps x %u loop(s) = %zu pictures of %ux%u, "
                "%zu triangles each, skin %s\n",
                fs::path(args.model).filename().c_str(), args.sequence.c_str(), seq.size(),
                model.frames[seq.front()].name.c_str(), model.frames[seq.back()].name.c_str(), args.steps, args.loops,
                frames.size(), args.size, args.size, model.indices.size() / 3, fs::path(args.skin).filename().c_str());
    std::printf("device %s: %.2f ms per picture (%.1f pictures/s), draw and readback\n", device->info().name.c_str(),
                drawMs / double(frames.size()), 1000.0 * double(frames.size()) / drawMs);
    std::printf("wrote %s/frames.png and %s/animation.png\n", args.out.c_str(), args.out.c_str());
    return 0;
  } catch (const cgvk::CompileError& e) {
    std::cerr << "keyframe: " << e.what() << "\n" << cgvk::renderDiagnostics(e.diagnostics, cgvk::DiagnosticFormat::Cgc);
  } catch (const std::exception& e) {
    std::cerr << "keyframe: " << e.what() << "\n";
  }
  return 1;
}
