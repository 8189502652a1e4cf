// glTF 2.0 loading (scene/gltf_loader.hpp) from files the tests write themselves: small JSON
// documents with their binary buffer as a data URI (or a .bin file, or a .glb). The expected
// positions are worked out here from the specification's rules, independently of the loader:
// rotations given as glTF's [x, y, z, w] and applied by the rotation-matrix formula of a unit
// quaternion written out below, local transforms T·R·S multiplied down the hierarchy by hand.
// Then every kind of bad file: one InputError naming the file and the JSON path.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "base/error.hpp"
#include "gltf_builder.hpp"
#include "image/png.hpp"
#include "render/gltf_camera.hpp"
#include "scene/gltf_animation.hpp"
#include "scene/gltf_loader.hpp"
#include "temp_dir.hpp"

namespace {

using nlohmann::json;
using orbit::InputError;
using orbit::scene::LoadedMesh;
using orbit::testing::base64;
using orbit::testing::Builder;
using orbit::testing::kFloat;
using orbit::testing::kU16;
using orbit::testing::kU32;
using orbit::testing::kU8;
using orbit::testing::rotationMatrix;
using orbit::testing::trs;

/// One triangle (and its indices) in a builder: mesh 0.
Builder triangle() {
  Builder b;
  const int pos = b.add<float>({1, 0, 0, 0, 1, 0, 0, 0, 0}, kFloat, "VEC3");
  const int idx = b.add<std::uint16_t>({0, 1, 2}, kU16, "SCALAR");
  b.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}}}}};
  return b;
}

LoadedMesh load(const std::string& text) {
  return orbit::scene::parseGltf(std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size()),
                                 "test.gltf", ".");
}

void expectPositions(const LoadedMesh& got, const std::vector<glm::dvec3>& expected, double tolerance = 1e-6) {
  ASSERT_EQ(got.mesh.positions.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_LT(glm::length(glm::dvec3(got.mesh.positions[i]) - expected[i]), tolerance) << "vertex " << i;
}

TEST(Gltf, ANodesQuaternionIsReadAsXyzwAndRotatesItsMesh) {
  Builder b = triangle();
  const double h = std::sqrt(0.5);
  b.doc["nodes"] = {{{"mesh", 0}, {"rotation", {0, 0, h, h}}}};  // 90° about +Z, as [x, y, z, w]
  b.doc["scenes"] = {{{"nodes", {0}}}};
  const LoadedMesh m = load(b.text());
  const glm::dmat3 r = rotationMatrix(h, 0, 0, h);
  expectPositions(m, {r * glm::dvec3(1, 0, 0), r * glm::dvec3(0, 1, 0), glm::dvec3(0)});
  EXPECT_LT(glm::length(glm::dvec3(m.mesh.positions[0]) - glm::dvec3(0, 1, 0)), 1e-6);  // +X went to +Y
  EXPECT_TRUE(m.warnings.empty());
}

TEST(Gltf, AThreeLevelHierarchyComposesTRSDownTheTree) {
  Builder b = triangle();
  const std::array<double, 4> q1{0.1, 0.7, -0.2, 0.6}, q2{-0.5, 0.1, 0.3, 0.8}, q3{0.0, 0.0, 0.0, 1.0};
  const auto unit = [](std::array<double, 4> q) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    return std::array<double, 4>{q[0] / n, q[1] / n, q[2] / n, q[3] / n};
  };
  b.doc["nodes"] = {{{"children", {1}}, {"translation", {1, 2, 3}}, {"rotation", unit(q1)}, {"scale", {2, 0.5, 1.5}}},
                    {{"children", {2}}, {"translation", {-1, 0, 0.5}}, {"rotation", unit(q2)}, {"scale", {1, 3, 0.25}}},
                    {{"mesh", 0}, {"translation", {0, 0, -2}}, {"rotation", unit(q3)}, {"scale", {0.5, 0.5, 4}}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  const glm::dmat4 world = trs({1, 2, 3}, unit(q1), {2, 0.5, 1.5}) * trs({-1, 0, 0.5}, unit(q2), {1, 3, 0.25}) *
                           trs({0, 0, -2}, unit(q3), {0.5, 0.5, 4});
  const auto at = [&world](glm::dvec3 p) { return glm::dvec3(world * glm::dvec4(p, 1.0)); };
  expectPositions(load(b.text()), {at({1, 0, 0}), at({0, 1, 0}), at({0, 0, 0})}, 1e-5);
}

TEST(Gltf, AMatrixNodeAndAMirrorKeepTrianglesFacingOut) {
  Builder b = triangle();
  // Column-major, as glTF stores it: x mirrored, then moved by (0, 0, 5).
  b.doc["nodes"] = {{{"mesh", 0}, {"matrix", {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1}}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  const LoadedMesh m = load(b.text());
  expectPositions(m, {{-1, 0, 5}, {0, 1, 5}, {0, 0, 5}});
  // The triangle was counter-clockwise seen from +Z; mirrored, its order is turned round so
  // that it is counter-clockwise from +Z again (its computed normals point there).
  const glm::vec3 a = m.mesh.positions[m.mesh.indices[0]], c1 = m.mesh.positions[m.mesh.indices[1]],
                  c2 = m.mesh.positions[m.mesh.indices[2]];
  EXPECT_GT(glm::cross(c1 - a, c2 - a).z, 0.0f);
  EXPECT_GT(m.mesh.normals[0].z, 0.99f);
}

TEST(Gltf, IndexTypesNormalizedCoordinatesAndSparseAccessorsAreRead) {
  for (const int type : {kU8, kU16, kU32}) {
    Builder b;
    const int pos = b.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, kFloat, "VEC3");
    int idx = 0;
    if (type == kU8) idx = b.add<std::uint8_t>({0, 1, 2, 2, 1, 3}, kU8, "SCALAR");
    if (type == kU16) idx = b.add<std::uint16_t>({0, 1, 2, 2, 1, 3}, kU16, "SCALAR");
    if (type == kU32) idx = b.add<std::uint32_t>({0, 1, 2, 2, 1, 3}, kU32, "SCALAR");
    const int uv = b.add<std::uint8_t>({0, 0, 255, 0, 0, 255, 51, 102}, kU8, "VEC2", true);
    b.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}}, {"indices", idx}}}}}};
    b.doc["nodes"] = {{{"mesh", 0}}};
    b.doc["scenes"] = {{{"nodes", {0}}}};
    const LoadedMesh m = load(b.text());
    EXPECT_EQ(m.mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3})) << type;
    EXPECT_NEAR(m.mesh.uvs[3].x, 51.0 / 255.0, 1e-7);         // normalized: c / 255
    EXPECT_NEAR(m.mesh.uvs[3].y, 1.0 - 102.0 / 255.0, 1e-7);  // and v flipped to OBJ's rule
    EXPECT_NEAR(m.mesh.uvs[1].y, 1.0, 1e-7);
  }
  // Sparse: vertex 2 of the buffer's positions replaced by (5, 6, 7), non-indexed.
  Builder b;
  const int pos = b.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0}, kFloat, "VEC3");
  b.add<std::uint8_t>({2}, kU8, "SCALAR");  // view 1: the sparse indices
  b.add<float>({5, 6, 7}, kFloat, "VEC3");  // view 2: the sparse values
  b.doc["accessors"][pos]["sparse"] = {
      {"count", 1}, {"indices", {{"bufferView", 1}, {"componentType", kU8}}}, {"values", {{"bufferView", 2}}}};
  b.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}}};
  b.doc["nodes"] = {{{"mesh", 0}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  expectPositions(load(b.text()), {{0, 0, 0}, {1, 0, 0}, {5, 6, 7}});
}

TEST(Gltf, ExternalBuffersAndBinaryFilesLoadAsTheInlineOne) {
  Builder b = triangle();
  b.doc["nodes"] = {{{"mesh", 0}, {"translation", {0, 0, 1}}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  const orbit::testing::TempDir dir;
  json external = b.doc;
  external["buffers"] = {{{"byteLength", b.bytes.size()}, {"uri", "triangle.bin"}}};
  dir.write("triangle.bin", std::string(b.bytes.begin(), b.bytes.end()));
  const std::string path = dir.write("triangle.gltf", external.dump()).string();
  const LoadedMesh inline_ = load(b.text());
  EXPECT_EQ(orbit::scene::loadGltf(path).mesh.positions, inline_.mesh.positions);
  // .glb: header, a JSON chunk and a BIN chunk, each padded to 4 bytes.
  json glbDoc = b.doc;
  glbDoc["buffers"] = {{{"byteLength", b.bytes.size()}}};
  std::string chunk = glbDoc.dump();
  while (chunk.size() % 4) chunk += ' ';
  std::vector<std::uint8_t> bin = b.bytes;
  while (bin.size() % 4) bin.push_back(0);
  std::string glb = "glTF";
  const auto u32 = [&glb](std::uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
  u32(2);
  u32(std::uint32_t(12 + 8 + chunk.size() + 8 + bin.size()));
  u32(std::uint32_t(chunk.size()));
  glb += "JSON";
  glb += chunk;
  u32(std::uint32_t(bin.size()));
  glb.append("BIN\0", 4);
  glb.append(bin.begin(), bin.end());
  EXPECT_EQ(orbit::scene::loadGltf(dir.write("triangle.glb", glb).string()).mesh.positions, inline_.mesh.positions);
  EXPECT_TRUE(orbit::scene::isGltfPath("a/B.GLB") && orbit::scene::isGltfPath("x.gltf") &&
              !orbit::scene::isGltfPath("x.obj"));
}

TEST(Gltf, ANonUnitRotationIsNormalizedWithAWarning) {
  Builder b = triangle();
  b.doc["nodes"] = {{{"mesh", 0}, {"rotation", {0, 0, 2, 2}}}};  // 90° about +Z, length 2.83
  b.doc["scenes"] = {{{"nodes", {0}}}};
  const LoadedMesh m = load(b.text());
  EXPECT_LT(glm::length(glm::dvec3(m.mesh.positions[0]) - glm::dvec3(0, 1, 0)), 1e-6);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("nodes[0].rotation"), std::string::npos) << m.warnings[0];
}

TEST(Gltf, WhatIsNotAppliedIsOneWarningNamingEachPartAndItsCount) {
  // A file that uses nothing Orbit leaves out says nothing.
  Builder plain = triangle();
  plain.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 0.5, 0.2, 1}}}}}};
  plain.doc["meshes"][0]["primitives"][0]["material"] = 0;
  plain.doc["nodes"] = {{{"mesh", 0}}};
  plain.doc["scenes"] = {{{"nodes", {0}}}};
  EXPECT_TRUE(load(plain.text()).warnings.empty());
  // One of each: a skin on the node, a morph target, materials with a normal texture, emission,
  // metallic-roughness factors and a BLEND alpha mode, and an extension used.
  Builder b = triangle();
  const int moved = b.add<float>({0, 0, 1, 0, 0, 1, 0, 0, 1}, kFloat, "VEC3");
  b.doc["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", moved}}};
  b.doc["meshes"][0]["primitives"][0]["material"] = 0;
  b.doc["images"] = {{{"uri", "normal.png"}}};
  b.doc["textures"] = {{{"source", 0}}};
  b.doc["materials"] = {{{"normalTexture", {{"index", 0}}}, {"emissiveFactor", {1, 0, 0}}, {"alphaMode", "BLEND"},
                         {"pbrMetallicRoughness", {{"metallicFactor", 0.0}}}},
                        {{"alphaMode", "OPAQUE"}}};
  b.doc["nodes"] = {{{"mesh", 0}, {"skin", 0}}, {{"name", "bone"}}};
  b.doc["skins"] = {{{"joints", {1}}}};
  b.doc["scenes"] = {{{"nodes", {0, 1}}}};
  b.doc["extensionsUsed"] = {"KHR_materials_unlit"};
  const LoadedMesh m = load(b.text());
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0],
            "test.gltf: not applied: skins (1 skin, drawn in the bind pose); morph targets (1 primitive, drawn "
            "without them); normal textures (1 material); emission (1 material); metallic-roughness (1 material); "
            "alpha mode MASK or BLEND (1 material, drawn opaque); extensions KHR_materials_unlit");
}

TEST(Gltf, TheDefaultSceneIsShownUnlessAnotherIsChosen) {
  Builder b = triangle();
  b.doc["nodes"] = {{{"mesh", 0}}, {{"mesh", 0}, {"translation", {10, 0, 0}}}};
  b.doc["scenes"] = {{{"nodes", {0}}}, {{"nodes", {1}}}};
  b.doc["scene"] = 1;
  const std::string text = b.text();
  const auto bytes = std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size());
  EXPECT_NEAR(load(text).mesh.positions[0].x, 11.0f, 1e-6);  // the file's default: scene 1
  EXPECT_NEAR(orbit::scene::parseGltf(bytes, "t.gltf", ".", 0).mesh.positions[0].x, 1.0f, 1e-6);
  EXPECT_THROW(orbit::scene::parseGltf(bytes, "t.gltf", ".", 2), InputError);
  b.doc.erase("scene");  // no default: the first
  EXPECT_NEAR(load(b.text()).mesh.positions[0].x, 1.0f, 1e-6);
}

TEST(Gltf, MaterialsGiveSrgbColoursAndTextureFilesWhoseUrisAreDecoded) {
  Builder b = triangle();
  b.doc["meshes"][0]["primitives"][0]["material"] = 0;
  b.doc["materials"] = {
      {{"name", "brick"},
       {"pbrMetallicRoughness", {{"baseColorFactor", {0.2140, 1.0, 0.0, 1.0}}, {"baseColorTexture", {{"index", 0}}}}}}};
  b.doc["textures"] = {{{"source", 0}}};
  b.doc["images"] = {{{"uri", "my%20brick.png"}}};
  b.doc["nodes"] = {{{"mesh", 0}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  const orbit::testing::TempDir dir;
  dir.write("my brick.png", "any bytes: the texture loader reads it later");
  const std::string path = dir.write("m.gltf", b.text()).string();
  const LoadedMesh m = orbit::scene::loadGltf(path);
  ASSERT_EQ(m.mesh.materials.size(), 1u);
  EXPECT_EQ(m.mesh.materials[0].name, "brick");
  EXPECT_EQ(m.mesh.materials[0].diffuseTexture, (dir.path() / "my brick.png").string());
  // Linear 0.2140 is sRGB 0.5 (1.055·0.214^(1/2.4) - 0.055); 1 and 0 stay.
  EXPECT_NEAR(m.mesh.materials[0].diffuse.r, 0.5f, 1e-3);
  EXPECT_NEAR(m.mesh.materials[0].diffuse.g, 1.0f, 1e-6);
  EXPECT_NEAR(m.mesh.materials[0].diffuse.b, 0.0f, 1e-6);
  // The image file missing: one line naming the image's URI.
  std::filesystem::remove(dir.path() / "my brick.png");
  try {
    orbit::scene::loadGltf(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("images[0].uri: cannot read"), std::string::npos) << e.what();
  }
}

// A base colour texture that names TEXCOORD_1 is sampled by that set, not TEXCOORD_0; a set
// the primitive lacks leaves the coordinates zero, as for a primitive with none; a negative set
// is refused with its JSON path.
TEST(Gltf, TheBaseColourTextureReadsTheTexCoordSetItNames) {
  for (const int set : {1, 0, 2, -1}) {
    Builder b = triangle();
    const int uv0 = b.add<float>({0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f}, kFloat, "VEC2");
    const int uv1 = b.add<float>({0.9f, 0.8f, 0.7f, 0.6f, 0.25f, 0.75f}, kFloat, "VEC2");
    b.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv0;
    b.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = uv1;
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"texCoord", set}}}}}}};
    b.doc["textures"] = {{{"source", 0}}};
    b.doc["images"] = {{{"uri", "t.png"}}};
    b.doc["nodes"] = {{{"mesh", 0}}};
    b.doc["scenes"] = {{{"nodes", {0}}}};
    const orbit::testing::TempDir dir;
    dir.write("t.png", "read later");
    const std::string path = dir.write("m.gltf", b.text()).string();
    if (set < 0) {
      try {
        orbit::scene::loadGltf(path);
        ADD_FAILURE() << "a negative set was read";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("materials[0].pbrMetallicRoughness.baseColorTexture.texCoord"),
                  std::string::npos)
            << e.what();
      }
      continue;
    }
    const LoadedMesh m = orbit::scene::loadGltf(path);
    ASSERT_EQ(m.mesh.uvs.size(), 3u);
    const float expected[3][6] = {{0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f}, {0.9f, 0.8f, 0.7f, 0.6f, 0.25f, 0.75f}, {}};
    for (int i = 0; i < 3; ++i) {  // v flipped to OBJ's rule; the missing set gives (0, 0)
      EXPECT_FLOAT_EQ(m.mesh.uvs[i].x, expected[set][2 * i]) << "set " << set << ", vertex " << i;
      EXPECT_FLOAT_EQ(m.mesh.uvs[i].y, set == 2 ? 0.0f : 1.0f - expected[set][2 * i + 1])
          << "set " << set << ", vertex " << i;
    }
  }
}

TEST(Gltf, EmbeddedImagesAreDecodedFromDataUrisAndBufferViews) {
  // A 2x2 PNG: red, green / blue, white.
  orbit::image::Image picture(2, 2);
  const std::uint8_t texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  std::memcpy(picture.rgba.data(), texels, 16);
  const std::vector<std::uint8_t> png = orbit::image::encodePng(picture, {true, 1});
  for (const bool inBuffer : {false, true}) {
    Builder b = triangle();
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    b.doc["textures"] = {{{"source", 0}}};
    if (inBuffer) {
      while (b.bytes.size() % 4) b.bytes.push_back(0);
      b.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", b.bytes.size()}, {"byteLength", png.size()}});
      b.bytes.insert(b.bytes.end(), png.begin(), png.end());
      b.doc["images"] = {{{"bufferView", b.doc["bufferViews"].size() - 1}, {"mimeType", "image/png"}}};
    } else {
      b.doc["images"] = {{{"uri", "data:image/png;base64," + base64(png)}}};
    }
    b.doc["nodes"] = {{{"mesh", 0}}};
    b.doc["scenes"] = {{{"nodes", {0}}}};
    const LoadedMesh m = load(b.text());
    ASSERT_EQ(m.mesh.materials.size(), 1u);
    EXPECT_EQ(m.mesh.materials[0].diffuseTexture, "test.gltf#images[0]") << inBuffer;
    ASSERT_EQ(m.textures.count("test.gltf#images[0]"), 1u) << inBuffer;
    const orbit::scene::Texture& t = m.textures.at("test.gltf#images[0]");
    EXPECT_EQ(t.width, 2u);
    EXPECT_EQ(t.height, 2u);
    EXPECT_EQ(t.rgba, std::vector<std::uint8_t>(texels, texels + 16)) << inBuffer;
  }
}

TEST(Gltf, NormalsFollowTheInverseTransposeUnderNonUniformScaleAndMirrors) {
  Builder b;
  const float s = std::sqrt(0.5f);
  // A triangle in the plane x = z, its normal (1, 0, 1)/sqrt(2) given for every vertex.
  const int pos = b.add<float>({0, 0, 0, 1, 0, 1, 0, 1, 0}, kFloat, "VEC3");
  const int nrm = b.add<float>({s, 0, -s, s, 0, -s, s, 0, -s}, kFloat, "VEC3");
  b.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}}}}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  for (const double sx : {2.0, -2.0}) {
    b.doc["nodes"] = {{{"mesh", 0}, {"scale", {sx, 1, 1}}}};
    const LoadedMesh m = load(b.text());
    // (S⁻¹)ᵀ·n = (s / sx, 0, -s), normalized: still perpendicular to the scaled surface.
    const glm::dvec3 expected = glm::normalize(glm::dvec3(std::sqrt(0.5) / sx, 0, -std::sqrt(0.5)));
    for (const glm::vec3& n : m.mesh.normals) EXPECT_LT(glm::length(glm::dvec3(n) - expected), 1e-6) << sx;
    const glm::dvec3 edge = glm::dvec3(m.mesh.positions[1] - m.mesh.positions[0]);
    EXPECT_NEAR(glm::dot(expected, edge), 0.0, 1e-6) << "perpendicular to the scaled triangle, sx = " << sx;
  }
}

TEST(Gltf, ABinaryChunkWithAnEmptyBufferAndAShearedCameraAreRefused) {
  // A .glb whose BIN chunk holds 4 bytes while its buffer says 0: an InputError, not an escape.
  std::string text = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 0}], "scenes": [{"nodes": []}]})";
  while (text.size() % 4) text += ' ';
  std::string glb = "glTF";
  const auto u32 = [&glb](std::uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
  u32(2);
  u32(std::uint32_t(12 + 8 + text.size() + 8 + 4));
  u32(std::uint32_t(text.size()));
  glb += "JSON" + text;
  u32(4);
  glb.append("BIN\0", 4);
  glb.append("\1\2\3\4", 4);
  EXPECT_THROW(load(glb), InputError);
  // A camera below a non-uniformly scaled parent, turned: its matrix shears.
  const double cw = std::cos(M_PI / 8), sx = std::sin(M_PI / 8);  // 45° about +X
  json d = {{"asset", {{"version", "2.0"}}},
            {"cameras", {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}}},
            {"nodes", {{{"children", {1}}, {"scale", {1, 3, 1}}}, {{"camera", 0}, {"rotation", {sx, 0, 0, cw}}}}},
            {"scenes", {{{"nodes", {0}}}}}};
  const auto cameras = [](const std::string& t) {
    const orbit::scene::GltfAsset asset = orbit::scene::parseGltfAsset(
        std::span(reinterpret_cast<const unsigned char*>(t.data()), t.size()), "c.gltf", ".");
    return orbit::render::gltfCameras(asset, orbit::scene::nodeWorlds(asset, nullptr, 0.0));
  };
  EXPECT_THROW(cameras(d.dump()), InputError);
  d["nodes"][0]["scale"] = {2, 2, 2};  // uniform: fine, and the camera's pose leaves it out
  const auto found = cameras(d.dump());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(std::abs(found[0].pose.orientation.w), cw, 1e-12);
  EXPECT_NEAR(std::abs(found[0].pose.orientation.x), sx, 1e-12);
  EXPECT_NEAR(found[0].yfov, 0.8, 1e-15);
}

TEST(Gltf, VertexColoursAreReadAsTheSpecificationsTypesSayAndWhiteWhereAPrimitiveHasNone) {
  Builder b;
  const int pos = b.add<float>({1, 0, 0, 0, 1, 0, 0, 0, 0}, kFloat, "VEC3");
  const int rgb16 = b.add<std::uint16_t>({65535, 0, 0, 0, 32768, 0, 0, 0, 13107}, kU16, "VEC3", true);
  const int rgba = b.add<float>({0.25f, 0.5f, 0.75f, 0.5f, 1, 1, 1, 1, 0, 0, 0, 0}, kFloat, "VEC4");
  b.doc["accessors"][rgba]["type"] = "VEC4";
  b.doc["meshes"] = {{{"primitives",
                       {{{"attributes", {{"POSITION", pos}, {"COLOR_0", rgb16}}}},
                        {{"attributes", {{"POSITION", pos}}}},
                        {{"attributes", {{"POSITION", pos}, {"COLOR_0", rgba}}}}}}}};
  b.doc["nodes"] = {{{"mesh", 0}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  const LoadedMesh m = load(b.text());
  ASSERT_EQ(m.mesh.colors.size(), 9u);
  const std::vector<glm::vec4> expected = {
      {1, 0, 0, 1}, {0, 32768.0f / 65535.0f, 0, 1}, {0, 0, 0.2f, 1}, {1, 1, 1, 1}, {1, 1, 1, 1},
      {1, 1, 1, 1}, {0.25f, 0.5f, 0.75f, 0.5f},     {1, 1, 1, 1},    {0, 0, 0, 0}};
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_LT(glm::length(m.mesh.colors[i] - expected[i]), 1e-6f) << "vertex " << i;
  // A mesh without COLOR_0 has none; one whose count differs from POSITION's is refused.
  Builder plain = triangle();
  plain.doc["nodes"] = {{{"mesh", 0}}};
  plain.doc["scenes"] = {{{"nodes", {0}}}};
  EXPECT_TRUE(load(plain.text()).mesh.colors.empty());
  b.doc["accessors"][rgb16]["count"] = 2;
  try {
    load(b.text());
    FAIL() << "a COLOR_0 of 2 colours for 3 positions was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("meshes[0].primitives[0].attributes: NORMAL, TEXCOORD_0 or COLOR_0"),
              std::string::npos)
        << e.what();
  }
}

/// Each bad file: its one-line error names the file and the JSON path.
TEST(Gltf, BadFilesAreRefusedNamingTheJsonPath) {
  struct Case {
    const char* name;
    std::function<void(Builder&)> spoil;
    const char* mentions;
  };
  const std::vector<Case> cases = {
      {"index past the vertices",
       [](Builder& b) {
         b.add<std::uint16_t>({0, 1, 3}, kU16, "SCALAR");
         b.doc["meshes"][0]["primitives"][0]["indices"] = 2;
       },
       "meshes[0].primitives[0].indices: index 3"},
      {"accessor past its view", [](Builder& b) { b.doc["accessors"][0]["count"] = 4; }, "accessors[0]: 4 elements"},
      {"view past its buffer", [](Builder& b) { b.doc["bufferViews"][0]["byteLength"] = 4096; }, "bufferViews[0]"},
      {"no such accessor", [](Builder& b) { b.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 9; },
       "accessor 9 does not exist"},
      {"cycle",
       [](Builder& b) {
         b.doc["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}};
       },
       "nodes[0]: is reached twice"},
      {"two parents",
       [](Builder& b) {
         b.doc["nodes"] = {{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}};
         b.doc["scenes"] = {{{"nodes", {0, 1}}}};
       },
       "nodes[2]: is reached twice"},
      {"zero quaternion",
       [](Builder& b) {
         b.doc["nodes"][0]["rotation"] = {0, 0, 0, 0};
       },
       "nodes[0].rotation: is the zero quaternion"},
      {"lines", [](Builder& b) { b.doc["meshes"][0]["primitives"][0]["mode"] = 1; },
       "meshes[0].primitives[0].mode: LINES is not supported"},
      {"NaN position",
       [](Builder& b) {
         const float nan = NAN;
         std::memcpy(b.bytes.data() + 4, &nan, 4);
       },
       "accessors[0]: element 0 is not finite"},
      {"wrong component type", [](Builder& b) { b.doc["accessors"][0]["componentType"] = kU16; },
       "accessors[0]: componentType 5123 is not one POSITION may have"},
      {"no POSITION",
       [](Builder& b) {
         b.doc["meshes"][0]["primitives"][0]["attributes"] = {{"NORMAL", 0}};
       },
       "has no POSITION"},
      {"no scene index", [](Builder& b) { b.doc["scene"] = 4; }, "scene 4"},
      {"missing node",
       [](Builder& b) {
         b.doc["scenes"] = {{{"nodes", {7}}}};
       },
       "node 7 does not exist"},
      {"byteStride on indices", [](Builder& b) { b.doc["bufferViews"][1]["byteStride"] = 4; },
       "bufferViews[1]: byteStride 4 on a view of indices"},
      {"matrix not affine",
       [](Builder& b) { b.doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.5, 0, 0, 0, 1}; },
       "nodes[0].matrix: its last row must be 0, 0, 0, 1"},
      {"no view, no sparse", [](Builder& b) { b.doc["accessors"][0].erase("bufferView"); },
       "accessors[0]: has neither a buffer view nor a sparse part"},
      {"required extension", [](Builder& b) { b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"}; },
       "extensionsRequired: KHR_draco_mesh_compression"},
  };
  for (const Case& c : cases) {
    Builder b = triangle();
    b.doc["nodes"] = {{{"mesh", 0}}};
    b.doc["scenes"] = {{{"nodes", {0}}}};
    c.spoil(b);
    try {
      load(b.text());
      ADD_FAILURE() << c.name << ": no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("test.gltf: ", 0), 0u) << c.name << ": " << what;
      EXPECT_NE(what.find(c.mentions), std::string::npos) << c.name << ": " << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << c.name << ": " << what;
    }
  }
  // A buffer file that is not there, and text that is not glTF at all.
  Builder b = triangle();
  json d = b.doc;
  d["buffers"] = {{{"byteLength", b.bytes.size()}, {"uri", "missing.bin"}}};
  d["nodes"] = {{{"mesh", 0}}};
  d["scenes"] = {{{"nodes", {0}}}};
  try {
    load(d.dump());
    ADD_FAILURE() << "a missing buffer file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.bin"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load("{not json"), InputError);
  EXPECT_THROW(load(""), InputError);
}

}  // namespace
