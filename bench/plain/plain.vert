#version 450
// The plain baseline's vertex shader: world-space position and normal in, clip position and the
// normal out. Nothing else: it is the floor Orbit's draw is measured against.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec3 normal;
layout(push_constant) uniform Push { mat4 viewProjection; } pc;

void main() {
  normal = inNormal;
  gl_Position = pc.viewProjection * vec4(inPosition, 1.0);
}
