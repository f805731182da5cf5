// samples/interpolation: linear, quadratic and step interpolation of the
// same two key frames, as in the seed's "Interpolation Approaches".
//
// Writes OUT/curves.png, the three weight functions plotted with the
// runtime itself (lines), like the seed's Figure 6-9, and OUT/poses.png: one
// row per function, one column per keyFrameBlend value 0, 1/4, ..., 1,
// rendering faerie.md2 between key frames run1 and run4.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "cgvk/render.h"
#include "md2.h"
#include "scene.h"

namespace {

// The same functions as interpolate.cg's weight(), for the plot.
float weight(int mode, float f) {
  if (mode == 1) return f * f;
  if (mode == 2) return f < 0.5f ? 0.0f : 1.0f;
  return f;
}

// Multiples of 0.2, which 8-bit targets store exactly (51 per 0.2).
const std::array<float, 4> kCurveColours[3] = {{1.0f, 0.4f, 0.2f, 1}, {0.2f, 0.8f, 0.4f, 1}, {0.2f, 0.4f, 1.0f, 1}};
const char* kNames[3] = {"linear", "quadratic", "step"};

cgvk::Image plot(std::shared_ptr<cgvk::Device> device, uint32_t size) {
  const std::string dir = CGVK_SAMPLE_DIR;
  cgvk::RenderOptions o;
  o.depthTest = false;  // later lines (the curves) draw over earlier ones (the grid) at the same depth
  auto program = cgvk::RenderProgram::fromFiles(device, dir + "/plot.cg", "plotV", dir + "/plot.cg", "plotF", o);
  std::vector<float> points, colours;
  auto segment = [&](float x0, float y0, float x1, float y1, std::array<float, 4> c) {
    points.insert(points.end(), {x0, y0, x1, y1});
    colours.insert(colours.end(), c.begin(), c.end());
    colours.insert(colours.end(), c.begin(), c.end());
  };
  const std::array<float, 4> axis{0.8f, 0.8f, 0.8f, 1}, grid{0.3f, 0.3f, 0.35f, 1};
  for (int i = 1; i < 4; ++i) {
    segment(i / 4.0f, 0, i / 4.0f, 1, grid);
    segment(0, i / 4.0f, 1, i / 4.0f, grid);
  }
  segment(0, 0, 1, 0, axis);
  segment(0, 0, 0, 1, axis);
  constexpr int kSegments = 64;
  for (int mode = 0; mode < 3; ++mode) {
    for (int i = 0; i < kSegments; ++i) {
      float f0 = float(i) / kSegments, f1 = float(i + 1) / kSegments;
      // The step jumps inside one segment: draw it as a riser.
      segment(f0, weight(mode, f0), f1, weight(mode, mode == 2 && f0 < 0.5f && f1 > 0.5f ? f0 : f1), kCurveColours[mode]);
      if (mode == 2 && f0 < 0.5f && f1 >= 0.5f) segment(f1, 0, f1, 1, kCurveColours[mode]);
    }
  }
  program->setInput("POSITION", points, 2);
  program->setInput("COLOR0", colours, 4);
  return program->draw(cgvk::Primitive::Lines, uint32_t(points.size() / 2), size, size, {0.08f, 0.08f, 0.1f, 1});
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string modelPath = "/usr/share/assimp/models/MD2/faerie.md2", out = "interpolation-out";
    uint32_t size = 96, columns = 5;
    bool validation = false;
    for (int i = 1; i < argc; ++i) {
      std::string k = argv[i];
      if (k == "--validation") validation = true;
      else if (i + 1 < argc && k == "--model") modelPath = argv[++i];
      else if (i + 1 < argc && k == "--out") out = argv[++i];
      else if (i + 1 < argc && k == "--size") size = uint32_t(std::stoul(argv[++i]));
      else throw std::runtime_error("usage: cgvk_interpolation [--model M.md2] [--out DIR] [--size N] [--validation]");
    }
    if (size < 16 || size > 2048) throw std::runtime_error("--size expects 16..2048");
    std::filesystem::create_directories(out);
    cgvk::DeviceOptions d;
    d.validation = validation;
    auto device = cgvk::Device::create(d);
    plot(device, 2 * size).savePng(out + "/curves.png");

    keyframe::Md2Model model = keyframe::readMd2(modelPath);
    std::vector<size_t> run = keyframe::sequenceFrames(model, "run");
    if (run.size() < 4) throw std::runtime_error(modelPath + " has no run1..run4");
    std::vector<float> posA, nrmA, posB, nrmB;
    keyframe::frameAttributes(model, run[0], posA, nrmA);
    keyframe::frameAttributes(model, run[3], posB, nrmB);
    std::filesystem::path skin = std::filesystem::path(modelPath).parent_path() /
                                 (std::filesystem::path(modelPath).stem().string() + "2.bmp");
    if (!std::filesystem::exists(skin)) skin.replace_filename(std::filesystem::path(modelPath).stem().string() + ".bmp");
    cgvk::Image skinImage = cgvk::Image::load(skin.string());

    const std::string dir = CGVK_SAMPLE_DIR;
    cgvk::Image poses(size * columns, size * 3);
    for (int mode = 0; mode < 3; ++mode) {
      cgvk::RenderOptions o;
      o.vertex.defines.push_back({"INTERP", std::to_string(mode)});
      auto program = cgvk::RenderProgram::fromFiles(device, dir + "/interpolate.cg", "shapedKeyFrame",
                                                    dir + "/../keyframe/textured.cg", "texturedLit", o);
      program->setTexture("skin", skinImage);
      program->setInput("TEXCOORD0", model.texCoords, 2);
      program->setIndices(model.indices);
      program->setInput("positionA", posA, 3);
      program->setInput("normalA", nrmA, 3);
      program->setInput("positionB", posB, 3);
      program->setInput("normalB", nrmB, 3);
      samples::frameModel(*program, posA, -90);
      for (uint32_t c = 0; c < columns; ++c) {
        program->setUniform("keyFrameBlend", {float(c) / float(columns - 1)});
        cgvk::Image img = program->draw(cgvk::Primitive::Triangles, uint32_t(model.indices.size()), size, size,
                                        {0.08f, 0.08f, 0.1f, 1});
        // A bar in the curve's colour marks the row's function.
        for (uint32_t y = 0; y < size; ++y)
          for (uint32_t x = 0; x < 3; ++x) img.setPixel(x, y, kCurveColours[mode]);
        poses.blit(img, c * size, uint32_t(mode) * size);
      }
      std::printf("%-9s rendered key frames %s -> %s at keyFrameBlend 0..1 in %u steps\n", kNames[mode],
                  model.frames[run[0]].name.c_str(), model.frames[run[3]].name.c_str(), columns);
    }
    poses.savePng(out + "/poses.png");
    std::printf("wrote %s/curves.png (red linear, green quadratic, blue step) and %s/poses.png\n", out.c_str(),
                out.c_str());
    return 0;
  } catch (const cgvk::CompileError& e) {
    std::cerr << "interpolation: " << e.what() << "\n"
              << cgvk::renderDiagnostics(e.diagnostics, cgvk::DiagnosticFormat::Cgc);
  } catch (const std::exception& e) {
    std::cerr << "interpolation: " << e.what() << "\n";
  }
  return 1;
}
