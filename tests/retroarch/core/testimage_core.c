/* A libretro core that shows one PNG image, unchanged, every frame.
 *
 * The content is a PNG file (need_fullpath: the frontend passes its path).
 * Each retro_run sends the whole image as XRGB8888 at the image's own size;
 * nothing depends on time or on the frame number, so every frame is the same
 * picture. Alpha is dropped (XRGB has none). Audio is silence. */
#include <libretro.h>
#include <png.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CORE_FPS 60.0
#define CORE_SAMPLE_RATE 48000.0
#define CORE_AUDIO_FRAMES 800 /* CORE_SAMPLE_RATE / CORE_FPS */

static retro_environment_t environ_cb;
static retro_video_refresh_t video_cb;
static retro_audio_sample_batch_t audio_batch_cb;
static retro_input_poll_t input_poll_cb;
static retro_log_printf_t log_cb;

static uint32_t *pixels;      /* 0x00RRGGBB, row-major, top row first */
static unsigned image_width;
static unsigned image_height;
static int16_t silence[CORE_AUDIO_FRAMES * 2];

static void core_log(enum retro_log_level level, const char *message)
{
   if (log_cb)
      log_cb(level, "[cgvk_testimage] %s\n", message);
   else
      fprintf(stderr, "[cgvk_testimage] %s\n", message);
}

/* Reads `path` into `pixels`; 0 on success. */
static int load_png(const char *path)
{
   png_image image;
   memset(&image, 0, sizeof(image));
   image.version = PNG_IMAGE_VERSION;
   if (!png_image_begin_read_from_file(&image, path))
   {
      core_log(RETRO_LOG_ERROR, image.message);
      return -1;
   }
   /* Read as RGBA and drop the alpha: reading as RGB would composite. */
   image.format = PNG_FORMAT_RGBA;
   size_t size = PNG_IMAGE_SIZE(image);
   unsigned char *rgba = (unsigned char *)malloc(size);
   uint32_t *out = (uint32_t *)malloc((size_t)image.width * image.height * sizeof(uint32_t));
   if (!rgba || !out || !png_image_finish_read(&image, NULL, rgba, 0, NULL))
   {
      core_log(RETRO_LOG_ERROR, rgba && out ? image.message : "out of memory");
      png_image_free(&image);
      free(rgba);
      free(out);
      return -1;
   }
   for (size_t i = 0; i < (size_t)image.width * image.height; i++)
      out[i] = ((uint32_t)rgba[4 * i] << 16) | ((uint32_t)rgba[4 * i + 1] << 8) | rgba[4 * i + 2];
   free(rgba);
   free(pixels);
   pixels = out;
   image_width = image.width;
   image_height = image.height;
   return 0;
}

RETRO_API unsigned retro_api_version(void) { return RETRO_API_VERSION; }

RETRO_API void retro_set_environment(retro_environment_t cb)
{
   environ_cb = cb;
   bool no_game = false;
   cb(RETRO_ENVIRONMENT_SET_SUPPORT_NO_GAME, &no_game);
   struct retro_log_callback logging;
   if (cb(RETRO_ENVIRONMENT_GET_LOG_INTERFACE, &logging))
      log_cb = logging.log;
}

RETRO_API void retro_set_video_refresh(retro_video_refresh_t cb) { video_cb = cb; }
RETRO_API void retro_set_audio_sample(retro_audio_sample_t cb) { (void)cb; }
RETRO_API void retro_set_audio_sample_batch(retro_audio_sample_batch_t cb) { audio_batch_cb = cb; }
RETRO_API void retro_set_input_poll(retro_input_poll_t cb) { input_poll_cb = cb; }
RETRO_API void retro_set_input_state(retro_input_state_t cb) { (void)cb; }

RETRO_API void retro_init(void) {}

RETRO_API void retro_deinit(void)
{
   free(pixels);
   pixels = NULL;
   image_width = image_height = 0;
}

RETRO_API void retro_get_system_info(struct retro_system_info *info)
{
   memset(info, 0, sizeof(*info));
   info->library_name = "cgvk test image";
   info->library_version = "1.0";
   info->valid_extensions = "png";
   info->need_fullpath = true;
   info->block_extract = true;
}

RETRO_API void retro_get_system_av_info(struct retro_system_av_info *info)
{
   memset(info, 0, sizeof(*info));
   info->geometry.base_width = image_width;
   info->geometry.base_height = image_height;
   info->geometry.max_width = image_width;
   info->geometry.max_height = image_height;
   info->geometry.aspect_ratio = image_height ? (float)image_width / (float)image_height : 0.0f;
   info->timing.fps = CORE_FPS;
   info->timing.sample_rate = CORE_SAMPLE_RATE;
}

RETRO_API void retro_set_controller_port_device(unsigned port, unsigned device)
{
   (void)port;
   (void)device;
}

RETRO_API void retro_reset(void) {}

RETRO_API void retro_run(void)
{
   if (input_poll_cb)
      input_poll_cb();
   if (video_cb)
      video_cb(pixels, image_width, image_height, image_width * sizeof(uint32_t));
   if (audio_batch_cb)
      audio_batch_cb(silence, CORE_AUDIO_FRAMES);
}

RETRO_API size_t retro_serialize_size(void) { return 0; }
RETRO_API bool retro_serialize(void *data, size_t size) { (void)data; (void)size; return false; }
RETRO_API bool retro_unserialize(const void *data, size_t size) { (void)data; (void)size; return false; }
RETRO_API void retro_cheat_reset(void) {}
RETRO_API void retro_cheat_set(unsigned index, bool enabled, const char *code)
{
   (void)index;
   (void)enabled;
   (void)code;
}

RETRO_API bool retro_load_game(const struct retro_game_info *game)
{
   if (!game || !game->path)
   {
      core_log(RETRO_LOG_ERROR, "no content: give a PNG file");
      return false;
   }
   enum retro_pixel_format format = RETRO_PIXEL_FORMAT_XRGB8888;
   if (!environ_cb || !environ_cb(RETRO_ENVIRONMENT_SET_PIXEL_FORMAT, &format))
   {
      core_log(RETRO_LOG_ERROR, "the frontend does not take XRGB8888");
      return false;
   }
   return load_png(game->path) == 0;
}

RETRO_API bool retro_load_game_special(unsigned type, const struct retro_game_info *info, size_t num)
{
   (void)type;
   (void)info;
   (void)num;
   return false;
}

RETRO_API void retro_unload_game(void)
{
   free(pixels);
   pixels = NULL;
   image_width = image_height = 0;
}

RETRO_API unsigned retro_get_region(void) { return RETRO_REGION_NTSC; }
RETRO_API void *retro_get_memory_data(unsigned id) { (void)id; return NULL; }
RETRO_API size_t retro_get_memory_size(unsigned id) { (void)id; return 0; }
