#include "engine/media/contact_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "stb_easy_font.h"

namespace intent::engine {

std::vector<int> contactSheetFrames(int first, int last, int count) {
  std::vector<int> frames;
  if (last < first || count <= 0) return frames;
  const int available = last - first + 1;
  count = std::min(count, available);
  for (int i = 0; i < count; ++i) {
    const double t = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
    const int frame = first + static_cast<int>(std::lround(t * (last - first)));
    if (frames.empty() || frame > frames.back()) frames.push_back(frame);
  }
  return frames;
}

Image resizeImage(const Image& image, int width, int height) {
  Image out(width, height);
  for (int y = 0; y < height; ++y) {
    // Source rows [y0, y1) and columns [x0, x1) average into one pixel (at least one each).
    const int y0 = y * image.height / height;
    const int y1 = std::max(y0 + 1, (y + 1) * image.height / height);
    for (int x = 0; x < width; ++x) {
      const int x0 = x * image.width / width;
      const int x1 = std::max(x0 + 1, (x + 1) * image.width / width);
      unsigned sum[3] = {0, 0, 0};
      for (int sy = y0; sy < y1; ++sy)
        for (int sx = x0; sx < x1; ++sx) {
          const std::uint8_t* p = image.pixel(sx, sy);
          for (int k = 0; k < 3; ++k) sum[k] += p[k];
        }
      const unsigned n = static_cast<unsigned>((y1 - y0) * (x1 - x0));
      std::uint8_t* o = out.pixel(x, y);
      for (int k = 0; k < 3; ++k) o[k] = static_cast<std::uint8_t>((sum[k] + n / 2) / n);
    }
  }
  return out;
}

int contactSheetTileHeight(const ContactSheetLayout& layout, int frame_width, int frame_height) {
  return std::max(1, static_cast<int>(std::lround(static_cast<double>(layout.tile_width) *
                                                  frame_height / frame_width)));
}

TileOrigin contactSheetTile(const ContactSheetLayout& layout, int index, int tile_height) {
  const int column = index % layout.columns, row = index / layout.columns;
  return {layout.margin + column * (layout.tile_width + layout.margin),
          layout.margin + row * (tile_height + layout.label_height + layout.margin)};
}

void drawText(Image& image, int x, int y, const std::string& text, int scale,
              const std::uint8_t rgb[3]) {
  // stb_easy_font emits quads: 4 vertices of (x, y, z, colour) = 16 bytes each.
  std::vector<char> buffer(text.size() * 270 + 64);
  std::string copy = text;
  const int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer.data(),
                                        static_cast<int>(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    const float* v = reinterpret_cast<const float*>(buffer.data() + q * 64);
    float min_x = v[0], max_x = v[0], min_y = v[1], max_y = v[1];
    for (int k = 1; k < 4; ++k) {
      min_x = std::min(min_x, v[4 * k]);
      max_x = std::max(max_x, v[4 * k]);
      min_y = std::min(min_y, v[4 * k + 1]);
      max_y = std::max(max_y, v[4 * k + 1]);
    }
    const int x0 = std::max(0, x + static_cast<int>(min_x) * scale);
    const int x1 = std::min(image.width, x + static_cast<int>(max_x) * scale);
    const int y0 = std::max(0, y + static_cast<int>(min_y) * scale);
    const int y1 = std::min(image.height, y + static_cast<int>(max_y) * scale);
    for (int py = y0; py < y1; ++py)
      for (int px = x0; px < x1; ++px) std::copy(rgb, rgb + 3, image.pixel(px, py));
  }
}

Image composeContactSheet(const std::vector<ContactSheetEntry>& entries,
                          const ContactSheetLayout& layout) {
  if (entries.empty()) throw std::invalid_argument("a contact sheet needs at least one frame");
  if (layout.columns <= 0 || layout.tile_width <= 0)
    throw std::invalid_argument("contact sheet: columns and tile width must be positive");
  const int frame_width = entries[0].image.width, frame_height = entries[0].image.height;
  const int tile_height = contactSheetTileHeight(layout, frame_width, frame_height);
  const int count = static_cast<int>(entries.size());
  const int columns = std::min(layout.columns, count);
  const int rows = (count + layout.columns - 1) / layout.columns;
  Image sheet(layout.margin + columns * (layout.tile_width + layout.margin),
              layout.margin + rows * (tile_height + layout.label_height + layout.margin));
  std::fill(sheet.rgb.begin(), sheet.rgb.end(), std::uint8_t{32});
  const std::uint8_t white[3] = {235, 235, 235};
  for (int i = 0; i < count; ++i) {
    const Image& frame = entries[static_cast<size_t>(i)].image;
    if (frame.width != frame_width || frame.height != frame_height)
      throw std::invalid_argument("contact sheet: frames differ in size");
    const Image thumb = resizeImage(frame, layout.tile_width, tile_height);
    const TileOrigin at = contactSheetTile(layout, i, tile_height);
    for (int y = 0; y < tile_height; ++y)
      std::copy(thumb.pixel(0, y), thumb.pixel(0, y) + 3 * layout.tile_width,
                sheet.pixel(at.x, at.y + y));
    const std::string label = std::to_string(entries[static_cast<size_t>(i)].frame);
    // stb_easy_font's glyphs are ~7 px tall; centre the label in its strip.
    const int text_top = at.y + tile_height + (layout.label_height - 7 * layout.label_scale) / 2;
    drawText(sheet, at.x + 2, text_top, label, layout.label_scale, white);
  }
  return sheet;
}

}  // namespace intent::engine
