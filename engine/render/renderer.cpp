#include "engine/render/renderer.hpp"

#include <GL/glcorearb.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>

#include "engine/gpu/context.hpp"
#include "engine/gpu/gl_error.hpp"
#include "engine/gpu/gl_objects.hpp"
#include "engine/gpu/shader.hpp"

namespace intent::engine {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The interleaved vertex every mesh is uploaded as (56 bytes).
struct GpuVertex {
  float position[3];
  float normal[3];
  float uv[2];
  std::uint16_t joints[4];
  float weights[4];
};

// A linked program and its uniform locations, looked up once by name.
class ShaderProgram {
 public:
  ShaderProgram() = default;
  explicit ShaderProgram(GlProgram program) : program_(std::move(program)) {}
  GLuint id() const { return program_.get(); }
  GLint location(const char* name) {
    auto it = locations_.find(name);
    if (it != locations_.end()) return it->second;
    const GLint loc = glGetUniformLocation(program_.get(), name);
    locations_.emplace(name, loc);
    return loc;
  }
  void set(const char* name, const Eigen::Matrix4f& m) {
    glProgramUniformMatrix4fv(id(), location(name), 1, GL_FALSE, m.data());
  }
  void set(const char* name, const Eigen::Matrix3f& m) {
    glProgramUniformMatrix3fv(id(), location(name), 1, GL_FALSE, m.data());
  }
  void set(const char* name, const Eigen::Vector4f& v) {
    glProgramUniform4fv(id(), location(name), 1, v.data());
  }
  void set(const char* name, const Eigen::Vector3f& v) {
    glProgramUniform3fv(id(), location(name), 1, v.data());
  }
  void set(const char* name, const Eigen::Vector2f& v) {
    glProgramUniform2fv(id(), location(name), 1, v.data());
  }
  void set(const char* name, float v) { glProgramUniform1f(id(), location(name), v); }
  void set(const char* name, int v) { glProgramUniform1i(id(), location(name), v); }

 private:
  GlProgram program_;
  std::unordered_map<std::string, GLint> locations_;
};

struct GpuMesh {
  GlVertexArray vao;
  GlBuffer vertices;
  GlBuffer indices;
  GLsizei index_count = 0;
  int material = -1;
  int node = 0;
  int skin = -1;
  bool closed = false;                               // watertight: back faces culled
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  // of its bounds, mesh space
  Eigen::AlignedBox3f box;                           // of its vertices, mesh space
  // Skinned meshes: per joint (index into the skin's joints), the box of the vertices that
  // joint weights, in the joint's own bind space (inverse_bind x p). A skinned vertex is a
  // convex combination of its joints' images, so the posed joints' boxes bound the mesh.
  std::vector<std::pair<int, Eigen::AlignedBox3f>> joint_boxes;
};

// True when every edge of the triangle list is shared by exactly two triangles that run
// through it in opposite directions: a closed, consistently wound surface whose back faces a
// camera (or light) outside it never sees. Vertices are welded by position first, since
// meshes split vertices along normal and UV seams.
bool isClosedSurface(const Mesh& mesh) {
  if (mesh.indices.empty()) return false;
  std::unordered_map<std::uint64_t, std::uint32_t> weld;
  std::vector<std::uint32_t> id(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3f& p = mesh.positions[i];
    // Quantise to 1e-5 m so seam duplicates share one id.
    std::uint64_t key = 1469598103934665603ull;
    for (int k = 0; k < 3; ++k) {
      const auto q = static_cast<std::int64_t>(std::llround(static_cast<double>(p[k]) * 1e5));
      key = (key ^ static_cast<std::uint64_t>(q)) * 1099511628211ull;
    }
    id[i] = weld.emplace(key, static_cast<std::uint32_t>(weld.size())).first->second;
  }
  std::unordered_map<std::uint64_t, int> directed;  // (a -> b) edge counts
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      const std::uint64_t a = id[mesh.indices[t + static_cast<size_t>(e)]];
      const std::uint64_t b = id[mesh.indices[t + static_cast<size_t>((e + 1) % 3)]];
      if (a == b) return false;  // degenerate
      if (++directed[(a << 32) | b] > 1) return false;
    }
  for (const auto& [edge, count] : directed)
    if (!directed.count(((edge & 0xffffffffu) << 32) | (edge >> 32))) return false;
  return true;
}

struct GpuModel {
  Model cpu;
  std::vector<GpuMesh> meshes;
  std::vector<GlTexture> textures;
};

// Which fragment shader variant a material needs.
enum class Surface { kOpaque, kAlphaTest, kBlend };

// The still instances' shadow depth is valid for exactly these inputs.
struct StillKey {
  Eigen::Matrix4f light_clip_from_world = Eigen::Matrix4f::Zero();
  std::vector<float> numbers;  // model handle, placement and node transforms of each
  bool operator==(const StillKey& o) const {
    return light_clip_from_world == o.light_clip_from_world && numbers == o.numbers;
  }
};

constexpr GLuint kBaseTextureUnit = 0;
constexpr GLuint kShadowUnit = 1;
constexpr GLuint kJointBinding = 0;

}  // namespace

struct Renderer::Impl {
  // Declared first so it is destroyed last, after every GL object below.
  GlContext context;
  RenderSettings settings;
  RenderTimings timings;
  int samples = 1;

  // [skinned][surface] main-pass programs, [skinned] depth programs.
  ShaderProgram programs[2][3], depth_programs[2], ground_program;
  GlFramebuffer msaa_fbo, resolve_fbo, shadow_fbo, still_shadow_fbo;
  GlRenderbuffer msaa_color, msaa_depth, resolve_color;
  GlTexture shadow_map, still_shadow_map, white_texture;
  GlVertexArray empty_vao;
  GlBuffer joint_buffer;
  GLint ssbo_alignment = 256;
  std::vector<std::unique_ptr<GpuModel>> models;
  std::optional<StillKey> still_key;  // what still_shadow_map holds, if anything
  // The static layer: colour and depth of the still opaque instances and the ground, shaded
  // with the still casters' shadows only, for one camera; restored at the start of each frame.
  GlFramebuffer static_fbo;
  GlRenderbuffer static_color, static_depth;
  std::optional<StillKey> static_key;  // camera, light and still poses static_fbo holds
  float static_floor_z = 0;            // lowest point of any still receiver (or the ground)
  GLenum front_face = GL_CCW;         // this pass's winding of front faces (unmirrored)

  // Per frame: each instance's node transforms and the offset of its joint matrices.
  std::vector<std::vector<Eigen::Affine3f>> frame_nodes;
  std::vector<std::vector<GLintptr>> frame_joint_offsets;  // [instance][mesh]; -1 = static

  explicit Impl(const RenderSettings& s);
  void createTargets();
  GpuMesh uploadMesh(const Mesh& mesh);
  GlTexture uploadTexture(const TextureImage& image);
  Surface surfaceOf(const GpuModel& model, const GpuMesh& mesh,
                    const SceneInstance& instance) const;
  void prepareFrame(const Scene& scene);
  void drawMesh(const SceneInstance& instance, size_t instance_index, size_t mesh_index,
                ShaderProgram& program, bool depth_only);
  void drawShadowCasters(const Scene& scene, bool still, const Eigen::Matrix4f& light_clip);
  void drawShadowMap(const Scene& scene, const Eigen::Matrix4f& light_clip);
  void drawOpaque(const Scene& scene, int which);  // which: 0 still, 1 moving, 2 all
  void drawGround(float fade, const Eigen::Vector2f& centre);
  Eigen::AlignedBox3f casterBounds(const SceneInstance& instance, size_t index) const;
  bool movingShadowRect(const Scene& scene, const Eigen::Vector3f& light_to, float margin_m,
                        const Eigen::Matrix4f& clip_from_world, int rect[4]) const;
};

Renderer::Impl::Impl(const RenderSettings& s) : settings(s) {
  if (settings.width <= 0 || settings.height <= 0 || settings.width > 16384 ||
      settings.height > 16384)
    throw GpuError("image size " + std::to_string(settings.width) + "x" +
                   std::to_string(settings.height) + " is outside 1..16384");
  const char* const surface_defines[3] = {"", "#define ALPHA_TEST 1\n", "#define BLEND 1\n"};
  const std::string taps_define = settings.shadow_taps == 1 ? "#define SHADOW_TAPS 1\n" : "";
  for (int skinned = 0; skinned < 2; ++skinned) {
    const std::string skin_define = skinned ? "#define SKINNED 1\n" : "";
    for (int surface = 0; surface < 3; ++surface) {
      ShaderProgram& p = programs[skinned][surface];
      p = ShaderProgram(
          loadProgram("mesh.vert", "mesh.frag", skin_define + surface_defines[surface] + taps_define));
      p.set("u_base_texture", static_cast<int>(kBaseTextureUnit));
      p.set("u_shadow_map", static_cast<int>(kShadowUnit));
    }
    depth_programs[skinned] = ShaderProgram(
        loadProgram("mesh.vert", "depth.frag", "#define DEPTH_ONLY 1\n" + skin_define));
  }
  ground_program = ShaderProgram(loadProgram("ground.vert", "ground.frag", taps_define));
  ground_program.set("u_shadow_map", static_cast<int>(kShadowUnit));
  glGetIntegerv(GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT, &ssbo_alignment);
  ssbo_alignment = std::max(ssbo_alignment, 16);
  createTargets();

  // A single white texel stands in for "no texture", so one shader serves both cases.
  white_texture = GlTexture(GL_TEXTURE_2D);
  glTextureStorage2D(white_texture.get(), 1, GL_SRGB8_ALPHA8, 1, 1);
  const std::uint8_t white[4] = {255, 255, 255, 255};
  glTextureSubImage2D(white_texture.get(), 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
  empty_vao = GlVertexArray::create();
  joint_buffer = GlBuffer::create();
  checkGl("Renderer set-up");
}

void Renderer::Impl::createTargets() {
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::clamp(settings.msaa_samples, 1, std::max(1, static_cast<int>(max_samples)));
  const int w = settings.width, h = settings.height;

  // One sample: plain (not multisampled) targets, read back directly without a resolve.
  auto colour_depth = [&](GlRenderbuffer& color, GlRenderbuffer& depth, GlFramebuffer& fbo) {
    color = GlRenderbuffer::create();
    depth = GlRenderbuffer::create();
    if (samples > 1) {
      glNamedRenderbufferStorageMultisample(color.get(), samples, GL_SRGB8_ALPHA8, w, h);
      glNamedRenderbufferStorageMultisample(depth.get(), samples, GL_DEPTH_COMPONENT24, w, h);
    } else {
      glNamedRenderbufferStorage(color.get(), GL_SRGB8_ALPHA8, w, h);
      glNamedRenderbufferStorage(depth.get(), GL_DEPTH_COMPONENT24, w, h);
    }
    fbo = GlFramebuffer::create();
    glNamedFramebufferRenderbuffer(fbo.get(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.get());
    glNamedFramebufferRenderbuffer(fbo.get(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.get());
  };
  colour_depth(msaa_color, msaa_depth, msaa_fbo);
  if (settings.static_layer) colour_depth(static_color, static_depth, static_fbo);

  resolve_color = GlRenderbuffer::create();
  glNamedRenderbufferStorage(resolve_color.get(), GL_SRGB8_ALPHA8, w, h);
  resolve_fbo = GlFramebuffer::create();
  glNamedFramebufferRenderbuffer(resolve_fbo.get(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                 resolve_color.get());

  // Without shadows a 1x1 map stays bound (the shaders skip the lookups).
  const int s = std::max(1, settings.shadow_map_size);
  auto depth_target = [s](GlTexture& texture, GlFramebuffer& fbo) {
    texture = GlTexture(GL_TEXTURE_2D);
    glTextureStorage2D(texture.get(), 1, GL_DEPTH_COMPONENT32F, s, s);
    glTextureParameteri(texture.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture.get(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTextureParameteri(texture.get(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    fbo = GlFramebuffer::create();
    glNamedFramebufferTexture(fbo.get(), GL_DEPTH_ATTACHMENT, texture.get(), 0);
    glNamedFramebufferDrawBuffer(fbo.get(), GL_NONE);
    glNamedFramebufferReadBuffer(fbo.get(), GL_NONE);
  };
  depth_target(shadow_map, shadow_fbo);
  depth_target(still_shadow_map, still_shadow_fbo);

  for (GLuint fbo : {msaa_fbo.get(), resolve_fbo.get(), shadow_fbo.get(), still_shadow_fbo.get()}) {
    const GLenum status = glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw GpuError("render target incomplete (status " + std::to_string(status) + ")");
  }
}

GlTexture Renderer::Impl::uploadTexture(const TextureImage& image) {
  GlTexture texture(GL_TEXTURE_2D);
  const int levels =
      1 + static_cast<int>(std::floor(std::log2(std::max(image.width, image.height))));
  glTextureStorage2D(texture.get(), levels, GL_SRGB8_ALPHA8, image.width, image.height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(texture.get(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE,
                      image.rgba.data());
  glGenerateTextureMipmap(texture.get());
  glTextureParameteri(texture.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  // Small pixel-art textures (such as the minetest character's) stay crisp when magnified.
  const bool pixel_art = std::max(image.width, image.height) <= 128;
  glTextureParameteri(texture.get(), GL_TEXTURE_MAG_FILTER, pixel_art ? GL_NEAREST : GL_LINEAR);
  return texture;
}

GpuMesh Renderer::Impl::uploadMesh(const Mesh& mesh) {
  std::vector<GpuVertex> vertices(mesh.positions.size());
  for (size_t i = 0; i < vertices.size(); ++i) {
    GpuVertex& v = vertices[i];
    std::memcpy(v.position, mesh.positions[i].data(), sizeof v.position);
    std::memcpy(v.normal, mesh.normals[i].data(), sizeof v.normal);
    v.uv[0] = mesh.uvs.empty() ? 0.0f : mesh.uvs[i].x();
    v.uv[1] = mesh.uvs.empty() ? 0.0f : mesh.uvs[i].y();
    for (int k = 0; k < 4; ++k) {
      v.joints[k] = mesh.joints.empty() ? 0 : mesh.joints[i][k];
      v.weights[k] = mesh.weights.empty() ? (k == 0 ? 1.0f : 0.0f) : mesh.weights[i][k];
    }
  }
  GpuMesh out;
  out.closed = isClosedSurface(mesh);
  Eigen::AlignedBox3f box;
  for (const auto& p : mesh.positions) box.extend(p);
  if (!box.isEmpty()) out.centre = box.center();
  out.box = box;
  out.material = mesh.material;
  out.node = mesh.node;
  out.skin = mesh.skin;
  out.index_count = static_cast<GLsizei>(mesh.indices.size());
  out.vertices = GlBuffer::create();
  out.indices = GlBuffer::create();
  glNamedBufferStorage(out.vertices.get(),
                       static_cast<GLsizeiptr>(vertices.size() * sizeof(GpuVertex)),
                       vertices.data(), 0);
  glNamedBufferStorage(out.indices.get(),
                       static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                       mesh.indices.data(), 0);
  out.vao = GlVertexArray::create();
  const GLuint vao = out.vao.get();
  glVertexArrayVertexBuffer(vao, 0, out.vertices.get(), 0, sizeof(GpuVertex));
  glVertexArrayElementBuffer(vao, out.indices.get());
  glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, offsetof(GpuVertex, position));
  glVertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, offsetof(GpuVertex, normal));
  glVertexArrayAttribFormat(vao, 2, 2, GL_FLOAT, GL_FALSE, offsetof(GpuVertex, uv));
  glVertexArrayAttribIFormat(vao, 3, 4, GL_UNSIGNED_SHORT, offsetof(GpuVertex, joints));
  glVertexArrayAttribFormat(vao, 4, 4, GL_FLOAT, GL_FALSE, offsetof(GpuVertex, weights));
  for (GLuint a = 0; a < 5; ++a) {
    glEnableVertexArrayAttrib(vao, a);
    glVertexArrayAttribBinding(vao, a, 0);
  }
  return out;
}

Surface Renderer::Impl::surfaceOf(const GpuModel& model, const GpuMesh& mesh,
                                  const SceneInstance& instance) const {
  Material material;
  if (mesh.material >= 0 && mesh.material < static_cast<int>(model.cpu.materials.size()))
    material = model.cpu.materials[static_cast<size_t>(mesh.material)];
  if (material.base_color.w() * instance.tint.w() < 0.999f) return Surface::kBlend;
  if (material.texture >= 0 && material.texture < static_cast<int>(model.textures.size()))
    return Surface::kAlphaTest;
  return Surface::kOpaque;
}

void Renderer::Impl::prepareFrame(const Scene& scene) {
  // Node transforms once per instance, skin matrices once per skinned mesh, all joint
  // matrices in one buffer upload shared by the shadow and main passes.
  frame_nodes.assign(scene.instances.size(), {});
  frame_joint_offsets.assign(scene.instances.size(), {});
  std::vector<Eigen::Matrix4f> joints;
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const SceneInstance& instance = scene.instances[i];
    const GpuModel& model = *models.at(static_cast<size_t>(instance.model));
    frame_nodes[i] = instance.node_transforms.empty() ? Pose(model.cpu).worldTransforms()
                                                      : instance.node_transforms;
    for (const GpuMesh& mesh : model.meshes) {
      if (mesh.skin < 0) {
        frame_joint_offsets[i].push_back(-1);
        continue;
      }
      // Start every block on the buffer's offset alignment.
      const size_t alignment_matrices =
          std::max<size_t>(1, static_cast<size_t>(ssbo_alignment) / sizeof(Eigen::Matrix4f));
      while (joints.size() % alignment_matrices) joints.push_back(Eigen::Matrix4f::Zero());
      frame_joint_offsets[i].push_back(
          static_cast<GLintptr>(joints.size() * sizeof(Eigen::Matrix4f)));
      const auto m = skinMatrices(model.cpu.skins[static_cast<size_t>(mesh.skin)], frame_nodes[i]);
      joints.insert(joints.end(), m.begin(), m.end());
    }
  }
  if (!joints.empty())
    glNamedBufferData(joint_buffer.get(),
                      static_cast<GLsizeiptr>(joints.size() * sizeof(Eigen::Matrix4f)),
                      joints.data(), GL_STREAM_DRAW);
}

void Renderer::Impl::drawMesh(const SceneInstance& instance, size_t instance_index,
                              size_t mesh_index, ShaderProgram& program, bool depth_only) {
  const GpuModel& model = *models.at(static_cast<size_t>(instance.model));
  const GpuMesh& mesh = model.meshes[mesh_index];
  const std::vector<Eigen::Affine3f>& nodes = frame_nodes[instance_index];
  glUseProgram(program.id());
  if (mesh.skin >= 0) {
    const auto& skin = model.cpu.skins[static_cast<size_t>(mesh.skin)];
    glBindBufferRange(GL_SHADER_STORAGE_BUFFER, kJointBinding, joint_buffer.get(),
                      frame_joint_offsets[instance_index][mesh_index],
                      static_cast<GLsizeiptr>(skin.joints.size() * sizeof(Eigen::Matrix4f)));
  }
  // Skinned vertices arrive in model space; static ones in their node's space.
  const Eigen::Matrix4f world_from_mesh =
      mesh.skin >= 0 ? instance.world_from_model.matrix()
                     : Eigen::Matrix4f(instance.world_from_model.matrix() *
                                       nodes[static_cast<size_t>(mesh.node)].matrix());
  program.set("u_world_from_mesh", world_from_mesh);
  if (!depth_only) {
    program.set("u_normal_from_mesh",
                Eigen::Matrix3f(world_from_mesh.topLeftCorner<3, 3>().inverse().transpose()));
    Material material;
    if (mesh.material >= 0 && mesh.material < static_cast<int>(model.cpu.materials.size()))
      material = model.cpu.materials[static_cast<size_t>(mesh.material)];
    program.set("u_base_color", Eigen::Vector4f(material.base_color.cwiseProduct(instance.tint)));
    program.set("u_roughness", material.roughness);
    const bool textured =
        material.texture >= 0 && material.texture < static_cast<int>(model.textures.size());
    program.set("u_textured", textured ? 1 : 0);
    glBindTextureUnit(kBaseTextureUnit,
                      textured ? model.textures[static_cast<size_t>(material.texture)].get()
                               : white_texture.get());
  }
  // Closed meshes cull their back faces; a mirrored placement flips their winding.
  const bool mirrored = world_from_mesh.topLeftCorner<3, 3>().determinant() < 0;
  glFrontFace(mirrored == (front_face == GL_CCW) ? GL_CW : GL_CCW);
  glBindVertexArray(mesh.vao.get());
  if (mesh.closed || settings.cull_open_meshes) {
    glEnable(GL_CULL_FACE);
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  } else if (depth_only) {
    glDisable(GL_CULL_FACE);
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  } else {
    // Open meshes are two-sided: front faces first, then back faces, so the back faces a
    // front face hides (most of a character's clothes and skin) fail the depth test before
    // they are shaded. The nearest face wins either way: the same pixels as one two-sided draw.
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    glCullFace(GL_FRONT);
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    glCullFace(GL_BACK);
  }
}

void Renderer::Impl::drawShadowCasters(const Scene& scene, bool still,
                                       const Eigen::Matrix4f& light_clip) {
  for (ShaderProgram& p : depth_programs) p.set("u_clip_from_world", light_clip);
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const SceneInstance& instance = scene.instances[i];
    if (instance.still != still) continue;
    const GpuModel& model = *models.at(static_cast<size_t>(instance.model));
    for (size_t m = 0; m < model.meshes.size(); ++m) {
      // Transparent surfaces (glass) let the light through: they cast no shadow.
      if (surfaceOf(model, model.meshes[m], instance) == Surface::kBlend) continue;
      drawMesh(instance, i, m, depth_programs[model.meshes[m].skin >= 0 ? 1 : 0], true);
    }
  }
}

void Renderer::Impl::drawShadowMap(const Scene& scene, const Eigen::Matrix4f& light_clip) {
  const int size = settings.shadow_map_size;
  glViewport(0, 0, size, size);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 3.0f);
  front_face = GL_CCW;
  glCullFace(GL_BACK);
  // The still casters' depth, rendered once for this light and these poses.
  StillKey key;
  key.light_clip_from_world = light_clip;
  for (const SceneInstance& instance : scene.instances) {
    if (!instance.still) continue;
    key.numbers.push_back(static_cast<float>(instance.model));
    const float* w = instance.world_from_model.data();
    key.numbers.insert(key.numbers.end(), w, w + 16);
    for (const Eigen::Affine3f& n : instance.node_transforms)
      key.numbers.insert(key.numbers.end(), n.data(), n.data() + 16);
  }
  // (Kept even without still casters - then cleared - since the static layer is lit by it.)
  if (!(still_key && *still_key == key)) {
    glBindFramebuffer(GL_FRAMEBUFFER, still_shadow_fbo.get());
    glClear(GL_DEPTH_BUFFER_BIT);
    drawShadowCasters(scene, true, light_clip);
    still_key = key;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo.get());
  glCopyImageSubData(still_shadow_map.get(), GL_TEXTURE_2D, 0, 0, 0, 0, shadow_map.get(),
                     GL_TEXTURE_2D, 0, 0, 0, 0, size, size, 1);
  drawShadowCasters(scene, false, light_clip);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::Impl::drawOpaque(const Scene& scene, int which) {
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const SceneInstance& instance = scene.instances[i];
    if ((which == 0 && !instance.still) || (which == 1 && instance.still)) continue;
    const GpuModel& model = *models.at(static_cast<size_t>(instance.model));
    for (size_t m = 0; m < model.meshes.size(); ++m) {
      const GpuMesh& mesh = model.meshes[m];
      const Surface surface = surfaceOf(model, mesh, instance);
      if (surface == Surface::kBlend) continue;
      drawMesh(instance, i, m, programs[mesh.skin >= 0 ? 1 : 0][static_cast<int>(surface)], false);
    }
  }
}

void Renderer::Impl::drawGround(float fade, const Eigen::Vector2f& centre) {
  ShaderProgram& g = ground_program;
  g.set("u_height", settings.ground_height_m);
  g.set("u_centre", centre);
  g.set("u_half_size", fade);
  g.set("u_fade_radius", fade);
  g.set("u_background", settings.background);
  glUseProgram(g.id());
  glBindVertexArray(empty_vao.get());
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

Eigen::AlignedBox3f Renderer::Impl::casterBounds(const SceneInstance& instance,
                                                 size_t index) const {
  // Conservative, without skinning a vertex: each static mesh's box under its node, each
  // skinned mesh's per-joint boxes under their posed joints.
  Eigen::AlignedBox3f box;
  const GpuModel& model = *models.at(static_cast<size_t>(instance.model));
  const std::vector<Eigen::Affine3f>& nodes = frame_nodes[index];
  auto add = [&](const Eigen::AlignedBox3f& local, const Eigen::Affine3f& to_world) {
    if (local.isEmpty()) return;
    for (int c = 0; c < 8; ++c)
      box.extend(to_world * local.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)));
  };
  for (const GpuMesh& mesh : model.meshes) {
    if (surfaceOf(model, mesh, instance) == Surface::kBlend) continue;  // casts no shadow
    if (mesh.skin < 0) {
      add(mesh.box, instance.world_from_model * nodes[static_cast<size_t>(mesh.node)]);
      continue;
    }
    const Skin& skin = model.cpu.skins[static_cast<size_t>(mesh.skin)];
    for (const auto& [joint, joint_box] : mesh.joint_boxes)
      add(joint_box,
          instance.world_from_model * nodes[static_cast<size_t>(skin.joints[static_cast<size_t>(joint)])]);
  }
  return box;
}

bool Renderer::Impl::movingShadowRect(const Scene& scene, const Eigen::Vector3f& light_to,
                                      float margin_m, const Eigen::Matrix4f& clip_from_world,
                                      int rect[4]) const {
  // The screen rectangle of the volumes the moving casters' shadows can reach: each moving
  // caster's box, grown by the PCF footprint (margin_m), swept away from the light down to the
  // lowest still receiver. Outside it, every still surface sees the still casters' shadow only.
  const int w = settings.width, h = settings.height;
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  bool any = false;
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    if (scene.instances[i].still) continue;
    Eigen::AlignedBox3f box = casterBounds(scene.instances[i], i);
    if (box.isEmpty()) continue;
    box.min().array() -= margin_m;
    box.max().array() += margin_m;
    any = true;
    for (int c = 0; c < 16; ++c) {
      Eigen::Vector3f p = box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c % 8));
      if (c >= 8) {
        if (light_to.z() < 0.05f || !std::isfinite(static_floor_z)) {  // shadows without end
          rect[0] = rect[1] = 0, rect[2] = w, rect[3] = h;
          return true;
        }
        p -= light_to * (std::max(0.0f, p.z() - static_floor_z) / light_to.z());
      }
      const Eigen::Vector4f q = clip_from_world * p.homogeneous();
      if (q.w() <= 1e-4f) {  // behind the camera: the whole frame
        rect[0] = rect[1] = 0, rect[2] = w, rect[3] = h;
        return true;
      }
      const float x = (q.x() / q.w() * 0.5f + 0.5f) * static_cast<float>(w);
      const float y = (q.y() / q.w() * 0.5f + 0.5f) * static_cast<float>(h);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  if (!any) return false;
  // A few pixels more for the 2x2 quads derivatives are taken over.
  const int ix0 = std::clamp(static_cast<int>(std::floor(x0)) - 4, 0, w);
  const int iy0 = std::clamp(static_cast<int>(std::floor(y0)) - 4, 0, h);
  const int ix1 = std::clamp(static_cast<int>(std::ceil(x1)) + 4, 0, w);
  const int iy1 = std::clamp(static_cast<int>(std::ceil(y1)) + 4, 0, h);
  if (ix1 <= ix0 || iy1 <= iy0) return false;
  rect[0] = ix0, rect[1] = iy0, rect[2] = ix1 - ix0, rect[3] = iy1 - iy0;
  return true;
}

Renderer::Renderer(const RenderSettings& settings) : impl_(std::make_unique<Impl>(settings)) {}
Renderer::~Renderer() = default;

ModelHandle Renderer::upload(const Model& model) {
  auto gpu = std::make_unique<GpuModel>();
  gpu->cpu = model;
  for (const TextureImage& image : model.textures)
    gpu->textures.push_back(impl_->uploadTexture(image));
  for (const Mesh& mesh : model.meshes) {
    GpuMesh gpu_mesh = impl_->uploadMesh(mesh);
    if (mesh.skin >= 0 && mesh.skin < static_cast<int>(model.skins.size())) {
      const Skin& skin = model.skins[static_cast<size_t>(mesh.skin)];
      std::vector<Eigen::AlignedBox3f> boxes(skin.joints.size());
      for (size_t v = 0; v < mesh.positions.size(); ++v)
        for (int k = 0; k < 4; ++k) {
          const size_t j = mesh.joints[v][k];
          if (mesh.weights[v][k] <= 0 || j >= boxes.size()) continue;
          boxes[j].extend((skin.inverse_bind[j] * mesh.positions[v].homogeneous()).head<3>());
        }
      for (size_t j = 0; j < boxes.size(); ++j)
        if (!boxes[j].isEmpty()) gpu_mesh.joint_boxes.emplace_back(static_cast<int>(j), boxes[j]);
    }
    gpu->meshes.push_back(std::move(gpu_mesh));
  }
  checkGl("model upload");
  impl_->models.push_back(std::move(gpu));
  return static_cast<ModelHandle>(impl_->models.size() - 1);
}

const Model& Renderer::model(ModelHandle handle) const {
  return impl_->models.at(static_cast<size_t>(handle))->cpu;
}

Eigen::AlignedBox3f Renderer::bounds(const SceneInstance& instance) const {
  Eigen::AlignedBox3f box;
  const Model& m = model(instance.model);
  const auto local = modelBounds(
      m, instance.node_transforms.empty() ? Pose(m).worldTransforms() : instance.node_transforms);
  if (local.isEmpty()) return box;
  for (int corner = 0; corner < 8; ++corner)
    box.extend(instance.world_from_model *
               local.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)));
  return box;
}

Eigen::AlignedBox3f Renderer::bounds(const Scene& scene) const {
  Eigen::AlignedBox3f box;
  for (const SceneInstance& instance : scene.instances) box.extend(bounds(instance));
  return box;
}

Image Renderer::render(const Scene& scene, const Camera& camera) {
  Impl& r = *impl_;
  const RenderSettings& s = r.settings;
  const auto start = Clock::now();
  const Eigen::Vector3f light_to = s.key_light_from.normalized();
  const bool shadowed = s.shadow_map_size > 0;

  // Fit the light's orthographic frustum around the shot (or this scene) and the shadows it
  // casts on the ground.
  Eigen::AlignedBox3f box = scene.light_bounds.isEmpty() ? bounds(scene) : scene.light_bounds;
  if (box.isEmpty())
    box = Eigen::AlignedBox3f(Eigen::Vector3f(-1, -1, 0), Eigen::Vector3f(1, 1, 1));
  Eigen::AlignedBox3f shadow_box = box;
  if (s.ground && light_to.z() > 0.05f) {
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3f p = box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c));
      shadow_box.extend(p - light_to * ((p.z() - s.ground_height_m) / light_to.z()));
    }
  }
  const float radius = std::max(0.5f * shadow_box.diagonal().norm(), 0.05f);
  Camera light;
  light.look_at = shadow_box.center();
  light.position = light.look_at + light_to * (2 * radius);
  Eigen::Matrix4f light_projection = Eigen::Matrix4f::Identity();
  light_projection(0, 0) = light_projection(1, 1) = 1.0f / radius;
  light_projection(2, 2) = -2.0f / (4 * radius);
  light_projection(2, 3) = -1.0f;  // maps view depth [0, 4r] to NDC [-1, 1]
  const Eigen::Matrix4f light_clip_from_world = light_projection * light.view();

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  r.prepareFrame(scene);
  if (!scene.instances.empty() && r.frame_nodes.size() == scene.instances.size())
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kJointBinding, r.joint_buffer.get());

  // Pass 1: shadow map (the still casters' depth cached, the moving ones drawn over a copy).
  if (shadowed) r.drawShadowMap(scene, light_clip_from_world);

  // Pass 2: lit scene into the (multisampled) sRGB target, drawn upside down (a Y flip in clip
  // space, so the winding of front faces flips too): GL then reads rows back top-first.
  const float aspect = static_cast<float>(s.width) / static_cast<float>(s.height);
  Eigen::Matrix4f flip = Eigen::Matrix4f::Identity();
  flip(1, 1) = -1.0f;
  const Eigen::Matrix4f clip_from_world = flip * camera.projection(aspect) * camera.view();
  glViewport(0, 0, s.width, s.height);
  glEnable(GL_FRAMEBUFFER_SRGB);
  r.front_face = GL_CW;
  glCullFace(GL_BACK);
  glClearColor(s.background.x(), s.background.y(), s.background.z(), 1.0f);
  const Eigen::Vector2f texel =
      Eigen::Vector2f::Constant(1.0f / static_cast<float>(std::max(1, s.shadow_map_size)));
  std::vector<ShaderProgram*> lit = {&r.ground_program};
  for (auto& row : r.programs)
    for (ShaderProgram& p : row) lit.push_back(&p);
  for (ShaderProgram* p : lit) {
    p->set("u_clip_from_world", clip_from_world);
    p->set("u_light_clip_from_world", light_clip_from_world);
    p->set("u_light_to", light_to);
    p->set("u_light_intensity", s.key_light_intensity);
    p->set("u_camera_position", camera.position);
    p->set("u_shadow_texel", texel);
    p->set("u_shadowed", shadowed ? 1 : 0);
  }
  const float fade = std::max(8.0f * std::max(0.5f * box.diagonal().norm(), 0.5f),
                              (camera.position - camera.look_at).norm() * 2.5f);
  const Eigen::Vector2f ground_centre = camera.look_at.head<2>();

  if (s.static_layer) {
    // The static layer: still opaque instances and the ground, lit by the still casters'
    // shadows, rendered once for this camera, light and still poses.
    StillKey key;
    key.light_clip_from_world = light_clip_from_world;
    const Eigen::Matrix4f camera_key = clip_from_world;
    key.numbers.assign(camera_key.data(), camera_key.data() + 16);
    key.numbers.insert(key.numbers.end(), camera.position.data(), camera.position.data() + 3);
    key.numbers.push_back(fade);
    Eigen::AlignedBox3f still_box;
    for (const SceneInstance& instance : scene.instances) {
      if (!instance.still) continue;
      key.numbers.push_back(static_cast<float>(instance.model));
      key.numbers.insert(key.numbers.end(), instance.tint.data(), instance.tint.data() + 4);
      const float* w = instance.world_from_model.data();
      key.numbers.insert(key.numbers.end(), w, w + 16);
      for (const Eigen::Affine3f& n : instance.node_transforms)
        key.numbers.insert(key.numbers.end(), n.data(), n.data() + 16);
    }
    if (!(r.static_key && *r.static_key == key)) {
      for (const SceneInstance& instance : scene.instances)
        if (instance.still) still_box.extend(bounds(instance));
      r.static_floor_z = s.ground ? s.ground_height_m : std::numeric_limits<float>::infinity();
      if (!still_box.isEmpty()) r.static_floor_z = std::min(r.static_floor_z, still_box.min().z());
      glBindFramebuffer(GL_FRAMEBUFFER, r.static_fbo.get());
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glBindTextureUnit(kShadowUnit,
                        shadowed ? r.still_shadow_map.get() : r.shadow_map.get());
      r.drawOpaque(scene, 0);
      glDisable(GL_CULL_FACE);
      if (s.ground) r.drawGround(fade, ground_centre);
      r.static_key = key;
    }
    glCopyImageSubData(r.static_color.get(), GL_RENDERBUFFER, 0, 0, 0, 0, r.msaa_color.get(),
                       GL_RENDERBUFFER, 0, 0, 0, 0, s.width, s.height, 1);
    glCopyImageSubData(r.static_depth.get(), GL_RENDERBUFFER, 0, 0, 0, 0, r.msaa_depth.get(),
                       GL_RENDERBUFFER, 0, 0, 0, 0, s.width, s.height, 1);
    glBindFramebuffer(GL_FRAMEBUFFER, r.msaa_fbo.get());
    glBindTextureUnit(kShadowUnit, r.shadow_map.get());
    r.drawOpaque(scene, 1);
    // Where the moving casters' shadows may fall, the still receivers are shaded again with
    // the whole shadow map: the same triangles at the same depths (LEQUAL passes exactly the
    // surfaces the layer shows), so the pixels equal those of a full redraw.
    int rect[4];
    const float margin = 3.0f * 2.0f * radius / static_cast<float>(std::max(1, s.shadow_map_size));
    if (shadowed && r.movingShadowRect(scene, light_to, margin, clip_from_world, rect)) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(rect[0], rect[1], rect[2], rect[3]);
      glDepthFunc(GL_LEQUAL);
      glDepthMask(GL_FALSE);
      r.drawOpaque(scene, 0);
      glDisable(GL_CULL_FACE);
      if (s.ground) r.drawGround(fade, ground_centre);
      glDepthMask(GL_TRUE);
      glDepthFunc(GL_LESS);
      glDisable(GL_SCISSOR_TEST);
    }
  } else {
    glBindFramebuffer(GL_FRAMEBUFFER, r.msaa_fbo.get());
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBindTextureUnit(kShadowUnit, r.shadow_map.get());
    r.drawOpaque(scene, 2);
    glDisable(GL_CULL_FACE);
    // The ground after the meshes: the depth test rejects what they cover before it is shaded.
    if (s.ground) r.drawGround(fade, ground_centre);
  }
  glDisable(GL_CULL_FACE);

  // Transparent surfaces last, farthest first, blended (premultiplied) without writing depth.
  struct Transparent {
    float distance;
    size_t instance, mesh;
  };
  std::vector<Transparent> transparent;
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const SceneInstance& instance = scene.instances[i];
    const GpuModel& model = *r.models.at(static_cast<size_t>(instance.model));
    for (size_t m = 0; m < model.meshes.size(); ++m) {
      const GpuMesh& mesh = model.meshes[m];
      if (r.surfaceOf(model, mesh, instance) != Surface::kBlend) continue;
      const Eigen::Affine3f world_from_mesh =
          mesh.skin >= 0
              ? instance.world_from_model
              : instance.world_from_model * r.frame_nodes[i][static_cast<size_t>(mesh.node)];
      transparent.push_back({(world_from_mesh * mesh.centre - camera.position).norm(), i, m});
    }
  }
  if (!transparent.empty()) {
    std::stable_sort(
        transparent.begin(), transparent.end(),
        [](const Transparent& a, const Transparent& b) { return a.distance > b.distance; });
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (const Transparent& t : transparent) {
      const SceneInstance& instance = scene.instances[t.instance];
      const GpuModel& model = *r.models.at(static_cast<size_t>(instance.model));
      const int skinned = model.meshes[t.mesh].skin >= 0 ? 1 : 0;
      r.drawMesh(instance, t.instance, t.mesh,
                 r.programs[skinned][static_cast<int>(Surface::kBlend)], false);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
  r.timings.draw_s = secondsSince(start);

  // Pass 3: resolve the samples (in linear space: FRAMEBUFFER_SRGB is on) and read back; a
  // single-sample target is read directly.
  const auto read_start = Clock::now();
  GLuint read_fbo = r.msaa_fbo.get();
  if (r.samples > 1) {
    glBlitNamedFramebuffer(r.msaa_fbo.get(), r.resolve_fbo.get(), 0, 0, s.width, s.height, 0, 0,
                           s.width, s.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    read_fbo = r.resolve_fbo.get();
  }
  glDisable(GL_FRAMEBUFFER_SRGB);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  Image image(s.width, s.height);
  glReadPixels(0, 0, s.width, s.height, GL_RGB, GL_UNSIGNED_BYTE, image.rgb.data());
  checkGl("Renderer::render");
  r.timings.readback_s = secondsSince(read_start);
  return image;
}

const RenderSettings& Renderer::settings() const {
  return impl_->settings;
}
const RenderTimings& Renderer::lastTimings() const {
  return impl_->timings;
}

std::string Renderer::description() const {
  return impl_->context.platform() + ": " + impl_->context.renderer() + ", " +
         impl_->context.version() + ", " + std::to_string(impl_->samples) + "x MSAA";
}

}  // namespace intent::engine
