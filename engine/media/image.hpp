#pragma once
// An 8-bit RGB image, rows top-first, sRGB-encoded: what the renderer reads back and what
// PNG files hold.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace intent::engine {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, 0) {}
  std::uint8_t* pixel(int x, int y) { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgb[(static_cast<size_t>(y) * width + x) * 3];
  }
};

// PNG compression effort. kFast (SUB filter, libdeflate level 2) is ~9 ms of CPU at 720p here;
// kSmall (libspng, zlib level 6, adaptive filters) is ~10x slower for ~10% smaller files.
enum class PngEffort { kFast, kSmall };

// Encodes `image` as PNG bytes (kFast: libdeflate; kSmall: libspng). Throws std::runtime_error on encoder failure.
std::vector<std::uint8_t> encodePng(const Image& image, PngEffort effort = PngEffort::kFast);

// encodePng + writeFileAtomically (engine/media/atomic_file.hpp).
void writePng(const std::filesystem::path& path, const Image& image,
              PngEffort effort = PngEffort::kFast);

// Reads a PNG (or any format stb_image reads) as RGB. Throws std::runtime_error.
Image readImage(const std::filesystem::path& path);

// True when `path` is a complete, decodable PNG of `width` x `height` (decodes it fully;
// used by --resume to decide which frames are done).
bool isCompleteImage(const std::filesystem::path& path, int width, int height);

}  // namespace intent::engine
