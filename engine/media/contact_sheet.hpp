#pragma once
// A contact sheet: evenly spaced frames of a shot as a labelled grid of thumbnails, the way
// the paper's Fig. 1 shows a plan. Labels (the frame numbers) are drawn with stb_easy_font's
// built-in bitmap glyphs, scaled by whole pixels. Plain functions on engine::Image.

#include <string>
#include <vector>

#include "engine/media/image.hpp"

namespace intent::engine {

// Where each thumbnail and label goes (all in pixels).
struct ContactSheetLayout {
  int columns = 4;        // thumbnails per row
  int tile_width = 320;   // thumbnail width; the height keeps the frames' aspect
  int margin = 8;         // around and between tiles
  int label_height = 22;  // strip under each thumbnail for its label
  int label_scale = 2;    // glyph pixels per font pixel
};

// One thumbnail to place: the frame's number (the label) and its image.
struct ContactSheetEntry {
  int frame = 0;
  Image image;
};

// `count` frame numbers evenly spaced over [first, last], both ends included, ascending and
// distinct (fewer when the range holds fewer frames).
std::vector<int> contactSheetFrames(int first, int last, int count);

// Area-averaged downscale (or nearest-neighbour upscale) of `image` to `width` x `height`.
Image resizeImage(const Image& image, int width, int height);

// Thumbnail height for frames of `frame_width` x `frame_height` under `layout`.
int contactSheetTileHeight(const ContactSheetLayout& layout, int frame_width, int frame_height);

// Top-left pixel of tile `index` (row-major) of a sheet.
struct TileOrigin {
  int x = 0, y = 0;
};
TileOrigin contactSheetTile(const ContactSheetLayout& layout, int index, int tile_height);

// The sheet: tiles in row-major order on a dark background, each labelled with its frame
// number below it. Every entry's image must have the same size.
Image composeContactSheet(const std::vector<ContactSheetEntry>& entries,
                          const ContactSheetLayout& layout = {});

// Draws `text` in `rgb` with its top-left corner at (x, y), clipped to the image.
void drawText(Image& image, int x, int y, const std::string& text, int scale,
              const std::uint8_t rgb[3]);

}  // namespace intent::engine
