#version 450 core
// Main pass for meshes: base colour (x texture) lit by a shadowed key light, a sky/ground
// hemisphere fill and a rim light; written linear into an sRGB framebuffer.
// Variants: ALPHA_TEST discards texels under 5% alpha (cut-out textures; the others have no
// discard, so the depth test can reject hidden fragments before they are shaded); BLEND
// writes premultiplied colour for transparent materials (glass), blended over what is drawn.

in vec3 v_world_position;
in vec3 v_world_normal;
in vec2 v_uv;
in vec4 v_light_clip;

uniform vec4 u_base_color;          // linear RGBA (material x instance tint)
uniform float u_roughness;
uniform sampler2D u_base_texture;   // sRGB base-colour texture
uniform bool u_textured;            // false: the material has no texture (skip the costly fetch)
uniform sampler2DShadow u_shadow_map;
uniform vec3 u_light_to;            // unit vector towards the key light
uniform float u_light_intensity;
uniform vec3 u_camera_position;
uniform vec2 u_shadow_texel;        // 1 / shadow map size
uniform bool u_shadowed;            // false: no shadow map this frame (preview without shadows)

out vec4 out_color;

#ifndef SHADOW_TAPS
#define SHADOW_TAPS 4  // the renderer defines 1 for previews
#endif

// Fraction of the key light reaching this point: four rotated-grid taps of hardware-filtered
// depth comparisons (each a 2x2 bilinear PCF): a soft ~3-texel penumbra at 16 compares.
float keyLightVisibility(vec3 normal) {
  vec3 ndc = v_light_clip.xyz / v_light_clip.w;
  vec3 coord = ndc * 0.5 + 0.5;
  if (!u_shadowed || any(lessThan(coord.xy, vec2(0.0))) || any(greaterThan(coord.xy, vec2(1.0))) ||
      coord.z > 1.0)
    return 1.0;
  // Slope-scaled bias against acne on surfaces grazing the light.
  float cos_light = clamp(dot(normal, u_light_to), 0.0, 1.0);
  float bias = 0.0004 + 0.0012 * sqrt(1.0 - cos_light * cos_light) / max(cos_light, 0.2);
  float lit = 0.0;
#if SHADOW_TAPS == 1
  // Preview: one hardware 2x2 comparison (a 1-texel penumbra).
  return texture(u_shadow_map, vec3(coord.xy, coord.z - bias));
#else
  const vec2 taps[4] = vec2[](vec2(-0.7, -0.3), vec2(0.3, -0.7), vec2(0.7, 0.3), vec2(-0.3, 0.7));
  for (int i = 0; i < 4; ++i)
    lit += texture(u_shadow_map, vec3(coord.xy + taps[i] * u_shadow_texel * 1.6, coord.z - bias));
  return lit * 0.25;
#endif
}

void main() {
  vec4 base = u_textured ? u_base_color * texture(u_base_texture, v_uv) : u_base_color;
#ifdef ALPHA_TEST
  if (base.a < 0.05) discard;
#endif
  vec3 normal = normalize(v_world_normal);
  vec3 to_eye = normalize(u_camera_position - v_world_position);
  if (dot(normal, to_eye) < 0.0) normal = -normal;  // two-sided: thin props show both faces

  float diffuse = max(dot(normal, u_light_to), 0.0);
  // Surfaces facing away from the key light need no shadow lookups (the costly part on llvmpipe).
  float visibility = diffuse > 0.0 ? keyLightVisibility(normal) : 0.0;
  vec3 half_vector = normalize(u_light_to + to_eye);
  float shininess = mix(96.0, 4.0, clamp(u_roughness, 0.0, 1.0));
  float specular = pow(max(dot(normal, half_vector), 0.0), shininess) * (1.0 - u_roughness) * 0.6;

  vec3 sky = vec3(0.50, 0.56, 0.66), ground = vec3(0.30, 0.26, 0.22);
  vec3 hemisphere = mix(ground, sky, normal.z * 0.5 + 0.5);
  vec3 rim_to = normalize(vec3(0.6, 0.8, 0.35));
  float rim = max(dot(normal, rim_to), 0.0) * 0.35;

  vec3 key = vec3(1.0, 0.96, 0.90) * u_light_intensity * visibility;
  vec3 color = base.rgb * (key * diffuse + hemisphere * 0.5 + vec3(0.75, 0.8, 0.9) * rim) +
               key * specular;
  // Gentle filmic shoulder so highlights roll off instead of clipping.
  color = color / (1.0 + 0.15 * color);
#ifdef BLEND
  // Premultiplied: the surface covers `a` of what is behind it; highlights add on top.
  vec3 lit = base.rgb * (key * diffuse + hemisphere * 0.5 + vec3(0.75, 0.8, 0.9) * rim);
  lit = lit / (1.0 + 0.15 * lit);
  vec3 highlight = key * specular;
  out_color = vec4(lit * base.a + highlight / (1.0 + 0.15 * highlight), base.a);
#else
  out_color = vec4(color, 1.0);
#endif
}
