#pragma once
// glTF 2.0 files for the tests, written by hand: a binary buffer with a view and an accessor for
// each array appended, and the JSON document around it, as a .gltf with the buffer as a data
// URI or as a .glb. And the specification's transforms written out: the rotation matrix of a
// unit quaternion, T·R·S from glTF's [x, y, z, w].

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace orbit::testing {

using nlohmann::json;

inline std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (std::uint32_t(bytes[i]) << 16) | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) |
                            (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

/// A binary glTF container: the 12-byte header, the JSON chunk (padded with spaces) and the
/// BIN chunk (padded with zeros), as the specification lays them out.
inline std::string glbFile(std::string chunk, std::string bin) {
  while (chunk.size() % 4) chunk += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out = "glTF";
  const auto u32 = [&out](std::size_t v) {
    const auto x = static_cast<std::uint32_t>(v);
    out.append(reinterpret_cast<const char*>(&x), 4);
  };
  u32(2);
  u32(12 + 8 + chunk.size() + 8 + bin.size());
  u32(chunk.size());
  out += "JSON" + chunk;
  u32(bin.size());
  out.append("BIN\0", 4);
  return out + bin;
}

/// A buffer the test fills, with a view and an accessor for each array appended.
struct Builder {
  std::vector<std::uint8_t> bytes;
  json doc = {{"asset", {{"version", "2.0"}}}, {"bufferViews", json::array()}, {"accessors", json::array()}};

  template <typename T>
  int add(const std::vector<T>& values, int componentType, const char* type, bool normalized = false) {
    while (bytes.size() % 4) bytes.push_back(0);
    const std::size_t offset = bytes.size();
    bytes.resize(offset + values.size() * sizeof(T));
    std::memcpy(bytes.data() + offset, values.data(), values.size() * sizeof(T));
    const std::string t(type);
    const int components = t == "SCALAR" ? 1 : t == "VEC2" ? 2 : t == "VEC3" ? 3 : 4;
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}});
    json accessor = {{"bufferView", doc["bufferViews"].size() - 1},
                     {"componentType", componentType},
                     {"count", values.size() / std::size_t(components)},
                     {"type", type}};
    if (normalized) accessor["normalized"] = true;
    doc["accessors"].push_back(accessor);
    return int(doc["accessors"].size() - 1);
  }

  /// The document with its buffer inline.
  std::string text() const {
    json d = doc;
    d["buffers"] = {{{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}}};
    return d.dump();
  }

  /// The document as a binary glTF (.glb): its JSON chunk, then the buffer as the BIN chunk.
  std::string glb() const {
    json d = doc;
    const std::string bin(bytes.begin(), bytes.end());
    d["buffers"] = {{{"byteLength", bin.size() + (4 - bin.size() % 4) % 4}}};
    return glbFile(d.dump(), bin);
  }
};

inline constexpr int kFloat = 5126, kU8 = 5121, kU16 = 5123, kU32 = 5125;

/// The rotation matrix of the unit quaternion (w, x, y, z), written out.
inline glm::dmat3 rotationMatrix(double w, double x, double y, double z) {
  glm::dmat3 m;  // m[column][row]
  m[0] = {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)};
  m[1] = {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)};
  m[2] = {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
  return m;
}

/// T·R·S as a matrix, R from glTF's [x, y, z, w].
inline glm::dmat4 trs(glm::dvec3 t, std::array<double, 4> xyzw, glm::dvec3 s) {
  const glm::dmat3 r = rotationMatrix(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c) m[c] = glm::dvec4(r[c] * s[c], 0.0);
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

}  // namespace orbit::testing
