#version 450
// A post-process edge filter on the resolved one-sample picture (antialiasing at one sample), in
// the manner of FXAA's fast variant. Where the luma around a pixel varies more than
// a threshold, the pixel is replaced by a blend of the picture sampled along the edge: the edge's
// direction is the luma gradient turned a quarter, its length bounded by kSpan pixels. Pixels
// without an edge are not written: the readback copy already holds their bytes exactly.
//
// The picture is the sRGB colour image, so samples arrive in linear light and are blended there
// (premultiplied alpha blends as it is); the result is encoded back to sRGB bytes into the
// readback buffer (RGBA8, rows top first, as OffscreenTarget's copy leaves it).
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D picture;  // linear filtering, clamped at the border
layout(std430, set = 0, binding = 1) writeonly buffer Readback { uint texels[]; };

layout(push_constant) uniform Push {
  uvec2 size;
  vec2 texel;  // 1 / size
} pc;

const float kEdgeThreshold = 0.125;    // of the brightest neighbour's luma
const float kEdgeThresholdMin = 0.03;  // darker contrasts are noise, not edges
const float kSpan = 8.0;               // pixels along the edge, at most
const float kReduceMul = 1.0 / 8.0;
const float kReduceMin = 1.0 / 128.0;

// Perceptual luma: a square root of linear luminance, near enough to sRGB's curve.
float luma(vec4 c) { return sqrt(dot(c.rgb, vec3(0.299, 0.587, 0.114))); }

vec3 encode(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

vec4 at(vec2 uv) { return textureLod(picture, uv, 0.0); }

void main() {
  const uvec2 p = gl_GlobalInvocationID.xy;
  if (p.x >= pc.size.x || p.y >= pc.size.y) return;
  const vec2 uv = (vec2(p) + 0.5) * pc.texel;
  // The centre and its diagonal neighbours unfiltered (texelFetch, clamped at the border by hand):
  // on lavapipe a filtered sample costs several times as much, and most pixels stop here.
  const ivec2 c = ivec2(p), last = ivec2(pc.size) - 1;
  const float m = luma(texelFetch(picture, c, 0));
  const float nw = luma(texelFetch(picture, clamp(c + ivec2(-1, -1), ivec2(0), last), 0));
  const float ne = luma(texelFetch(picture, clamp(c + ivec2(1, -1), ivec2(0), last), 0));
  const float sw = luma(texelFetch(picture, clamp(c + ivec2(-1, 1), ivec2(0), last), 0));
  const float se = luma(texelFetch(picture, clamp(c + ivec2(1, 1), ivec2(0), last), 0));
  const float lo = min(m, min(min(nw, ne), min(sw, se))), hi = max(m, max(max(nw, ne), max(sw, se)));
  if (hi - lo < max(kEdgeThresholdMin, hi * kEdgeThreshold)) return;  // no edge here

  // The gradient turned a quarter points along the edge.
  vec2 along = vec2((sw + se) - (nw + ne), (nw + sw) - (ne + se));
  const float reduce = max((nw + ne + sw + se) * 0.25 * kReduceMul, kReduceMin);
  along = clamp(along / (min(abs(along.x), abs(along.y)) + reduce), vec2(-kSpan), vec2(kSpan)) * pc.texel;
  // Two taps near the pixel, and two more further out; the wider blend unless it overshoots the
  // local range (then it crossed into another feature).
  const vec4 inner = 0.5 * (at(uv - along / 6.0) + at(uv + along / 6.0));
  const vec4 outer = 0.5 * inner + 0.25 * (at(uv - along * 0.5) + at(uv + along * 0.5));
  const float o = luma(outer);
  const vec4 result = (o < lo || o > hi) ? inner : outer;
  const uvec4 bytes = uvec4(round(vec4(encode(result.rgb), clamp(result.a, 0.0, 1.0)) * 255.0));
  texels[p.y * pc.size.x + p.x] = bytes.r | (bytes.g << 8) | (bytes.b << 16) | (bytes.a << 24);
}
