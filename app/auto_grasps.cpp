#include "app/auto_grasps.hpp"

#include <openssl/evp.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include "app/grasp_set_reader.hpp"
#include "app/grasps_command.hpp"
#include "app/model_cache.hpp"
#include "app/rig_file.hpp"
#include "app/shot.hpp"
#include "app/urdf.hpp"
#include "engine/media/atomic_file.hpp"

namespace intent::app {

namespace fs = std::filesystem;

namespace {

// What the key is computed over: a byte stream of tagged values. Doubles are hashed by their
// bit patterns (the same model read twice gives the same bits; any change of geometry changes
// them), strings with their lengths, so no two different inputs give the same stream.
class KeyStream {
 public:
  KeyStream() : ctx_(EVP_MD_CTX_new()) {
    if (!ctx_ || EVP_DigestInit_ex(ctx_, EVP_sha256(), nullptr) != 1)
      throw std::runtime_error("SHA-256 is not available (OpenSSL)");
  }
  ~KeyStream() { EVP_MD_CTX_free(ctx_); }
  KeyStream(const KeyStream&) = delete;
  KeyStream& operator=(const KeyStream&) = delete;

  void bytes(const void* data, std::size_t n) { EVP_DigestUpdate(ctx_, data, n); }
  void integer(std::int64_t v) { bytes(&v, sizeof v); }
  void real(double v) {
    if (v == 0) v = 0;  // -0 and 0 are the same length
    bytes(&v, sizeof v);
  }
  void text(const std::string& s) {
    integer(static_cast<std::int64_t>(s.size()));
    bytes(s.data(), s.size());
  }
  void vec(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) real(v[i]);
  }
  void pose(const Eigen::Isometry3d& t) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) real(t.matrix()(r, c));
  }
  void mesh(const planner::TriangleMesh& m) {
    integer(static_cast<std::int64_t>(m.vertices.size()));
    for (const auto& v : m.vertices) vec(v);
    integer(static_cast<std::int64_t>(m.triangles.size()));
    for (const auto& t : m.triangles)
      for (int i = 0; i < 3; ++i) integer(t[i]);
  }
  void posture(const planner::EffectorPosture& p) {
    integer(static_cast<std::int64_t>(p.size()));
    for (const auto& [k, v] : p) {
      text(k);
      real(v);
    }
  }
  void strings(const std::vector<std::string>& v) {
    integer(static_cast<std::int64_t>(v.size()));
    for (const auto& s : v) text(s);
  }
  void reals(const std::vector<double>& v) {
    integer(static_cast<std::int64_t>(v.size()));
    for (double x : v) real(x);
  }
  std::string hex() {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int n = 0;
    EVP_DigestFinal_ex(ctx_, digest, &n);
    static const char* const kDigits = "0123456789abcdef";
    std::string out;
    for (unsigned int i = 0; i < n; ++i) {
      out += kDigits[digest[i] >> 4];
      out += kDigits[digest[i] & 15];
    }
    return out;
  }

 private:
  EVP_MD_CTX* ctx_;
};

void hashEffector(KeyStream& k, const planner::GeneratorEffector& e) {
  k.integer(e.kind == planner::GeneratorEffector::Kind::kHand ? 1 : 2);
  const planner::EffectorModel& m = e.model;
  k.text(m.name);
  k.pose(m.root_from_effector);
  k.integer(static_cast<std::int64_t>(m.links.size()));
  for (const planner::EffectorLink& l : m.links) {
    k.text(l.name);
    k.integer(l.parent);
    k.pose(l.parent_from_link);
    k.integer(static_cast<std::int64_t>(l.dofs.size()));
    for (const planner::EffectorDof& d : l.dofs) {
      k.text(d.key);
      k.vec(d.axis);
      k.real(d.min_rad);
      k.real(d.max_rad);
      k.integer(d.prismatic);
    }
    k.integer(static_cast<std::int64_t>(l.capsules.size()));
    for (const planner::Capsule& c : l.capsules) {
      k.vec(c.a);
      k.vec(c.b);
      k.real(c.radius_m);
    }
    k.integer(l.mesh ? 1 : 0);
    if (l.mesh) k.mesh(l.mesh->mesh());
  }
  if (e.kind == planner::GeneratorEffector::Kind::kHand) {
    const planner::HandRoles& h = e.hand;
    k.text(h.palm);
    k.strings(h.thumb.links);
    k.strings(h.thumb.keys);
    k.integer(static_cast<std::int64_t>(h.fingers.size()));
    for (const auto& f : h.fingers) {
      k.strings(f.links);
      k.strings(f.keys);
    }
    k.vec(h.palm_point);
    k.vec(h.palm_normal);
    k.vec(h.finger_dir);
    k.posture(h.pinch);
    k.integer(static_cast<std::int64_t>(h.wrap_postures.size()));
    for (const auto& [d, name] : h.wrap_postures) {
      k.real(d);
      k.text(name);
    }
    k.text(h.palm_posture);
  } else {
    k.strings(e.gripper.finger_keys);
    k.strings(e.gripper.finger_links);
    k.reals(e.gripper.open);
    k.reals(e.gripper.closed);
  }
}

// The text of a cache entry, or empty when it cannot be read.
std::string readEntry(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  return in.bad() ? std::string() : text.str();
}

}  // namespace

fs::path graspCacheFolder() {
  // XDG Base Directory: a relative XDG_CACHE_HOME is invalid and ignored.
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg && fs::path(xdg).is_absolute())
    return fs::path(xdg) / "intent" / "grasps";
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / ".cache" / "intent" / "grasps";
  return {};
}

std::string graspCacheKey(const planner::TriangleMesh& object_mesh, double scale,
                          const std::vector<planner::GeneratorEffector>& effectors,
                          const planner::GraspGeneratorOptions& options) {
  KeyStream k;
  k.text("intent grasp set");
  k.integer(planner::kGraspGeneratorVersion);
  k.real(scale);
  k.mesh(object_mesh);  // vertices only: the name is not part of the geometry
  k.integer(static_cast<std::int64_t>(effectors.size()));
  for (const auto& e : effectors) hashEffector(k, e);
  // Every option the result depends on (threads do not change it).
  k.integer(static_cast<std::int64_t>(options.seed));
  k.integer(options.max_grasps);
  k.real(options.tolerance_m);
  k.real(options.friction);
  k.integer(options.surface_samples);
  k.real(options.density_kg_m3);
  k.integer(options.min_resisted);
  k.real(options.budget_scale);
  return k.hex();
}

std::vector<planner::GeneratorEffector> shotEffectors(const Shot& shot, ModelCache& cache,
                                                      std::vector<std::string>* skipped) {
  std::vector<planner::GeneratorEffector> out;
  std::set<std::string> names;
  auto add = [&](planner::GeneratorEffector e) {
    if (names.insert(e.model.name).second) out.push_back(std::move(e));
  };
  for (const ActorSpec& actor : shot.actors) {
    if (!actor.urdf.empty()) {
      const UrdfRobot robot = actor.robot ? *actor.robot : parseUrdfFile(actor.urdf.string());
      if (robotFingerJoints(robot).empty()) {
        if (skipped) skipped->push_back("robot '" + actor.name + "' has no gripper fingers");
        continue;
      }
      add(urdfGripperEffector(robot, cache));
      continue;
    }
    const auto rig_path = rigFileFor(actor.asset);
    if (!rig_path) {
      if (skipped)
        skipped->push_back("actor '" + actor.name + "' has no rig file beside " +
                           actor.asset.filename().string() + " (finger bones to grasp with)");
      continue;
    }
    const RigFile rig = scaledRigFile(readRigFile(*rig_path), actor.scale);
    for (const std::string& side : actor.arms) add(rigHandEffector(rig, side));
  }
  return out;
}

AutoGraspSet autoGraspSet(const planner::TriangleMesh& object_mesh, const std::string& object_name,
                          const std::string& asset_name, double scale,
                          const std::vector<planner::GeneratorEffector>& effectors,
                          const fs::path& cache_folder, const SourceLocation& where,
                          const planner::GraspGeneratorOptions& options) {
  AutoGraspSet out;
  const std::string key = graspCacheKey(object_mesh, scale, effectors, options);
  if (!cache_folder.empty()) {
    out.cache_file = cache_folder / (key + ".grasps.yaml");
    std::error_code ec;
    if (fs::is_regular_file(out.cache_file, ec)) {
      const std::string text = readEntry(out.cache_file);
      try {
        if (text.empty()) throw InputError({out.cache_file.string(), 0, 0}, "empty or unreadable");
        // Read as any grasp file (the schema and its counts catch a damaged entry); the
        // scene's arms were the generator's effectors, so no catalogue is needed.
        GraspSetReading reading = parseGraspSet(text, out.cache_file.string(), {});
        if (reading.set.grasps.empty() || std::abs(reading.set.made_for_scale - scale) > 1e-9 * scale)
          throw InputError({out.cache_file.string(), 0, 0}, "not a set for this object");
        out.set = std::move(reading.set);
        out.set.object = object_name;
        out.source = AutoGraspSource::kCache;
        return out;
      } catch (const InputError& e) {
        out.warnings.push_back("the cached grasp set " + out.cache_file.string() +
                               " is damaged (" + e.what() + "); generating it again");
      }
    }
  }
  const planner::GeneratedGraspSet generated =
      planner::generateGraspSet(object_mesh, object_name, effectors, options);
  std::ostringstream summary;
  for (const auto& [family, n] : generated.candidates)
    summary << (summary.tellp() > 0 ? " " : "") << family << " "
            << (generated.kept.count(family) ? generated.kept.at(family) : 0) << "/" << n;
  out.summary = summary.str();
  if (generated.set.grasps.empty())
    throw InputError(where, "object '" + object_name + "': no grasp of " + std::to_string(effectors.size()) +
                                " effector(s) holds it (" + generated.reason +
                                "); give it a grasp file ('grasps: FILE', docs/grasp-sets.md)");
  // The set used is the file's, read back: a later run that reads the entry plans with the
  // very same numbers (the file rounds poses to 9 decimals).
  const std::string text = graspSetYaml(generated, asset_name, scale);
  out.set = parseGraspSet(text, object_name + " (generated)", {}).set;
  out.set.object = object_name;
  out.source = AutoGraspSource::kGenerated;
  if (cache_folder.empty()) {
    out.warnings.push_back("no cache folder (neither XDG_CACHE_HOME nor HOME is set): the "
                           "generated grasp set of '" + object_name + "' is not kept");
    return out;
  }
  try {
    fs::create_directories(cache_folder);
    engine::writeFileAtomically(out.cache_file, text);
  } catch (const std::exception& e) {
    out.warnings.push_back("cannot write the grasp cache " + out.cache_file.string() + " (" +
                           e.what() + "); the set of '" + object_name +
                           "' will be generated again next time");
    out.cache_file.clear();
  }
  return out;
}

}  // namespace intent::app
