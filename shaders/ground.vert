#version 450 core
// The ground plane: one large quad at z = u_height, made from gl_VertexID (no buffers).
uniform mat4 u_clip_from_world;
uniform mat4 u_light_clip_from_world;
uniform float u_height;
uniform vec2 u_centre;
uniform float u_half_size;

out vec3 v_world_position;
out vec4 v_light_clip;

void main() {
  const vec2 corners[4] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(-1, 1), vec2(1, 1));
  vec4 world = vec4(u_centre + corners[gl_VertexID] * u_half_size, u_height, 1.0);
  v_world_position = world.xyz;
  v_light_clip = u_light_clip_from_world * world;
  gl_Position = u_clip_from_world * world;
}
