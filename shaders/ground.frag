#version 450 core
// The ground: a neutral floor with a faint 10 cm / 1 m grid for judging distances, receiving
// the key light's shadows, fading into the background far away.
in vec3 v_world_position;
in vec4 v_light_clip;

uniform sampler2DShadow u_shadow_map;
uniform vec3 u_light_to;
uniform float u_light_intensity;
uniform vec3 u_camera_position;
uniform vec2 u_shadow_texel;
uniform vec3 u_background;
uniform float u_fade_radius;
uniform bool u_shadowed;  // false: no shadow map this frame

out vec4 out_color;

#ifndef SHADOW_TAPS
#define SHADOW_TAPS 4  // the renderer defines 1 for previews
#endif

float keyLightVisibility() {
  vec3 coord = (v_light_clip.xyz / v_light_clip.w) * 0.5 + 0.5;
  if (!u_shadowed || any(lessThan(coord.xy, vec2(0.0))) || any(greaterThan(coord.xy, vec2(1.0))) ||
      coord.z > 1.0)
    return 1.0;
  float lit = 0.0;
#if SHADOW_TAPS == 1
  // Preview: one hardware 2x2 comparison (a 1-texel penumbra).
  return texture(u_shadow_map, vec3(coord.xy, coord.z - 0.0006));
#else
  const vec2 taps[4] = vec2[](vec2(-0.7, -0.3), vec2(0.3, -0.7), vec2(0.7, 0.3), vec2(-0.3, 0.7));
  for (int i = 0; i < 4; ++i)
    lit += texture(u_shadow_map, vec3(coord.xy + taps[i] * u_shadow_texel * 1.6, coord.z - 0.0006));
  return lit * 0.25;
#endif
}

// Anti-aliased grid line intensity for a grid of `spacing` metres.
float gridLine(vec2 p, float spacing, float width_px) {
  vec2 cell = p / spacing;
  vec2 derivative = fwidth(cell);
  vec2 distance_px = abs(fract(cell - 0.5) - 0.5) / max(derivative, vec2(1e-6));
  return 1.0 - clamp(min(distance_px.x, distance_px.y) / width_px, 0.0, 1.0);
}

void main() {
  vec2 p = v_world_position.xy;
  vec3 albedo = vec3(0.34, 0.33, 0.32);
  albedo *= 1.0 - 0.10 * gridLine(p, 0.1, 0.8) - 0.22 * gridLine(p, 1.0, 1.2);
  float visibility = keyLightVisibility();
  float diffuse = max(u_light_to.z, 0.0);
  vec3 key = vec3(1.0, 0.96, 0.90) * u_light_intensity * visibility * diffuse;
  vec3 color = albedo * (key + vec3(0.50, 0.56, 0.66) * 0.5);
  color = color / (1.0 + 0.15 * color);
  float fade = smoothstep(0.6 * u_fade_radius, u_fade_radius, length(p - u_camera_position.xy));
  out_color = vec4(mix(color, u_background, fade), 1.0);
}
