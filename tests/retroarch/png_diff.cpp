#include "png_diff.h"

#include <algorithm>
#include <cstdlib>

namespace cgvk::retroarch {

namespace {

// The largest channel difference of one pixel.
unsigned pixelDifference(const uint8_t* a, const uint8_t* b) {
  unsigned largest = 0;
  for (int c = 0; c < 3; ++c) largest = std::max(largest, unsigned(std::abs(int(a[c]) - int(b[c]))));
  return largest;
}

}  // namespace

DiffStats comparePictures(const RgbImage& a, const RgbImage& b, unsigned tolerance) {
  DiffStats stats;
  stats.pixels = size_t(a.width) * a.height;
  uint64_t sum = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) sum += unsigned(std::abs(int(a.rgb[i]) - int(b.rgb[i])));
  for (size_t p = 0; p < stats.pixels; ++p) {
    unsigned d = pixelDifference(&a.rgb[p * 3], &b.rgb[p * 3]);
    stats.maxDifference = std::max(stats.maxDifference, d);
    if (d > tolerance) ++stats.pixelsOver;
  }
  stats.meanDifference = a.rgb.empty() ? 0.0 : double(sum) / double(a.rgb.size());
  return stats;
}

RgbImage differencePicture(const RgbImage& a, const RgbImage& b, unsigned tolerance) {
  RgbImage out = solidImage(a.width, a.height, 0, 0, 0);
  for (unsigned y = 0; y < a.height; ++y) {
    for (unsigned x = 0; x < a.width; ++x) {
      const uint8_t* pa = a.pixel(x, y);
      uint8_t* po = out.pixel(x, y);
      if (pixelDifference(pa, b.pixel(x, y)) > tolerance) {
        po[0] = 255;
      } else {
        auto grey = uint8_t((pa[0] + pa[1] + pa[2]) / 12);
        po[0] = po[1] = po[2] = grey;
      }
    }
  }
  return out;
}

std::string sizeText(const RgbImage& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height);
}

}  // namespace cgvk::retroarch
