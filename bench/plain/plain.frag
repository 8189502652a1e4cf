#version 450
// Lambert from one fixed directional light plus ambient, both faces lit alike.
layout(location = 0) in vec3 normal;
layout(location = 0) out vec4 outColor;

void main() {
  const vec3 toLight = normalize(vec3(0.4, 0.8, 0.6));
  const float diffuse = abs(dot(normalize(normal), toLight));
  outColor = vec4(vec3(0.05 + 0.8 * diffuse), 1.0);
}
