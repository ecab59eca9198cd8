#pragma once
// GLSL 3.30 core sources of the single scene program: Blinn-Phong with two directional
// lights, optional texture (uv in metres / tile size), and a label written to the second
// colour attachment. Per-vertex colour and label offset are used for the human mesh.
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
out vec3 v_pos_W;
out vec3 v_normal_W;
out vec2 v_uv;
out vec3 v_color;
flat out uint v_label;
void main() {
  v_pos_W = (u_world_from_model * vec4(a_position, 1.0)).xyz;
  v_normal_W = u_normal_matrix * a_normal;
  v_uv = a_uv;
  v_color = a_color;
  v_label = u_per_vertex ? u_label + a_part : u_label;
  gl_Position = u_clip_from_model * vec4(a_position, 1.0);
}
)";

inline constexpr const char* kFragment = R"(#version 330 core
in vec3 v_pos_W;
in vec3 v_normal_W;
in vec2 v_uv;
in vec3 v_color;
flat in uint v_label;
uniform bool u_per_vertex;
uniform vec3 u_color;
uniform bool u_textured;
uniform sampler2D u_texture;
uniform float u_inv_tile;
uniform vec3 u_eye_W;
uniform vec3 u_key_dir_W;
uniform vec3 u_fill_dir_W;
uniform vec4 u_light;  // ambient, key, fill, specular
uniform float u_shininess;
layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_label;
void main() {
  vec3 base = u_per_vertex ? v_color : u_color;
  if (u_textured) base *= texture(u_texture, v_uv * u_inv_tile).rgb;
  vec3 n = normalize(v_normal_W);
  if (!gl_FrontFacing) n = -n;
  float key = max(dot(n, u_key_dir_W), 0.0);
  float fill = max(dot(n, u_fill_dir_W), 0.0);
  vec3 v = normalize(u_eye_W - v_pos_W);
  vec3 h = normalize(u_key_dir_W + v);
  float spec = key > 0.0 ? pow(max(dot(n, h), 0.0), u_shininess) : 0.0;
  vec3 c = base * (u_light.x + u_light.y * key + u_light.z * fill) + vec3(u_light.w * spec);
  o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
  o_label = v_label;
}
)";

}  // namespace ppsbed::sim::render::shaders
