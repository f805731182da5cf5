// Cube faces cut from one picture; see cube_faces.h.
#include "render/cube_faces.h"

#include <string>

#include "cgvk/runtime.h"

namespace cgvk::render {

namespace {

struct FaceAt {
  uint32_t column, row;
  bool halfTurn;
};

struct CubeLayout {
  uint32_t columns, rows;
  FaceAt faces[6];  // +X, -X, +Y, -Y, +Z, -Z
};

constexpr CubeLayout kLayouts[] = {
    {4, 3, {{2, 1, false}, {0, 1, false}, {1, 0, false}, {1, 2, false}, {1, 1, false}, {3, 1, false}}},
    {3, 4, {{2, 1, false}, {0, 1, false}, {1, 0, false}, {1, 2, false}, {1, 1, false}, {1, 3, true}}},
    {6, 1, {{0, 0, false}, {1, 0, false}, {2, 0, false}, {3, 0, false}, {4, 0, false}, {5, 0, false}}},
    {1, 6, {{0, 0, false}, {0, 1, false}, {0, 2, false}, {0, 3, false}, {0, 4, false}, {0, 5, false}}},
};

}  // namespace

std::vector<Image> cubeFaces(const Image& picture) {
  const uint32_t w = picture.width(), h = picture.height();
  for (const CubeLayout& l : kLayouts) {
    if (w == 0 || w % l.columns != 0 || h % l.rows != 0 || w / l.columns != h / l.rows) continue;
    const uint32_t n = w / l.columns;
    std::vector<Image> faces;
    for (const FaceAt& at : l.faces) {
      Image face(n, n);
      for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x) {
          uint32_t sx = at.halfTurn ? n - 1 - x : x, sy = at.halfTurn ? n - 1 - y : y;
          face.setPixel(x, y, picture.pixel(at.column * n + sx, at.row * n + sy));
        }
      faces.push_back(std::move(face));
    }
    return faces;
  }
  throw Error("a samplerCUBE from one picture takes a cross (4x3 or 3x4 square faces) or a strip (6x1 or 1x6); "
              "the picture is " + std::to_string(w) + "x" + std::to_string(h));
}

}  // namespace cgvk::render
