#include "png_rgb.h"

#include <png.h>

#include <cstring>

namespace cgvk::retroarch {

RgbImage solidImage(unsigned width, unsigned height, uint8_t r, uint8_t g, uint8_t b) {
  RgbImage image{width, height, std::vector<uint8_t>(size_t(width) * height * 3)};
  for (size_t i = 0; i < image.rgb.size(); i += 3) {
    image.rgb[i] = r;
    image.rgb[i + 1] = g;
    image.rgb[i + 2] = b;
  }
  return image;
}

bool readPng(const std::string& path, RgbImage& image, std::string& error) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    error = png.message;
    return false;
  }
  png.format = PNG_FORMAT_RGBA;
  std::vector<uint8_t> rgba(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr)) {
    error = png.message;
    png_image_free(&png);
    return false;
  }
  image.width = png.width;
  image.height = png.height;
  image.rgb.resize(size_t(png.width) * png.height * 3);
  for (size_t i = 0, o = 0; o < image.rgb.size(); i += 4, o += 3) {
    image.rgb[o] = rgba[i];
    image.rgb[o + 1] = rgba[i + 1];
    image.rgb[o + 2] = rgba[i + 2];
  }
  return true;
}

bool writePng(const std::string& path, const RgbImage& image, std::string& error) {
  if (image.width == 0 || image.height == 0 || image.rgb.size() != size_t(image.width) * image.height * 3) {
    error = "not a picture: " + std::to_string(image.width) + "x" + std::to_string(image.height);
    return false;
  }
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = image.width;
  png.height = image.height;
  png.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), 0, nullptr)) {
    error = png.message;
    return false;
  }
  return true;
}

}  // namespace cgvk::retroarch
