#include "engine/media/image.hpp"

#include "engine/media/atomic_file.hpp"

#include <libdeflate.h>
#include <spng.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "stb_image.h"

namespace intent::engine {

namespace {

void putBigEndian(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// One PNG chunk: length, type, data, CRC-32 of type + data.
void putChunk(std::vector<std::uint8_t>& out, const char type[4], const std::uint8_t* data,
              size_t size) {
  putBigEndian(out, static_cast<std::uint32_t>(size));
  const size_t at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  putBigEndian(out, static_cast<std::uint32_t>(libdeflate_crc32(0, out.data() + at, size + 4)));
}

// PngEffort::kFast: SUB-filtered rows, the zlib stream by libdeflate at level 2 - measured on a
// 1280x720 frame (thread CPU time, this machine): 9.4 ms and 300 KB against libspng's zlib
// level 1 (the former kFast) 13.8 ms and 373 KB. libspng cannot take another deflate, so the
// four chunks are written here (PNG spec: IHDR, sRGB, IDAT, IEND).
std::vector<std::uint8_t> encodePngFast(const Image& image) {
  const size_t stride = static_cast<size_t>(image.width) * 3;
  std::vector<std::uint8_t> filtered((stride + 1) * static_cast<size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = image.rgb.data() + static_cast<size_t>(y) * stride;
    std::uint8_t* out = filtered.data() + static_cast<size_t>(y) * (stride + 1);
    out[0] = 1;  // SUB: each byte minus the same channel of the pixel to its left
    for (size_t x = 0; x < 3 && x < stride; ++x) out[1 + x] = row[x];
    for (size_t x = 3; x < stride; ++x) out[1 + x] = static_cast<std::uint8_t>(row[x] - row[x - 3]);
  }
  std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> compressor(
      libdeflate_alloc_compressor(2), libdeflate_free_compressor);
  if (!compressor) throw std::runtime_error("encodePng: out of memory");
  std::vector<std::uint8_t> zlib(libdeflate_zlib_compress_bound(compressor.get(), filtered.size()));
  const size_t zlib_size = libdeflate_zlib_compress(compressor.get(), filtered.data(),
                                                    filtered.size(), zlib.data(), zlib.size());
  if (zlib_size == 0) throw std::runtime_error("encodePng: deflate failed");
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  png.reserve(zlib_size + 128);
  std::vector<std::uint8_t> ihdr;
  putBigEndian(ihdr, static_cast<std::uint32_t>(image.width));
  putBigEndian(ihdr, static_cast<std::uint32_t>(image.height));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8 bits, truecolour, deflate, adaptive, no interlace
  putChunk(png, "IHDR", ihdr.data(), ihdr.size());
  const std::uint8_t srgb = 0;  // rendering intent: perceptual
  putChunk(png, "sRGB", &srgb, 1);
  putChunk(png, "IDAT", zlib.data(), zlib_size);
  putChunk(png, "IEND", nullptr, 0);
  return png;
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image, PngEffort effort) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != size_t(image.width) * image.height * 3)
    throw std::runtime_error("encodePng: image has no pixels or a wrong buffer size");
  if (effort == PngEffort::kFast) return encodePngFast(image);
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
