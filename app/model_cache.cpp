#include "app/model_cache.hpp"

#include <sstream>

namespace intent::app {

std::string ModelCache::key(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  std::ostringstream text;
  text.precision(17);
  text << file.lexically_normal().string() << '|' << scale.x() << ',' << scale.y() << ','
       << scale.z();
  return text.str();
}

std::shared_ptr<const engine::Model> ModelCache::load(const std::filesystem::path& file,
                                                      const SourceLocation& where,
                                                      const Eigen::Vector3d& scale) {
  const std::string k = key(file, scale);
  if (const auto it = models_.find(k); it != models_.end()) return it->second;
  try {
    engine::ImportOptions options;
    options.scale = scale.cast<float>();
    auto model = std::make_shared<const engine::Model>(engine::loadModel(file, options));
    models_[k] = model;
    return model;
  } catch (const engine::AssetError& e) {
    throw InputError(where, e.what());
  }
}

std::shared_ptr<const engine::Model> ModelCache::find(const std::filesystem::path& file,
                                                      const Eigen::Vector3d& scale) const {
  const auto it = models_.find(key(file, scale));
  return it == models_.end() ? nullptr : it->second;
}

}  // namespace intent::app
