// glTF 2.0 animations (scene/gltf_loader.hpp reads them, scene/gltf_animation.hpp plays them)
// from files the tests write by hand: translation, rotation and scale channels with STEP, LINEAR
// and CUBICSPLINE samplers on a parent and its child, with uneven key intervals, keys of opposite
// sign and keys 180° apart. The expected node matrices are worked out here: each channel by the
// specification's formulas (tests/support/spec_interpolation.hpp), each local transform as T·R·S
// from the written-out rotation matrix, the child's world as the parent's times its own; all to
// 1e-12 in double. Then how an animation is chosen, and every kind of bad animation: one
// InputError naming the file and the JSON path.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <type_traits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "base/error.hpp"
#include "gltf_builder.hpp"
#include "scene/gltf_animation.hpp"
#include "scene/gltf_loader.hpp"
#include "spec_interpolation.hpp"

namespace gltf_animation_test {

using orbit::InputError;
using orbit::math::Interpolation;
using orbit::math::Quat;
using orbit::math::QuatTrack;
using orbit::math::Vec3;
using orbit::math::Vec3Track;
using orbit::scene::GltfAsset;
using orbit::testing::Builder;
using orbit::testing::json;
using orbit::testing::kFloat;

GltfAsset parse(const std::string& text) {
  return orbit::scene::parseGltfAsset(std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size()),
                                      "anim.gltf", ".");
}

/// Floats as the file stores them, so that the test's formulas see the same key values.
double f(double x) { return double(float(x)); }
Vec3 f(const Vec3& v) { return {f(v.x), f(v.y), f(v.z)}; }
Quat f(const Quat& q) { return Quat(f(q.w), f(q.x), f(q.y), f(q.z)); }

/// The track as the file stores it; rotation keys (not tangents) made unit again, as the
/// specification has them.
template <typename Track>
Track rounded(Track t) {
  for (double& x : t.times) x = f(x);
  for (std::size_t i = 0; i < t.values.size(); ++i) {
    t.values[i] = f(t.values[i]);
    if constexpr (std::is_same_v<Track, QuatTrack>)
      if (t.interpolation != Interpolation::CubicSpline || i % 3 == 1) t.values[i] = glm::normalize(t.values[i]);
  }
  return t;
}

Quat axisAngle(double deg, Vec3 axis) { return glm::angleAxis(glm::radians(deg), glm::normalize(axis)); }

const char* interpolationName(Interpolation i) {
  return i == Interpolation::Step ? "STEP" : i == Interpolation::Linear ? "LINEAR" : "CUBICSPLINE";
}

/// Appends the track to the file as a sampler of animation 0 and a channel on `node`.
template <typename Track>
void addChannel(Builder& b, const Track& track, int node, const char* path) {
  std::vector<float> values;
  for (const auto& v : track.values) {
    if constexpr (std::is_same_v<Track, QuatTrack>)
      values.insert(values.end(), {float(v.x), float(v.y), float(v.z), float(v.w)});  // glTF's [x, y, z, w]
    else
      values.insert(values.end(), {float(v.x), float(v.y), float(v.z)});
  }
  const int input = b.add<float>(std::vector<float>(track.times.begin(), track.times.end()), kFloat, "SCALAR");
  const int output = b.add<float>(values, kFloat, std::is_same_v<Track, QuatTrack> ? "VEC4" : "VEC3");
  json& a = b.doc["animations"][0];
  a["samplers"].push_back({{"input", input}, {"output", output}, {"interpolation", interpolationName(track.interpolation)}});
  a["channels"].push_back({{"sampler", a["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
}

template <typename V>
std::vector<V> cubic(const std::vector<V>& keys, const std::vector<V>& tangents) {
  std::vector<V> out;
  for (std::size_t k = 0; k < keys.size(); ++k) out.insert(out.end(), {tangents[2 * k], keys[k], tangents[2 * k + 1]});
  return out;
}

/// The tracks the test animates with: every interpolation, on both nodes.
struct Tracks {
  Vec3Track parentT{Interpolation::Linear, {0.0, 0.25, 1.75}, {{0, 0, 0}, {1, -2, 0.5}, {-1, 0.5, 3}}};
  QuatTrack parentR{Interpolation::CubicSpline,
                    {0.1, 0.5, 0.6, 2.0},  // intervals 0.4, 0.1, 1.4
                    cubic<Quat>({axisAngle(20, {0, 1, 0}), -axisAngle(80, {1, 1, 0}), axisAngle(120, {0, 0, 1}),
                                 axisAngle(-40, {1, -2, 3})},
                                {Quat(0.1, -0.3, 0.2, 0.4), Quat(-0.5, 0.2, 0.7, 0.1), Quat(0.3, 0.3, -0.6, 0.2),
                                 Quat(0.0, 1.1, -0.2, 0.5), Quat(0.9, -0.1, 0.0, 0.3), Quat(-0.2, 0.4, 0.4, -0.8),
                                 Quat(0.6, 0.0, -0.5, 0.1), Quat(0.2, 0.2, 0.2, 0.2)})};
  Vec3Track parentS{Interpolation::Step, {0.0, 1.0}, {{1, 1, 1}, {2, 0.5, 1.5}}};
  QuatTrack childR{Interpolation::Linear,
                   {0.0, 0.3, 0.9, 1.2},
                   {axisAngle(30, {0, 1, 0}), -axisAngle(100, {0, 1, 0.2}),  // opposite signs: the short way
                    axisAngle(100, {0, 1, 0.2}) * axisAngle(180, {1, 0, 0}),  // then 180° from it
                    axisAngle(10, {1, 0, 0})}};
  Vec3Track childS{Interpolation::CubicSpline,
                   {0.2, 0.7, 1.9},
                   cubic<Vec3>({{1, 1, 1}, {0.5, 2, 1}, {1.5, 1, 0.25}},
                               {{0.1, 0.2, 0.3}, {-1, 0.5, 2}, {0.3, -0.2, 0.0}, {1, 1, -1}, {0, 2, 0}, {-0.5, 0, 0.5}})};
};

const std::array<double, 4> kChildTranslation{0.5, -1.0, 2.0, 0.0};

std::string animatedFile(const Tracks& t) {
  Builder b;
  const int pos = b.add<float>({1, 0, 0, 0, 1, 0, 0, 0, 0}, kFloat, "VEC3");
  b.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}}};
  b.doc["nodes"] = {{{"children", {1}}, {"name", "parent"}},
                    {{"mesh", 0}, {"translation", {kChildTranslation[0], kChildTranslation[1], kChildTranslation[2]}}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  b.doc["animations"] = {{{"name", "wobble"}, {"samplers", json::array()}, {"channels", json::array()}}};
  addChannel(b, t.parentT, 0, "translation");
  addChannel(b, t.parentR, 0, "rotation");
  addChannel(b, t.parentS, 0, "scale");
  addChannel(b, t.childR, 1, "rotation");
  addChannel(b, t.childS, 1, "scale");
  b.doc["animations"].push_back({{"name", "still"}, {"samplers", json::array()}, {"channels", json::array()}});
  return b.text();
}

glm::dmat4 local(const Vec3& t, const Quat& q, const Vec3& s) {
  return orbit::testing::trs(t, {q.x, q.y, q.z, q.w}, s);
}

double largestDifference(const glm::dmat4& a, const glm::dmat4& b) {
  double d = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

TEST(GltfAnimation, NodeMatricesFollowTheSpecificationsInterpolationDownTheHierarchy) {
  const Tracks written;
  const GltfAsset asset = parse(animatedFile(written));
  ASSERT_EQ(asset.nodes.size(), 2u);
  ASSERT_EQ(asset.nodes[1].path, "nodes[1]");
  ASSERT_EQ(asset.animations.size(), 2u);
  const orbit::scene::GltfAnimation& wobble = asset.animations[0];
  EXPECT_EQ(wobble.name, "wobble");
  EXPECT_EQ(wobble.channels.size(), 5u);
  EXPECT_DOUBLE_EQ(wobble.start, 0.0);
  EXPECT_DOUBLE_EQ(wobble.end, f(2.0));
  const Tracks t{rounded(written.parentT), rounded(written.parentR), rounded(written.parentS),
                 rounded(written.childR), rounded(written.childS)};
  using orbit::testing::specRotation;
  using orbit::testing::specVector;
  int checked = 0;
  for (double time = -0.7; time <= 2.6; time += 0.0173) {
    const std::vector<orbit::math::Mat4> worlds = orbit::scene::nodeWorlds(asset, &wobble, time);
    const glm::dmat4 parent =
        local(specVector(t.parentT, time), specRotation(t.parentR, time), specVector(t.parentS, time));
    const glm::dmat4 child =
        parent * local({kChildTranslation[0], kChildTranslation[1], kChildTranslation[2]},
                       specRotation(t.childR, time), specVector(t.childS, time));
    EXPECT_LT(largestDifference(worlds[0], parent), 1e-12) << "t = " << time;
    EXPECT_LT(largestDifference(worlds[1], child), 1e-12) << "t = " << time;
    ++checked;
  }
  EXPECT_GT(checked, 150);
  // At rest (no animation, or one with no channels) the nodes keep their own transforms.
  const glm::dmat4 rest = local({kChildTranslation[0], kChildTranslation[1], kChildTranslation[2]}, Quat(1, 0, 0, 0),
                                {1, 1, 1});
  EXPECT_EQ(largestDifference(orbit::scene::nodeWorlds(asset, nullptr, 1.0)[1], rest), 0.0);
  EXPECT_EQ(largestDifference(orbit::scene::nodeWorlds(asset, &asset.animations[1], 1.0)[1], rest), 0.0);
  // And the baked mesh at a time is the node's matrix applied to its vertices.
  const orbit::scene::LoadedMesh baked = orbit::scene::bakeGltf(asset, &wobble, 0.55);
  const glm::dmat4 world = orbit::scene::nodeWorlds(asset, &wobble, 0.55)[1];
  EXPECT_LT(glm::length(glm::dvec3(baked.mesh.positions[1]) - glm::dvec3(world * glm::dvec4(0, 1, 0, 1))), 1e-5);
}

TEST(GltfAnimation, AnimationsAreChosenByNameIndexOrNone) {
  const GltfAsset asset = parse(animatedFile(Tracks{}));
  const auto choose = [&asset](std::optional<std::string> c) {
    return orbit::scene::chooseAnimation(asset, c, "--animation");
  };
  EXPECT_EQ(choose(std::nullopt), &asset.animations[0]);  // the first by default
  EXPECT_EQ(choose("still"), &asset.animations[1]);
  EXPECT_EQ(choose("1"), &asset.animations[1]);
  EXPECT_EQ(choose("none"), nullptr);
  try {
    choose("run");
    FAIL() << "no animation is named run";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--animation 'run': anim.gltf has no animation of that name or number (it has 0 'wobble' 1 'still')");
  }
  EXPECT_THROW(choose("2"), InputError);
}

/// A triangle on node 0 and an animation with no channels yet (addChannel adds them).
Builder oneNodeToAnimate() {
  Builder b;
  const int pos = b.add<float>({1, 0, 0, 0, 1, 0, 0, 0, 0}, kFloat, "VEC3");
  b.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}}};
  b.doc["nodes"] = {{{"mesh", 0}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  b.doc["animations"] = {{{"samplers", json::array()}, {"channels", json::array()}}};
  return b;
}

TEST(GltfAnimation, RotationKeysAsExportersRoundThemAreNormalizedSilently) {
  // 1.5e-4 from unit, as several exporters leave their keys: made unit, no word said.
  Builder b = oneNodeToAnimate();
  const double off = 1.0 + 1.5e-4;
  addChannel(b, QuatTrack{Interpolation::Linear, {0.0, 1.0}, {Quat(off, 0, 0, 0), off * axisAngle(40, {0, 1, 0})}}, 0,
             "rotation");
  const GltfAsset asset = parse(b.text());
  EXPECT_TRUE(asset.warnings.empty()) << asset.warnings.front();
  const Quat q = asset.animations[0].channels[0].rotations.values[1];
  EXPECT_NEAR(glm::length(q), 1.0, 1e-7);
  EXPECT_NEAR(q.y, std::sin(glm::radians(20.0)), 1e-6);
}

TEST(GltfAnimation, NonUnitRotationKeysAreNormalizedWithAWarningAndWeightsAreSkipped) {
  Tracks t;
  Builder b = oneNodeToAnimate();
  QuatTrack twice{Interpolation::Linear, {0.0, 1.0}, {Quat(2, 0, 0, 0), Quat(0, 0, 3, 0)}};
  addChannel(b, twice, 0, "rotation");
  b.doc["animations"][0]["channels"].push_back({{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}});
  const GltfAsset asset = parse(b.text());
  ASSERT_EQ(asset.warnings.size(), 2u);  // one for the sampler's keys, whatever their number
  EXPECT_EQ(asset.warnings[0],
            "anim.gltf: animations[0].samplers[0].output: 2 of its 2 rotation keys are further than 0.001 from "
            "unit length (one has length 3.000000), normalized");
  EXPECT_NE(asset.warnings[1].find("animations[0].channels[1]: morph target weights are not played"),
            std::string::npos);
  EXPECT_EQ(asset.animations[0].channels.size(), 1u);
  const Quat q = asset.animations[0].channels[0].rotations.values[1];
  EXPECT_EQ(q, Quat(0, 0, 1, 0));
}

/// A file with one animated node, changed by `edit` to be bad in one way.
std::string badFile(const std::function<void(Builder&)>& edit) {
  Builder b;
  const int pos = b.add<float>({1, 0, 0, 0, 1, 0, 0, 0, 0}, kFloat, "VEC3");
  b.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}}};
  b.doc["nodes"] = {{{"mesh", 0}}, {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}}};
  b.doc["scenes"] = {{{"nodes", {0, 1}}}};
  b.doc["animations"] = {{{"samplers", json::array()}, {"channels", json::array()}}};
  addChannel(b, QuatTrack{Interpolation::Linear, {0.0, 1.0}, {Quat(1, 0, 0, 0), axisAngle(90, {0, 0, 1})}}, 0,
             "rotation");
  edit(b);
  return b.text();
}

TEST(GltfAnimation, BadAnimationsAreRefusedNamingTheJsonPath) {
  const auto set = [](Builder& b, const std::string& pointer, json value) {
    b.doc[json::json_pointer(pointer)] = std::move(value);
  };
  const struct {
    const char* name;
    std::function<void(Builder&)> edit;
    const char* message;
  } cases[] = {
      {"sampler", [&](Builder& b) { set(b, "/animations/0/channels/0/sampler", 4); },
       "anim.gltf: animations[0].channels[0].sampler: sampler 4 does not exist"},
      {"node", [&](Builder& b) { set(b, "/animations/0/channels/0/target/node", 9); },
       "anim.gltf: animations[0].channels[0].target.node: node 9 does not exist"},
      {"matrix node", [&](Builder& b) { set(b, "/animations/0/channels/0/target/node", 1); },
       "anim.gltf: animations[0].channels[0].target.node: nodes[1] has a matrix"},
      {"property", [&](Builder& b) { set(b, "/animations/0/channels/0/target/path", "colour"); },
       "anim.gltf: animations[0].channels[0].target.path: 'colour'"},
      {"interpolation", [&](Builder& b) { set(b, "/animations/0/samplers/0/interpolation", "QUADRATIC"); },
       "anim.gltf: animations[0].samplers[0].interpolation: interpolation 'QUADRATIC'"},
      {"times", [&](Builder& b) {
         b.doc["animations"] = {{{"samplers", json::array()}, {"channels", json::array()}}};
         addChannel(b, QuatTrack{Interpolation::Linear, {1.0, 0.5}, {Quat(1, 0, 0, 0), Quat(1, 0, 0, 0)}}, 0,
                    "rotation");
       },
       "anim.gltf: animations[0].samplers[0]: key times must increase strictly"},
      {"count", [&](Builder& b) {
         b.doc["animations"] = {{{"samplers", json::array()}, {"channels", json::array()}}};
         addChannel(b, QuatTrack{Interpolation::CubicSpline, {0.0, 1.0}, {Quat(1, 0, 0, 0), Quat(1, 0, 0, 0)}}, 0,
                    "rotation");
       },
       "anim.gltf: animations[0].samplers[0]: 2 values for"},
      {"zero", [&](Builder& b) {
         b.doc["animations"] = {{{"samplers", json::array()}, {"channels", json::array()}}};
         addChannel(b, QuatTrack{Interpolation::Linear, {0.0, 1.0}, {Quat(1, 0, 0, 0), Quat(0, 0, 0, 0)}}, 0,
                    "rotation");
       },
       "anim.gltf: animations[0].samplers[0]: key 1 is a zero quaternion"},
      {"NaN", [&](Builder& b) {
         b.doc["animations"] = {{{"samplers", json::array()}, {"channels", json::array()}}};
         addChannel(b, Vec3Track{Interpolation::Linear, {0.0, 1.0}, {Vec3(0), Vec3(NAN, 0, 0)}}, 0, "translation");
       },
       "anim.gltf: accessors[4]: element 1 is not finite (read as animations[0].samplers[0].output)"},
      {"rotation as VEC3", [&](Builder& b) { set(b, "/animations/0/channels/0/target/path", "translation"); },
       "anim.gltf: accessors[2]: its type is not one animations[0].samplers[0].output may have"},
      {"negative time", [&](Builder& b) {
         b.doc["animations"] = {{{"samplers", json::array()}, {"channels", json::array()}}};
         addChannel(b, Vec3Track{Interpolation::Linear, {-1.0, 1.0}, {Vec3(0), Vec3(1)}}, 0, "translation");
       },
       "anim.gltf: animations[0].samplers[0].input: key times must not be negative"},
      {"two channels on one property", [&](Builder& b) {
         addChannel(b, QuatTrack{Interpolation::Step, {0.0}, {Quat(1, 0, 0, 0)}}, 0, "rotation");
       },
       "anim.gltf: animations[0].channels[1].target: a second channel on nodes[0].rotation"},
      {"key budget", [&](Builder& b) { set(b, "/accessors/2/count", 5000000); },  // 4 numbers each: 2e7
       "anim.gltf: animations[0].samplers[0]: the file's animation channels together pass 16777216 key numbers"},
      {"input accessor", [&](Builder& b) { set(b, "/animations/0/samplers/0/input", 40); },
       "anim.gltf: animations[0].samplers[0].input: accessor 40 does not exist"},
  };
  for (const auto& c : cases) {
    const std::string text = badFile(c.edit);
    try {
      parse(text);
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.name << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << c.name;
    }
  }
  EXPECT_NO_THROW(parse(badFile([](Builder&) {})));  // the file itself is good
}

}  // namespace gltf_animation_test
