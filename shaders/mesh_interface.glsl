// What mesh.vert and mesh.frag share with the host (renderer/gpu/mesh_pipeline.hpp, std140):
// the frame's camera and lights in set 0, binding 0; the material's texture in binding 1; the
// draw's material in push constants. Colours are linear (the host decodes sRGB); the colour
// attachment is an sRGB format, so the hardware encodes on write.

const uint kMaxLights = 4u;

layout(set = 0, binding = 0, std140) uniform Frame {
  mat4 viewProjection;  // world -> Vulkan clip space (y down, depth 0..1)
  vec4 eye;             // world-space camera position, w unused
  vec4 ambient;         // linear rgb
  vec4 toLight[kMaxLights];         // world space, unit, toward each light; w unused
  vec4 lightColor[kMaxLights];      // linear rgb times intensity
  uvec4 counts;                     // x: lights in use (also the pipeline's LIGHTS)
} frame;

layout(push_constant, std430) uniform Material {
  vec4 color;  // linear rgb, a unused
} material;
