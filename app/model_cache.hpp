#pragma once
// Each model file of a run read once (issue 13: "each asset is read once per run"). The task
// compiler reads the models it measures (support tops, sizes) through the Shot's cache, and
// loadShot, the renderer and the exporter take theirs from the same cache, so a run imports
// every file once. Single-threaded: the compile and load steps run on one thread.

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "app/diagnostic.hpp"
#include "engine/assets/model.hpp"

namespace intent::app {

class ModelCache {
 public:
  // The model of `file` imported at `scale` (the script's scale/units, issue 15): read on the
  // first request, shared after. A file used at two scales is two models. Import errors
  // become InputError at `where`.
  std::shared_ptr<const engine::Model> load(const std::filesystem::path& file,
                                            const SourceLocation& where,
                                            const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());
  // The model already read for (file, scale), or nullptr.
  std::shared_ptr<const engine::Model> find(const std::filesystem::path& file,
                                            const Eigen::Vector3d& scale = Eigen::Vector3d::Ones())
      const;
  // Model files read from disk so far.
  int count() const { return static_cast<int>(models_.size()); }

 private:
  static std::string key(const std::filesystem::path& file, const Eigen::Vector3d& scale);
  std::map<std::string, std::shared_ptr<const engine::Model>> models_;
};

}  // namespace intent::app
