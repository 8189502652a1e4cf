// The body of mesh.vert and mesh_colored.vert.
#include "mesh_interface.glsl"

layout(location = 0) in vec4 inPosition;  // world space; w holds the object index bits
layout(location = 1) in vec4 inNormal;    // world space (unit, or scaled by a glTF node's shear: normalized later)
layout(location = 2) in vec2 inUv;
#ifdef VERTEX_COLORS
layout(location = 3) in vec4 inColor;  // linear (binding 2)
#endif

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 uv;  // written only when TEXTURED: otherwise nothing reads it
layout(location = 3) out vec3 vertexColor;

layout(constant_id = 1) const bool TEXTURED = false;

void main() {
  worldPosition = inPosition.xyz;
  worldNormal = inNormal.xyz;
#ifdef VERTEX_COLORS
  vertexColor = inColor.rgb;
#else
  vertexColor = vec3(1.0);
#endif
  if (TEXTURED) uv = vec2(inUv.x, 1.0 - inUv.y);  // OBJ: v = 0 at the bottom; texture rows are stored top first
  gl_Position = frame.viewProjection * vec4(inPosition.xyz, 1.0);
}
