#pragma once
// The steps of reading a glTF 2.0 file into a GltfAsset (scene/gltf_loader.hpp is the entry),
// one source file each, as Filament's gltfio splits its loader:
//   gltf_parse.cpp      the asset: tinygltf's parse, the chosen scene, its node graph and the
//                       nodes' local transforms
//   gltf_resources.cpp  what the file points at: URIs, samplers, images (files beside it, or
//                       embedded and decoded)
//   gltf_materials.cpp  materials: baseColorFactor (to sRGB) and baseColorTexture
//   gltf_meshes.cpp     meshes and their primitives, in their nodes' space
//   gltf_channels.cpp   animation channels, their keys checked (scene/gltf_animation.hpp plays them)
//   gltf_cameras.cpp    the cameras the scene's nodes use, as the file gives them
//   gltf_unapplied.cpp  one warning naming what the file uses that Orbit does not apply
// Every error is an InputError "<file>: <JSON path>: ..." (failAt, scene/gltf_accessors.hpp).

#include <cstddef>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_asset.hpp"
#include "scene/mesh.hpp"
#include "scene/texture.hpp"

namespace orbit::scene {

/// The most vertices and indices a file may give, all primitives and nodes together: a small
/// file naming one large accessor from a thousand nodes must not allocate gigabytes. Likewise
/// the numbers all animation channels together may read (times and value components).
inline constexpr std::size_t kMaxGltfVertices = std::size_t{1} << 25, kMaxGltfIndices = std::size_t{1} << 27;
inline constexpr std::size_t kMaxGltfKeyNumbers = std::size_t{1} << 24;

bool allFinite(const std::vector<double>& v);

/// How far from unit length a rotation in a file may be and be normalized without a word: float
/// storage leaves a unit quaternion within about 1e-7 of it, and exporters that round their
/// components (several Khronos samples) about 1.5e-4; further than this is no rounding.
inline constexpr double kUnitTolerance = 1e-3;
/// kUnitTolerance as messages write it: "0.001".
std::string formatTolerance();

// The asset (gltf_parse.cpp).

/// tinygltf's model of the file held in `bytes` (.glb when it starts with "glTF"); images are
/// kept undecoded. Throws InputError "<name>: ..." for what tinygltf refuses and for a required
/// extension.
tinygltf::Model parseModel(std::span<const unsigned char> bytes, const std::string& name, const std::string& folder);

/// The scene to show: `scene`, or the file's default, or its first.
const tinygltf::Scene& chosenScene(const tinygltf::Model& model, std::optional<int> scene, const std::string& name);

/// The nodes below `roots`, parents before children, each with its local transform (mesh
/// numbers still the file's); `fileIndex` maps each to its index in the file. A node met twice
/// is in a cycle or has two parents, which glTF forbids.
std::vector<GltfNode> sceneNodes(const tinygltf::Model& model, const std::vector<int>& roots, const std::string& file,
                                 std::vector<int>& fileIndex, std::vector<std::string>& warnings);

// Resources (gltf_resources.cpp).

/// A texture's sampler (-1: the specification's defaults, linear and repeat).
TextureSampling textureSampling(const tinygltf::Model& model, int sampler, const std::string& file);

/// The diffuseTexture name of image `image`: the file its URI names in `folder` (checked to be
/// there), or "<file>#images[N]" for an embedded one, decoded into `textures` once.
std::string imageTexture(const tinygltf::Model& model, int image, const std::string& file, const std::string& folder,
                         std::map<std::string, Texture>& textures);

// Materials (gltf_materials.cpp).

/// Material `material` of the file (-1: glTF's default); `path` is the primitive that uses it.
Material gltfMaterial(const tinygltf::Model& model, int material, const std::string& path, const std::string& file,
                      const std::string& folder, std::map<std::string, Texture>& textures);

/// n of the TEXCOORD_n that `material`'s base colour texture reads (0 without one).
int texCoordSet(const tinygltf::Model& model, int material, const std::string& file);

// Meshes (gltf_meshes.cpp).

/// Every node's mesh built once (twice when mirroring and plain nodes share it), and the nodes'
/// mesh numbers changed from the file's to the asset's.
void readMeshes(const tinygltf::Model& model, const std::string& folder, GltfAsset& asset);

// Animation channels (gltf_channels.cpp).

/// Every animation of the file, with the channels that move nodes of the chosen scene (`nodeOf`:
/// file node index -> asset node, -1 when outside it).
void readAnimations(const tinygltf::Model& model, const std::vector<int>& nodeOf, GltfAsset& asset);

// Cameras (gltf_cameras.cpp).

/// The file's cameras that nodes of the scene use.
void readCameras(const tinygltf::Model& model, GltfAsset& asset);

// What is not applied (gltf_unapplied.cpp).

/// Appends one warning "<file>: not applied: ..." naming what the file uses that Orbit does not
/// apply, with how many of each: skins (drawn in the bind pose), morph targets, the material
/// parts that diffuse shading leaves out (normal, occlusion and emissive, metallic-roughness,
/// alpha modes other than OPAQUE) and the extensions it uses. Nothing for a file that uses none.
void warnUnapplied(const tinygltf::Model& model, std::vector<std::string>& warnings, const std::string& file);

}  // namespace orbit::scene
