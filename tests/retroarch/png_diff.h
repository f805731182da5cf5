// How far apart two pictures of one size are, channel by channel (RGB).
#pragma once

#include <cstddef>
#include <string>

#include "png_rgb.h"

namespace cgvk::retroarch {

struct DiffStats {
  unsigned maxDifference = 0;  // the largest |a - b| of any channel of any pixel, 0..255
  double meanDifference = 0;   // |a - b| averaged over every channel of every pixel
  size_t pixelsOver = 0;       // pixels whose largest channel difference exceeds the tolerance
  size_t pixels = 0;

  double fractionOver() const { return pixels ? double(pixelsOver) / double(pixels) : 0.0; }
};

// `a` and `b` must have the same size.
DiffStats comparePictures(const RgbImage& a, const RgbImage& b, unsigned tolerance);

// A picture of where they differ: pixels over the tolerance red, the others
// `a`'s pixel as a dim grey.
RgbImage differencePicture(const RgbImage& a, const RgbImage& b, unsigned tolerance);

// "WxH"
std::string sizeText(const RgbImage& image);

}  // namespace cgvk::retroarch
