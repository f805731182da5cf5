// Images: loading PNG/BMP through stb_image, writing PNG and APNG with
// zlib. The PNG writer is ours because APNG needs chunks (acTL, fcTL,
// fdAT; https://wiki.mozilla.org/APNG_Specification) that Debian's libpng
// does not write, and one writer for both keeps the output identical.
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include <stb/stb_image.h>

#include "cgvk/render.h"


namespace cgvk {
namespace {

uint8_t toByte(float v) {
  if (!(v > 0.0f)) return 0;  // also NaN
  if (v >= 1.0f) return 255;
  return static_cast<uint8_t>(std::lround(v * 255.0f));
}

void put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<uint8_t>(v >> s));
}

void put16(std::vector<uint8_t>& out, uint16_t v) {
  out.push_back(static_cast<uint8_t>(v >> 8));
  out.push_back(static_cast<uint8_t>(v));
}

// A chunk: length, type, data, CRC of type and data (PNG 1.2, 5.3).
void chunk(std::vector<uint8_t>& out, const char type[4], const std::vector<uint8_t>& data) {
  put32(out, static_cast<uint32_t>(data.size()));
  size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(out.size() - start));
  put32(out, static_cast<uint32_t>(crc));
}

// The zlib stream of an image's scanlines, each with filter type 0 (none):
// the pictures are small and flat regions compress well without filters.
std::vector<uint8_t> compressRows(const Image& image) {
  std::vector<uint8_t> raw;
  raw.reserve(size_t(image.height()) * (1 + 4 * size_t(image.width())));
  for (uint32_t y = 0; y < image.height(); ++y) {
    raw.push_back(0);
    for (uint32_t x = 0; x < image.width(); ++x) {
      auto p = image.pixel8(x, y);
      raw.insert(raw.end(), p.begin(), p.end());
    }
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<uint8_t> z(size);
  if (compress2(z.data(), &size, raw.data(), static_cast<uLong>(raw.size()), 9) != Z_OK)
    throw Error("zlib could not compress an image");
  z.resize(size);
  return z;
}

std::vector<uint8_t> header(uint32_t width, uint32_t height) {
  std::vector<uint8_t> ihdr;
  put32(ihdr, width);
  put32(ihdr, height);
  ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0});  // 8 bits, RGBA, deflate, filter 0, no interlace
  return ihdr;
}

void writeFile(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!f) throw Error("cannot write '" + path + "'");
}

const uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};

}  // namespace

Image::Image(uint32_t width, uint32_t height, std::array<float, 4> fill) : width_(width), height_(height) {
  rgba_.resize(size_t(width) * height * 4);
  for (size_t i = 0; i < rgba_.size(); ++i) rgba_[i] = fill[i % 4];
}

Image Image::load(const std::string& path) {
  int w = 0, h = 0, comp = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &w, &h, &comp, 4);
  if (!pixels) throw Error("cannot load image '" + path + "': " + stbi_failure_reason());
  Image image(static_cast<uint32_t>(w), static_cast<uint32_t>(h));
  for (size_t i = 0; i < image.rgba_.size(); ++i) image.rgba_[i] = pixels[i] / 255.0f;
  stbi_image_free(pixels);
  return image;
}

std::array<float, 4> Image::pixel(uint32_t x, uint32_t y) const {
  if (x >= width_ || y >= height_)
    throw Error("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                std::to_string(width_) + "x" + std::to_string(height_) + " image");
  const float* p = &rgba_[(size_t(y) * width_ + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

void Image::setPixel(uint32_t x, uint32_t y, std::array<float, 4> rgba) {
  if (x >= width_ || y >= height_) return;
  std::copy(rgba.begin(), rgba.end(), &rgba_[(size_t(y) * width_ + x) * 4]);
}

std::array<uint8_t, 4> Image::pixel8(uint32_t x, uint32_t y) const {
  auto p = pixel(x, y);
  return {toByte(p[0]), toByte(p[1]), toByte(p[2]), toByte(p[3])};
}

void Image::blit(const Image& src, uint32_t x0, uint32_t y0) {
  for (uint32_t y = 0; y < src.height_ && y0 + y < height_; ++y)
    for (uint32_t x = 0; x < src.width_ && x0 + x < width_; ++x) setPixel(x0 + x, y0 + y, src.pixel(x, y));
}

void Image::savePng(const std::string& path) const {
  if (width_ == 0 || height_ == 0) throw Error("cannot write an empty image to '" + path + "'");
  std::vector<uint8_t> out(kSignature, kSignature + 8);
  chunk(out, "IHDR", header(width_, height_));
  chunk(out, "IDAT", compressRows(*this));
  chunk(out, "IEND", {});
  writeFile(path, out);
}

void saveAnimatedPng(const std::string& path, const std::vector<Image>& frames, uint32_t delayMs) {
  if (frames.empty()) throw Error("no frames to write to '" + path + "'");
  const uint32_t w = frames[0].width(), h = frames[0].height();
  std::vector<uint8_t> out(kSignature, kSignature + 8);
  chunk(out, "IHDR", header(w, h));
  std::vector<uint8_t> actl;
  put32(actl, static_cast<uint32_t>(frames.size()));
  put32(actl, 0);  // loop forever
  chunk(out, "acTL", actl);
  uint32_t sequence = 0;  // fcTL and fdAT share one sequence (APNG spec, "Chunk sequence numbers")
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].width() != w || frames[i].height() != h)
      throw Error("frame " + std::to_string(i) + " of '" + path + "' differs in size from frame 0");
    std::vector<uint8_t> fctl;
    put32(fctl, sequence++);
    put32(fctl, w);
    put32(fctl, h);
    put32(fctl, 0);  // x offset
    put32(fctl, 0);  // y offset
    put16(fctl, static_cast<uint16_t>(std::min<uint32_t>(delayMs, 65535)));
    put16(fctl, 1000);  // delay is delayMs / 1000 s
    fctl.push_back(1);  // dispose to transparent black: frames have alpha
    fctl.push_back(0);  // replace, do not blend over the previous frame
    chunk(out, "fcTL", fctl);
    std::vector<uint8_t> z = compressRows(frames[i]);
    if (i == 0) {
      chunk(out, "IDAT", z);  // the default image is frame 0
    } else {
      std::vector<uint8_t> fdat;
      put32(fdat, sequence++);
      fdat.insert(fdat.end(), z.begin(), z.end());
      chunk(out, "fdAT", fdat);
    }
  }
  chunk(out, "IEND", {});
  writeFile(path, out);
}

}  // namespace cgvk
