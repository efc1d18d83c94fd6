#pragma once
// Runs tests/export/blender_positions.py in headless Blender and reads its positions back.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "tests/export/export_tools.hpp"

namespace intent {

inline const std::vector<int> kFrames = {1, 10, 15, 25, 35, 48};  // Intent frames (1-based)

// Runs blender_positions.py; returns name -> per-frame positions, or fails.
inline std::map<std::string, std::vector<Eigen::Vector3d>> blenderPositions(
    const std::string& file, const std::vector<int>& blender_frames, const std::string& names,
    std::string& output) {
  std::string frames;
  for (int f : blender_frames) frames += (frames.empty() ? "" : ",") + std::to_string(f);
  const int status =
      testing::runCommand("blender -b --factory-startup --python-exit-code 1 --python " +
                              testing::quoted(INTENT_TEST_DIR "/export/blender_positions.py") +
                              " -- " + testing::quoted(file) + " 24 " + frames + " " + names,
                          output);
  EXPECT_EQ(status, 0) << output;
  std::map<std::string, std::vector<Eigen::Vector3d>> out;
  // "frame": {"name": [x, y, z], ...} - read in frame order.
  for (int f : blender_frames) {
    const std::regex block("\"" + std::to_string(f) + "\": \\{([^}]*)\\}");
    std::smatch m;
    if (!std::regex_search(output, m, block)) {
      ADD_FAILURE() << "no positions for Blender frame " << f << " in:\n" << output;
      continue;
    }
    const std::string body = m[1];
    const std::regex entry("\"([^\"]+)\": \\[([-0-9.e]+), ([-0-9.e]+), ([-0-9.e]+)\\]");
    for (auto it = std::sregex_iterator(body.begin(), body.end(), entry);
         it != std::sregex_iterator(); ++it)
      out[(*it)[1]].emplace_back(std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4]));
  }
  return out;
}

}  // namespace intent
