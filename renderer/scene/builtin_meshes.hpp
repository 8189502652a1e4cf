#pragma once
// Meshes the project generates itself, named "builtin:NAME" in scenes. Each is centred on the
// origin with its largest extent about 2 units, counter-clockwise front faces, exact normals.

#include <span>
#include <string_view>

#include "scene/mesh.hpp"
#include "scene/teapot.hpp"  // makeTeapot()

namespace orbit::scene {

/// What scenes put before a built-in mesh's name: "builtin:teapot".
inline constexpr std::string_view kBuiltinPrefix = "builtin:";

/// The names builtinMesh() knows: "cube", "sphere", "torus", "teapot" (teapot.hpp).
std::span<const std::string_view> builtinMeshNames();

/// The mesh called `name` (without the "builtin:" prefix). Throws InputError naming the known
/// meshes when there is no such one.
Mesh builtinMesh(std::string_view name);

/// A cube from -1 to 1, four vertices and two triangles per face (flat normals).
Mesh makeCube();
/// A UV sphere of radius 1: `rings` latitude bands (>= 2) and `segments` longitudes (>= 3).
Mesh makeSphere(unsigned rings = 32, unsigned segments = 64);
/// A torus around +Y: tube centre at distance `major` from the axis, tube radius `minor`.
Mesh makeTorus(float major = 0.7f, float minor = 0.3f, unsigned rings = 64, unsigned sides = 32);

}  // namespace orbit::scene
