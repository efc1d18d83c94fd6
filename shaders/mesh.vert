#version 450 core
// Every mesh, static or skinned, in the shadow pass (DEPTH_ONLY) and the main pass.
// Skinned meshes (SKINNED) blend up to four joint matrices from the `joints` buffer:
// linear blend skinning, p' = sum_k w_k * M_k * p with M_k = model_from_joint * inverse_bind.

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in uvec4 in_joints;
layout(location = 4) in vec4 in_weights;

uniform mat4 u_world_from_mesh;   // static: world_from_model * model_from_node; skinned: world_from_model
uniform mat4 u_clip_from_world;   // camera (main pass) or light (shadow pass)
uniform mat4 u_light_clip_from_world;
uniform mat3 u_normal_from_mesh;   // inverse transpose of u_world_from_mesh's 3x3 part (computed once per draw)

#ifdef SKINNED
layout(std430, binding = 0) readonly buffer Joints { mat4 joint_matrices[]; };
#endif

out vec3 v_world_position;
out vec3 v_world_normal;
out vec2 v_uv;
out vec4 v_light_clip;

void main() {
  vec4 position = vec4(in_position, 1.0);
  vec3 normal = in_normal;
#ifdef SKINNED
  mat4 skin = in_weights.x * joint_matrices[in_joints.x] + in_weights.y * joint_matrices[in_joints.y] +
              in_weights.z * joint_matrices[in_joints.z] + in_weights.w * joint_matrices[in_joints.w];
  position = skin * position;
  normal = mat3(skin) * normal;
#endif
  vec4 world = u_world_from_mesh * position;
  gl_Position = u_clip_from_world * world;
#ifndef DEPTH_ONLY
  v_world_position = world.xyz;
  // The inverse transpose keeps normals perpendicular under non-uniform scale.
  v_world_normal = u_normal_from_mesh * normal;
  v_uv = in_uv;
  v_light_clip = u_light_clip_from_world * world;
#endif
}
