#pragma once
// The built-in teapot, "builtin:teapot": a shape of the project's own design (not Newell's
// patches). Three parts, each a closed surface, counter-clockwise seen from outside, with exact
// normals from its parametrization:
//   - body and lid: one surface of revolution about +Y, a profile of cubic Bézier segments from
//     the centre of the flat bottom up to the top of the knob (a groove marks the lid);
//   - spout on +X: a tapering tube swept along a curve in the z = 0 plane, rising from the
//     body's side, capped at its tip;
//   - handle on -X: a tube of elliptic section swept along a C-shaped curve in the z = 0 plane.
// Spout and handle start inside the body (their hidden ends are capped too), so the parts
// interpenetrate but every part is closed. The teapot is mirror-symmetric in z only.
// As the other built-ins (builtin_meshes.hpp): centred on the origin (the centre of its bounds),
// largest extent 2 (along X, spout tip to handle), one material.
// uv: u runs around the axis (body) or around the tube (spout, handle), v along the profile from
// the bottom (v = 0) to the knob (v = 1) or along the tube from its hidden end (v = 0); the caps
// are mapped flat onto the unit square.

#include "scene/mesh.hpp"

namespace orbit::scene {

/// The teapot. `detail` (>= 4) sets the tessellation: 4·detail segments around the body and
/// detail rows per profile segment; spout and handle get 2·detail sides and 2·detail rows per
/// path segment. The default gives about 25,000 triangles. Throws InputError when detail < 4.
Mesh makeTeapot(unsigned detail = 16);

}  // namespace orbit::scene
