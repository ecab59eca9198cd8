#pragma once
// GLSL 3.30 core sources of the single scene program.
//
// Lighting is evaluated per vertex (Gouraud): two directional lights, ambient and a
// Blinn-Phong highlight, normals flipped towards the eye (two-sided). The fragment stage only
// multiplies by the texture and writes colour and label. On llvmpipe the fragment stage is
// the cost (every interpolated varying is paid per pixel): per-vertex lighting cut a stereo
// frame of the full scene by more than half, and for the room's planar surfaces under
// directional lights it is exact; the human's and robot's triangles cover a few pixels each.
// Per-vertex colour and label offset are used for the human mesh.
namespace ppsbed::sim::render::shaders {

inline constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec3 a_color;
layout(location = 4) in uint a_part;
uniform mat4 u_clip_from_model;
uniform mat4 u_world_from_model;
uniform mat3 u_normal_matrix;
uniform bool u_per_vertex;
uniform uint u_label;
uniform vec3 u_color;
uniform float u_inv_tile;
uniform vec3 u_eye_W;
uniform vec3 u_key_dir_W;
uniform vec3 u_fill_dir_W;
uniform vec4 u_light;  // ambient, key, fill, specular
uniform float u_shininess;
out vec3 v_shade;
out vec2 v_uv;
flat out uint v_label;
void main() {
  vec3 p_W = (u_world_from_model * vec4(a_position, 1.0)).xyz;
  vec3 n = normalize(u_normal_matrix * a_normal);
  vec3 to_eye = normalize(u_eye_W - p_W);
  if (dot(n, to_eye) < 0.0) n = -n;
  float key = max(dot(n, u_key_dir_W), 0.0);
  float fill = max(dot(n, u_fill_dir_W), 0.0);
  vec3 base = u_per_vertex ? a_color : u_color;
  vec3 c = base * (u_light.x + u_light.y * key + u_light.z * fill);
  if (u_light.w > 0.0 && key > 0.0) {
    vec3 h = normalize(u_key_dir_W + to_eye);
    c += vec3(u_light.w * pow(max(dot(n, h), 0.0), u_shininess));
  }
  v_shade = c;
  v_uv = a_uv * u_inv_tile;
  v_label = u_per_vertex ? u_label + a_part : u_label;
  gl_Position = u_clip_from_model * vec4(a_position, 1.0);
}
)";

inline constexpr const char* kFragment = R"(#version 330 core
in vec3 v_shade;
in vec2 v_uv;
flat in uint v_label;
uniform bool u_textured;
uniform sampler2D u_texture;
layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_label;
void main() {
  vec3 c = v_shade;
  if (u_textured) c *= texture(u_texture, v_uv).rgb;
  o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
  o_label = v_label;
}
)";

}  // namespace ppsbed::sim::render::shaders
