// 8-bit RGB pictures read from and written to PNG files (libpng's simplified
// API): what the comparer and the tests of tests/retroarch share.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cgvk::retroarch {

// Rows top first, three bytes a pixel (red, green, blue).
struct RgbImage {
  unsigned width = 0;
  unsigned height = 0;
  std::vector<uint8_t> rgb;

  uint8_t* pixel(unsigned x, unsigned y) { return &rgb[(size_t(y) * width + x) * 3]; }
  const uint8_t* pixel(unsigned x, unsigned y) const { return &rgb[(size_t(y) * width + x) * 3]; }
};

// A picture of `width` x `height`, every pixel (r, g, b).
RgbImage solidImage(unsigned width, unsigned height, uint8_t r, uint8_t g, uint8_t b);

// Reads any PNG as 8-bit sRGB; an alpha channel is dropped, not composited
// (the colour values stay as stored). False, with libpng's message in
// `error`, when the file cannot be read.
bool readPng(const std::string& path, RgbImage& image, std::string& error);

// Writes an opaque 8-bit RGB PNG; false, with libpng's message, when it cannot.
bool writePng(const std::string& path, const RgbImage& image, std::string& error);

}  // namespace cgvk::retroarch
