#version 450
// The viewer's look at the surface outputs (its V key), drawn into the picture's own target in
// place of the lit colour. SHOW 1: depth as grey, white at the frame's near plane and black at
// its far plane; 2: the normal as the normal PNG writes it (n·0.5 + 0.5, decoded here because the
// sRGB attachment encodes again); 3: each object id in a colour of its own.
#extension GL_GOOGLE_include_directive : require
#include "mesh_interface.glsl"
#include "surface_common.glsl"

layout(constant_id = 3) const uint SHOW = 1u;

layout(location = 0) out vec4 outColor;

vec3 linearFromSrgb(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

// Hues a golden angle apart: neighbouring ids look different.
vec3 idColor(uint id) {
  float h = fract(float(id) * 0.6180339887) * 6.0;
  vec3 rgb = clamp(abs(mod(h + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
  return mix(vec3(1.0), rgb, 0.7) * 0.95;
}

void main() {
  vec3 shown;
  if (SHOW == 1u) {
    float near = frame.depthRange.x, far = frame.depthRange.y;
    shown = vec3(1.0 - clamp((surfaceDepth() - near) / (far - near), 0.0, 1.0));
  } else if (SHOW == 2u) {
    shown = facingNormal() * 0.5 + 0.5;
  } else {
    shown = idColor(surface.object.x);
  }
  outColor = vec4(linearFromSrgb(shown), 1.0);
}
