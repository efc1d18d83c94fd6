// Contact sheet layout and labels without a renderer: tile positions, the grid's size over
// several rows, evenly spaced frame choice, and frame numbers drawn legibly (each label's
// pixels differ from every other's).

#include "engine/media/contact_sheet.hpp"

#include <gtest/gtest.h>

#include <set>

namespace intent::engine {
namespace {

Image flat(int w, int h, std::uint8_t value) {
  Image image(w, h);
  for (auto& v : image.rgb) v = value;
  return image;
}

TEST(ContactSheet, FramesAreEvenlySpacedAndIncludeBothEnds) {
  EXPECT_EQ(contactSheetFrames(1, 240, 4), (std::vector<int>{1, 81, 160, 240}));
  EXPECT_EQ(contactSheetFrames(5, 5, 12), (std::vector<int>{5}));
  EXPECT_EQ(contactSheetFrames(1, 3, 12), (std::vector<int>{1, 2, 3}));  // fewer frames than tiles
  EXPECT_TRUE(contactSheetFrames(3, 2, 4).empty());
}

TEST(ContactSheet, GridSizeAndTilePlacement) {
  ContactSheetLayout layout;
  layout.columns = 3;
  layout.tile_width = 40;
  std::vector<ContactSheetEntry> entries;
  for (int i = 0; i < 5; ++i)
    entries.push_back({i + 1, flat(80, 40, static_cast<std::uint8_t>(50 + 40 * i))});
  const Image sheet = composeContactSheet(entries, layout);
  const int tile_h = contactSheetTileHeight(layout, 80, 40);
  EXPECT_EQ(tile_h, 20);
  EXPECT_EQ(sheet.width, 8 + 3 * (40 + 8));
  EXPECT_EQ(sheet.height, 8 + 2 * (20 + 22 + 8));  // 5 tiles: two rows
  for (int i = 0; i < 5; ++i) {
    const TileOrigin at = contactSheetTile(layout, i, tile_h);
    EXPECT_EQ(at.x, 8 + (i % 3) * 48);
    EXPECT_EQ(at.y, 8 + (i / 3) * 50);
    // The whole tile is its frame's grey; the margin just outside it is the background.
    EXPECT_EQ(sheet.pixel(at.x, at.y)[0], 50 + 40 * i);
    EXPECT_EQ(sheet.pixel(at.x + 39, at.y + 19)[0], 50 + 40 * i);
    EXPECT_EQ(sheet.pixel(at.x - 1, at.y)[0], 32);
  }
}

TEST(ContactSheet, LabelsAreDrawnAndDistinct) {
  ContactSheetLayout layout;
  layout.columns = 4;
  layout.tile_width = 64;
  std::vector<ContactSheetEntry> entries;
  for (int frame : {1, 7, 48, 240}) entries.push_back({frame, flat(64, 36, 0)});
  const Image sheet = composeContactSheet(entries, layout);
  const int tile_h = contactSheetTileHeight(layout, 64, 36);
  std::set<std::vector<std::uint8_t>> labels;
  for (int i = 0; i < 4; ++i) {
    const TileOrigin at = contactSheetTile(layout, i, tile_h);
    std::vector<std::uint8_t> strip;
    int lit = 0;
    for (int y = at.y + tile_h; y < at.y + tile_h + layout.label_height; ++y)
      for (int x = at.x; x < at.x + layout.tile_width; ++x) {
        strip.push_back(sheet.pixel(x, y)[0]);
        lit += sheet.pixel(x, y)[0] > 200;
      }
    EXPECT_GT(lit, 20) << "label of tile " << i << " is empty";
    labels.insert(strip);
  }
  EXPECT_EQ(labels.size(), 4u);
}

TEST(ContactSheet, ResizeAveragesAreas) {
  Image checker(4, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x)
      for (int k = 0; k < 3; ++k) checker.pixel(x, y)[k] = (x + y) % 2 ? 200 : 100;
  const Image half = resizeImage(checker, 2, 1);
  EXPECT_EQ(half.pixel(0, 0)[0], 150);
  EXPECT_EQ(half.pixel(1, 0)[2], 150);
}

}  // namespace
}  // namespace intent::engine
