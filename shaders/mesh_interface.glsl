// What mesh.vert, mesh.frag and surface.frag share with the host (renderer/gpu/mesh_pipeline.hpp,
// std140): the frame's camera and lights in set 0, binding 0; the material's texture in binding 1.
// The push constants, 16 bytes, are each fragment shader's own: mesh.frag's material colour,
// surface.frag's object id. Colours are linear (the host decodes sRGB); the colour
// attachment is an sRGB format, so the hardware encodes on write.

const uint kMaxLights = 4u;

layout(set = 0, binding = 0, std140) uniform Frame {
  mat4 viewProjection;  // world -> Vulkan clip space (y down, depth 0..1)
  vec4 eye;             // world-space camera position, w unused
  vec4 ambient;         // linear rgb
  vec4 toLight[kMaxLights];         // world space, unit, toward each light; w unused
  vec4 lightColor[kMaxLights];      // linear rgb times intensity
  uvec4 counts;                     // x: lights in use (also the pipeline's LIGHTS)
  vec4 viewAxis;                    // world space, unit: where the camera looks (surface.frag)
  vec4 depthRange;                  // x near, y far: the frame's depth planes (surface_view.frag)
} frame;
