// The test core (core/testimage_core.c), loaded as a frontend loads it:
// dlopen, the callbacks, retro_load_game on a PNG the test writes, and the
// frames retro_run sends, checked pixel by pixel against the PNG.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <libretro.h>
#include <png.h>

#include <cstring>
#include <string>
#include <vector>

#include "png_rgb.h"
#include "test_support.h"

namespace cgvk::retroarch {
namespace {

// What the frontend side of the test saw.
struct Frontend {
  bool pixelFormatSet = false;
  retro_pixel_format pixelFormat = RETRO_PIXEL_FORMAT_0RGB1555;
  int frames = 0;
  unsigned width = 0, height = 0;
  size_t pitch = 0;
  std::vector<uint32_t> pixels;  // the last frame, `width` a row
  size_t audioFrames = 0;
  int polls = 0;
};
Frontend frontend;

bool environment(unsigned command, void* data) {
  if (command == RETRO_ENVIRONMENT_SET_PIXEL_FORMAT) {
    frontend.pixelFormatSet = true;
    frontend.pixelFormat = *static_cast<const retro_pixel_format*>(data);
    return true;
  }
  return false;
}

void videoRefresh(const void* data, unsigned width, unsigned height, size_t pitch) {
  ++frontend.frames;
  frontend.width = width;
  frontend.height = height;
  frontend.pitch = pitch;
  frontend.pixels.assign(size_t(width) * height, 0);
  if (!data) return;
  for (unsigned y = 0; y < height; ++y)
    std::memcpy(&frontend.pixels[size_t(y) * width], static_cast<const uint8_t*>(data) + y * pitch,
                width * sizeof(uint32_t));
}

size_t audioBatch(const int16_t*, size_t frames) {
  frontend.audioFrames += frames;
  return frames;
}
void audioSample(int16_t, int16_t) {}
void inputPoll() { ++frontend.polls; }
int16_t inputState(unsigned, unsigned, unsigned, unsigned) { return 0; }

// The core's entry points, once: X(name) for each.
#define CGVK_CORE_FUNCTIONS(X) \
  X(retro_api_version) \
  X(retro_set_environment) \
  X(retro_set_video_refresh) \
  X(retro_set_audio_sample) \
  X(retro_set_audio_sample_batch) \
  X(retro_set_input_poll) \
  X(retro_set_input_state) \
  X(retro_init) \
  X(retro_deinit) \
  X(retro_get_system_info) \
  X(retro_get_system_av_info) \
  X(retro_load_game) \
  X(retro_unload_game) \
  X(retro_run)

struct Core {
  void* handle = nullptr;
#define CORE_FUNCTION(name) decltype(&::name) name = nullptr;
  CGVK_CORE_FUNCTIONS(CORE_FUNCTION)
#undef CORE_FUNCTION
};

class TestImageCore : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir.ok());
    core.handle = dlopen(CGVK_TESTIMAGE_CORE, RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(core.handle, nullptr) << dlerror();
#define CORE_FUNCTION(name)                                                          \
  core.name = reinterpret_cast<decltype(core.name)>(dlsym(core.handle, #name));     \
  ASSERT_NE(core.name, nullptr) << #name;
    CGVK_CORE_FUNCTIONS(CORE_FUNCTION)
#undef CORE_FUNCTION
    frontend = Frontend{};
    core.retro_set_environment(environment);
    core.retro_set_video_refresh(videoRefresh);
    core.retro_set_audio_sample(audioSample);
    core.retro_set_audio_sample_batch(audioBatch);
    core.retro_set_input_poll(inputPoll);
    core.retro_set_input_state(inputState);
    core.retro_init();
    initialized = true;
  }
  void TearDown() override {
    if (initialized) core.retro_deinit();
    if (core.handle) dlclose(core.handle);
  }

  // A 7x5 RGBA picture, every pixel different, alpha varying (the core drops it).
  std::string writeTestPng(std::vector<uint8_t>& rgba) {
    rgba.clear();
    for (unsigned y = 0; y < 5; ++y)
      for (unsigned x = 0; x < 7; ++x)
        rgba.insert(rgba.end(), {uint8_t(x * 40 + 3), uint8_t(y * 60 + 1), uint8_t(x * 7 + y * 31), uint8_t(x * 36)});
    png_image png;
    std::memset(&png, 0, sizeof(png));
    png.version = PNG_IMAGE_VERSION;
    png.width = 7;
    png.height = 5;
    png.format = PNG_FORMAT_RGBA;
    std::string path = dir.path("content.png");
    EXPECT_TRUE(png_image_write_to_file(&png, path.c_str(), 0, rgba.data(), 0, nullptr)) << png.message;
    return path;
  }

  bool load(const std::string& path) {
    retro_game_info game{};
    game.path = path.c_str();
    return core.retro_load_game(&game);
  }

  test::ScratchDir dir;
  Core core;
  bool initialized = false;
};

TEST_F(TestImageCore, DescribesItself) {
  EXPECT_EQ(core.retro_api_version(), unsigned(RETRO_API_VERSION));
  retro_system_info info{};
  core.retro_get_system_info(&info);
  ASSERT_NE(info.valid_extensions, nullptr);
  EXPECT_STREQ(info.valid_extensions, "png");
  EXPECT_TRUE(info.need_fullpath);
  ASSERT_NE(info.library_name, nullptr);
  EXPECT_GT(std::strlen(info.library_name), 0u);
}

TEST_F(TestImageCore, EveryFrameIsThePngUnchanged) {
  std::vector<uint8_t> rgba;
  ASSERT_TRUE(load(writeTestPng(rgba)));
  EXPECT_TRUE(frontend.pixelFormatSet);
  EXPECT_EQ(frontend.pixelFormat, RETRO_PIXEL_FORMAT_XRGB8888);

  retro_system_av_info av{};
  core.retro_get_system_av_info(&av);
  EXPECT_EQ(av.geometry.base_width, 7u);
  EXPECT_EQ(av.geometry.base_height, 5u);
  EXPECT_EQ(av.geometry.max_width, 7u);
  EXPECT_EQ(av.geometry.max_height, 5u);
  EXPECT_FLOAT_EQ(av.geometry.aspect_ratio, 7.0f / 5.0f);
  EXPECT_DOUBLE_EQ(av.timing.fps, 60.0);
  EXPECT_GT(av.timing.sample_rate, 0.0);

  std::vector<uint32_t> first;
  for (int frame = 1; frame <= 3; ++frame) {
    core.retro_run();
    ASSERT_EQ(frontend.frames, frame);
    ASSERT_EQ(frontend.width, 7u);
    ASSERT_EQ(frontend.height, 5u);
    ASSERT_GE(frontend.pitch, 7 * sizeof(uint32_t));
    for (unsigned y = 0; y < 5; ++y) {
      for (unsigned x = 0; x < 7; ++x) {
        const uint8_t* p = &rgba[(y * 7 + x) * 4];
        uint32_t expected = uint32_t(p[0]) << 16 | uint32_t(p[1]) << 8 | p[2];
        EXPECT_EQ(frontend.pixels[y * 7 + x] & 0xffffffu, expected) << "frame " << frame << " pixel " << x << "," << y;
      }
    }
    if (frame == 1) first = frontend.pixels;
    EXPECT_EQ(frontend.pixels, first) << "frame " << frame << " differs from frame 1";
  }
  EXPECT_EQ(frontend.polls, 3);
  // Audio keeps pace with 60 frames a second.
  EXPECT_EQ(frontend.audioFrames, 3 * size_t(av.timing.sample_rate / 60.0));
  core.retro_unload_game();
}

TEST_F(TestImageCore, ASecondGameReplacesTheFirst) {
  std::vector<uint8_t> rgba;
  ASSERT_TRUE(load(writeTestPng(rgba)));
  RgbImage small = solidImage(2, 3, 9, 8, 7);
  std::string error, path = dir.path("small.png");
  ASSERT_TRUE(writePng(path, small, error)) << error;
  core.retro_unload_game();
  ASSERT_TRUE(load(path));
  core.retro_run();
  EXPECT_EQ(frontend.width, 2u);
  EXPECT_EQ(frontend.height, 3u);
  for (uint32_t pixel : frontend.pixels) EXPECT_EQ(pixel & 0xffffffu, 0x090807u);
  core.retro_unload_game();
}

TEST_F(TestImageCore, RefusesWhatIsNotAPng) {
  EXPECT_FALSE(core.retro_load_game(nullptr));
  EXPECT_FALSE(load(dir.path("missing.png")));
  std::string text = dir.path("text.png");
  ASSERT_EQ(test::runProgram("echo not a picture > " + text).status, 0);
  EXPECT_FALSE(load(text));
}

}  // namespace
}  // namespace cgvk::retroarch
