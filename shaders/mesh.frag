#version 450
// Lambert plus Blinn-Phong from up to kMaxLights directional lights and an ambient term, in
// linear colour. Back faces (open meshes show their inside) are lit with the normal turned
// toward the viewer and darkened a little, so holes read as insides, not as black.
#extension GL_GOOGLE_include_directive : require
#include "mesh_interface.glsl"

layout(set = 0, binding = 1) uniform sampler2D diffuseTexture;
layout(push_constant, std430) uniform Material {
  vec4 color;  // linear rgb, a unused
} material;
// Specialized per pipeline (gpu/mesh_pipeline.hpp): on lavapipe a loop over a uniform count,
// and a texture read behind a uniform branch, cost nearly as much when they do nothing (the
// bunny's draw: 19 % for the loop, 12 % for the texture and its coordinates; bench/draw_notes.md).
layout(constant_id = 0) const uint LIGHTS = 1u;
layout(constant_id = 1) const bool TEXTURED = false;
layout(constant_id = 4) const bool COLORED = false;  // vertex colours (glTF's COLOR_0)

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec3 vertexColor;

layout(location = 0) out vec4 outColor;

const float kSpecular = 0.25;

// x^48, the Blinn-Phong exponent, by squaring: on lavapipe pow() is an exp2/log2 pair of
// polynomial approximations per lane, several times the cost of these six multiplies.
float shininess48(float x) {
  float x2 = x * x;
  float x4 = x2 * x2;
  float x8 = x4 * x4;
  float x16 = x8 * x8;
  return x16 * x16 * x16;
}
const float kBackFaceShade = 0.7;

void main() {
  vec3 n = normalize(worldNormal);
  float shade = 1.0;
  if (!gl_FrontFacing) {
    n = -n;
    shade = kBackFaceShade;
  }
  vec3 base = material.color.rgb;
  if (TEXTURED) base *= texture(diffuseTexture, uv).rgb;
  if (COLORED) base *= vertexColor;
  vec3 toEye = normalize(frame.eye.xyz - worldPosition);

  vec3 color = frame.ambient.rgb * base;
  for (uint i = 0u; i < LIGHTS; ++i) {
    vec3 toLight = frame.toLight[i].xyz;
    float diffuse = max(dot(n, toLight), 0.0);
    vec3 halfway = normalize(toLight + toEye);
    float specular = diffuse > 0.0 ? shininess48(max(dot(n, halfway), 0.0)) : 0.0;
    color += frame.lightColor[i].rgb * (base * diffuse + kSpecular * specular);
  }
  outColor = vec4(color * shade, 1.0);
}
