#include "engine/render/renderer.hpp"

#include <GL/glcorearb.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstring>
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
};

struct GpuModel {
  Model cpu;
  std::vector<GpuMesh> meshes;
  std::vector<GlTexture> textures;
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

  ShaderProgram static_program, skinned_program, static_depth, skinned_depth, ground_program;
  GlFramebuffer msaa_fbo, resolve_fbo, shadow_fbo;
  GlRenderbuffer msaa_color, msaa_depth, resolve_color;
  GlTexture shadow_map, white_texture;
  GlVertexArray empty_vao;
  GlBuffer joint_buffer;
  std::vector<std::unique_ptr<GpuModel>> models;

  explicit Impl(const RenderSettings& s);
  void createTargets();
  GpuMesh uploadMesh(const Mesh& mesh);
  GlTexture uploadTexture(const TextureImage& image);
  void drawMeshes(const Scene& scene, bool depth_only, const Eigen::Matrix4f& clip_from_world,
                  const Eigen::Matrix4f& light_clip_from_world);
};

Renderer::Impl::Impl(const RenderSettings& s) : settings(s) {
  if (settings.width <= 0 || settings.height <= 0 || settings.width > 16384 ||
      settings.height > 16384)
    throw GpuError("image size " + std::to_string(settings.width) + "x" +
                   std::to_string(settings.height) + " is outside 1..16384");
  static_program = ShaderProgram(loadProgram("mesh.vert", "mesh.frag"));
  skinned_program = ShaderProgram(loadProgram("mesh.vert", "mesh.frag", "#define SKINNED 1\n"));
  static_depth = ShaderProgram(loadProgram("mesh.vert", "depth.frag", "#define DEPTH_ONLY 1\n"));
  skinned_depth = ShaderProgram(
      loadProgram("mesh.vert", "depth.frag", "#define DEPTH_ONLY 1\n#define SKINNED 1\n"));
  ground_program = ShaderProgram(loadProgram("ground.vert", "ground.frag"));
  for (ShaderProgram* p : {&static_program, &skinned_program, &ground_program}) {
    p->set("u_base_texture", static_cast<int>(kBaseTextureUnit));
    p->set("u_shadow_map", static_cast<int>(kShadowUnit));
  }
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

  msaa_color = GlRenderbuffer::create();
  msaa_depth = GlRenderbuffer::create();
  glNamedRenderbufferStorageMultisample(msaa_color.get(), samples, GL_SRGB8_ALPHA8, w, h);
  glNamedRenderbufferStorageMultisample(msaa_depth.get(), samples, GL_DEPTH_COMPONENT24, w, h);
  msaa_fbo = GlFramebuffer::create();
  glNamedFramebufferRenderbuffer(msaa_fbo.get(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                 msaa_color.get());
  glNamedFramebufferRenderbuffer(msaa_fbo.get(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                 msaa_depth.get());

  resolve_color = GlRenderbuffer::create();
  glNamedRenderbufferStorage(resolve_color.get(), GL_SRGB8_ALPHA8, w, h);
  resolve_fbo = GlFramebuffer::create();
  glNamedFramebufferRenderbuffer(resolve_fbo.get(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                 resolve_color.get());

  const int s = settings.shadow_map_size;
  shadow_map = GlTexture(GL_TEXTURE_2D);
  glTextureStorage2D(shadow_map.get(), 1, GL_DEPTH_COMPONENT32F, s, s);
  glTextureParameteri(shadow_map.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(shadow_map.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(shadow_map.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(shadow_map.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTextureParameteri(shadow_map.get(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTextureParameteri(shadow_map.get(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  shadow_fbo = GlFramebuffer::create();
  glNamedFramebufferTexture(shadow_fbo.get(), GL_DEPTH_ATTACHMENT, shadow_map.get(), 0);
  glNamedFramebufferDrawBuffer(shadow_fbo.get(), GL_NONE);
  glNamedFramebufferReadBuffer(shadow_fbo.get(), GL_NONE);

  for (GLuint fbo : {msaa_fbo.get(), resolve_fbo.get(), shadow_fbo.get()}) {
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

void Renderer::Impl::drawMeshes(const Scene& scene, bool depth_only,
                                const Eigen::Matrix4f& clip_from_world,
                                const Eigen::Matrix4f& light_clip_from_world) {
  ShaderProgram& static_p = depth_only ? static_depth : static_program;
  ShaderProgram& skinned_p = depth_only ? skinned_depth : skinned_program;
  for (ShaderProgram* p : {&static_p, &skinned_p}) {
    p->set("u_clip_from_world", clip_from_world);
    p->set("u_light_clip_from_world", light_clip_from_world);
  }
  for (const SceneInstance& instance : scene.instances) {
    const GpuModel& model = *models.at(static_cast<size_t>(instance.model));
    std::vector<Eigen::Affine3f> rest;
    const std::vector<Eigen::Affine3f>* nodes = &instance.node_transforms;
    if (nodes->empty()) {
      rest = Pose(model.cpu).worldTransforms();
      nodes = &rest;
    }
    for (const GpuMesh& mesh : model.meshes) {
      ShaderProgram& program = mesh.skin >= 0 ? skinned_p : static_p;
      glUseProgram(program.id());
      if (mesh.skin >= 0) {
        const auto joints = skinMatrices(model.cpu.skins[static_cast<size_t>(mesh.skin)], *nodes);
        glNamedBufferData(joint_buffer.get(),
                          static_cast<GLsizeiptr>(joints.size() * sizeof(Eigen::Matrix4f)),
                          joints.data(), GL_STREAM_DRAW);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kJointBinding, joint_buffer.get());
      }
      // Skinned vertices arrive in model space; static ones in their node's space.
      const Eigen::Matrix4f world_from_mesh =
          mesh.skin >= 0 ? instance.world_from_model.matrix()
                         : Eigen::Matrix4f(instance.world_from_model.matrix() *
                                           (*nodes)[static_cast<size_t>(mesh.node)].matrix());
      program.set("u_world_from_mesh", world_from_mesh);
      if (!depth_only)
        program.set("u_normal_from_mesh",
                    Eigen::Matrix3f(world_from_mesh.topLeftCorner<3, 3>().inverse().transpose()));
      if (!depth_only) {
        Material material;
        if (mesh.material >= 0 && mesh.material < static_cast<int>(model.cpu.materials.size()))
          material = model.cpu.materials[static_cast<size_t>(mesh.material)];
        program.set("u_base_color",
                    Eigen::Vector4f(material.base_color.cwiseProduct(instance.tint)));
        program.set("u_roughness", material.roughness);
        const bool textured =
            material.texture >= 0 && material.texture < static_cast<int>(model.textures.size());
        program.set("u_textured", textured ? 1 : 0);
        glBindTextureUnit(kBaseTextureUnit,
                          textured ? model.textures[static_cast<size_t>(material.texture)].get()
                                   : white_texture.get());
      }
      glBindVertexArray(mesh.vao.get());
      glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    }
  }
}

Renderer::Renderer(const RenderSettings& settings) : impl_(std::make_unique<Impl>(settings)) {}
Renderer::~Renderer() = default;

ModelHandle Renderer::upload(const Model& model) {
  auto gpu = std::make_unique<GpuModel>();
  gpu->cpu = model;
  for (const TextureImage& image : model.textures)
    gpu->textures.push_back(impl_->uploadTexture(image));
  for (const Mesh& mesh : model.meshes) gpu->meshes.push_back(impl_->uploadMesh(mesh));
  checkGl("model upload");
  impl_->models.push_back(std::move(gpu));
  return static_cast<ModelHandle>(impl_->models.size() - 1);
}

const Model& Renderer::model(ModelHandle handle) const {
  return impl_->models.at(static_cast<size_t>(handle))->cpu;
}

Eigen::AlignedBox3f Renderer::bounds(const Scene& scene) const {
  Eigen::AlignedBox3f box;
  for (const SceneInstance& instance : scene.instances) {
    const Model& m = model(instance.model);
    const auto local = modelBounds(
        m, instance.node_transforms.empty() ? Pose(m).worldTransforms() : instance.node_transforms);
    for (int corner = 0; corner < 8; ++corner)
      box.extend(instance.world_from_model *
                 local.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)));
  }
  return box;
}

Image Renderer::render(const Scene& scene, const Camera& camera) {
  Impl& r = *impl_;
  const RenderSettings& s = r.settings;
  const auto start = Clock::now();
  const Eigen::Vector3f light_to = s.key_light_from.normalized();

  // Fit the light's orthographic frustum around the scene and the shadows it casts on the ground.
  Eigen::AlignedBox3f box = bounds(scene);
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
  glDisable(GL_CULL_FACE);

  // Pass 1: shadow map.
  glBindFramebuffer(GL_FRAMEBUFFER, r.shadow_fbo.get());
  glViewport(0, 0, s.shadow_map_size, s.shadow_map_size);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 3.0f);
  r.drawMeshes(scene, true, light_clip_from_world, light_clip_from_world);
  glDisable(GL_POLYGON_OFFSET_FILL);

  // Pass 2: lit scene into the multisampled sRGB target.
  const float aspect = static_cast<float>(s.width) / static_cast<float>(s.height);
  const Eigen::Matrix4f clip_from_world = camera.projection(aspect) * camera.view();
  glBindFramebuffer(GL_FRAMEBUFFER, r.msaa_fbo.get());
  glViewport(0, 0, s.width, s.height);
  glEnable(GL_FRAMEBUFFER_SRGB);
  glClearColor(s.background.x(), s.background.y(), s.background.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glBindTextureUnit(kShadowUnit, r.shadow_map.get());
  const Eigen::Vector2f texel =
      Eigen::Vector2f::Constant(1.0f / static_cast<float>(s.shadow_map_size));
  for (ShaderProgram* p : {&r.static_program, &r.skinned_program, &r.ground_program}) {
    p->set("u_light_to", light_to);
    p->set("u_light_intensity", s.key_light_intensity);
    p->set("u_camera_position", camera.position);
    p->set("u_shadow_texel", texel);
  }
  r.drawMeshes(scene, false, clip_from_world, light_clip_from_world);
  // The ground last: the depth test rejects what the meshes cover before it is shaded.
  if (s.ground) {
    ShaderProgram& g = r.ground_program;
    const float fade = std::max(8.0f * std::max(0.5f * box.diagonal().norm(), 0.5f),
                                (camera.position - camera.look_at).norm() * 2.5f);
    g.set("u_clip_from_world", clip_from_world);
    g.set("u_light_clip_from_world", light_clip_from_world);
    g.set("u_height", s.ground_height_m);
    g.set("u_centre", Eigen::Vector2f(camera.look_at.head<2>()));
    g.set("u_half_size", fade);
    g.set("u_fade_radius", fade);
    g.set("u_background", s.background);
    glUseProgram(g.id());
    glBindVertexArray(r.empty_vao.get());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
  glFinish();
  r.timings.draw_s = secondsSince(start);

  // Pass 3: resolve the samples (in linear space: FRAMEBUFFER_SRGB is on) and read back.
  const auto read_start = Clock::now();
  glBlitNamedFramebuffer(r.msaa_fbo.get(), r.resolve_fbo.get(), 0, 0, s.width, s.height, 0, 0,
                         s.width, s.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glDisable(GL_FRAMEBUFFER_SRGB);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, r.resolve_fbo.get());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  Image flipped(s.width, s.height);
  glReadPixels(0, 0, s.width, s.height, GL_RGB, GL_UNSIGNED_BYTE, flipped.rgb.data());
  checkGl("Renderer::render");
  // GL rows are bottom-first; images are top-first.
  Image image(s.width, s.height);
  const size_t row = static_cast<size_t>(s.width) * 3;
  for (int y = 0; y < s.height; ++y)
    std::memcpy(&image.rgb[static_cast<size_t>(y) * row],
                &flipped.rgb[static_cast<size_t>(s.height - 1 - y) * row], row);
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
