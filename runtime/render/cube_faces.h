// A cube map from one picture: the six faces of a cross or a strip, in
// OpenGL's order (+X, -X, +Y, -Y, +Z, -Z), each as OpenGL's cube-map table
// orients it (Vulkan's is the same).
#pragma once

#include <vector>

#include "cgvk/render.h"

namespace cgvk::render {

// The layouts, by the picture's shape in faces:
//   4 x 3  horizontal cross:   .  +Y  .   .     no face turned
//                             -X  +Z  +X  -Z
//                              .  -Y  .   .
//   3 x 4  vertical cross:     .  +Y  .         -Z turned half a turn (its
//                             -X  +Z  +X         bottom edge meets -Y)
//                              .  -Y  .
//                              .  -Z  .
//   6 x 1, 1 x 6  strips: the faces in OpenGL's order.
// Throws cgvk::Error for any other shape.
std::vector<Image> cubeFaces(const Image& picture);

}  // namespace cgvk::render
