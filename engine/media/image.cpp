#include "engine/media/image.hpp"

#include "engine/media/atomic_file.hpp"

#include <spng.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "stb_image.h"

namespace intent::engine {

std::vector<std::uint8_t> encodePng(const Image& image, PngEffort effort) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != size_t(image.width) * image.height * 3)
    throw std::runtime_error("encodePng: image has no pixels or a wrong buffer size");
  std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(SPNG_CTX_ENCODER),
                                                          spng_ctx_free);
  if (!ctx) throw std::runtime_error("encodePng: out of memory");
  spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  if (effort == PngEffort::kFast) {
    spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, 1);
    spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_SUB);
  } else {
    spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, 6);
  }
  spng_ihdr ihdr{};
  ihdr.width = static_cast<uint32_t>(image.width);
  ihdr.height = static_cast<uint32_t>(image.height);
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR;
  spng_set_ihdr(ctx.get(), &ihdr);
  spng_set_srgb(ctx.get(), 0);  // sRGB chunk, rendering intent 0 = perceptual
  int error = spng_encode_image(ctx.get(), image.rgb.data(), image.rgb.size(), SPNG_FMT_PNG,
                                SPNG_ENCODE_FINALIZE);
  if (error != 0) throw std::runtime_error(std::string("encodePng: ") + spng_strerror(error));
  size_t size = 0;
  void* data = spng_get_png_buffer(ctx.get(), &size, &error);
  if (data == nullptr) throw std::runtime_error(std::string("encodePng: ") + spng_strerror(error));
  std::vector<std::uint8_t> bytes(static_cast<std::uint8_t*>(data),
                                  static_cast<std::uint8_t*>(data) + size);
  std::free(data);
  return bytes;
}

void writePng(const std::filesystem::path& path, const Image& image, PngEffort effort) {
  const std::vector<std::uint8_t> bytes = encodePng(image, effort);
  writeFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Image readImage(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load(path.string().c_str(), &w, &h, &channels, 3);
  if (pixels == nullptr)
    throw std::runtime_error("cannot read image " + path.string() + ": " + stbi_failure_reason());
  Image image(w, h);
  std::copy(pixels, pixels + image.rgb.size(), image.rgb.begin());
  stbi_image_free(pixels);
  return image;
}

bool isCompleteImage(const std::filesystem::path& path, int width, int height) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load(path.string().c_str(), &w, &h, &channels, 3);
  if (pixels == nullptr) return false;
  stbi_image_free(pixels);
  return w == width && h == height;
}

}  // namespace intent::engine
