#pragma once
// Reading glTF 2.0 accessors (tinygltf's parsed model) into doubles, with every check the
// specification implies done here, whatever tinygltf checked: indices in range (accessors,
// buffer views, buffers), the accessor's elements inside its buffer view and the view inside its
// buffer, a stride no smaller than an element, component types and element types allowed for the
// use, sparse substitutions in range, finite values. Normalized integers become [0, 1] or [-1, 1]
// as the specification's table says (unsigned c / max, signed max(c / max, -1)). An error is an
// InputError "<file>: accessors[3]: ..." naming the JSON path.

#include <span>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace orbit::scene {

/// What a use of an accessor allows.
struct AccessorUse {
  std::string what;                 ///< for messages: "POSITION", "indices", a JSON path
  std::vector<int> types;           ///< TINYGLTF_TYPE_* allowed
  std::vector<int> componentTypes;  ///< TINYGLTF_COMPONENT_TYPE_* allowed
  bool integersNormalized = false;  ///< integer components must be normalized (colours, coordinates)
  bool integersPlain = false;       ///< integer components must not be normalized (indices)
  bool vertexAttribute = true;      ///< false for indices: their view may not have a byteStride
};

/// The accessor's elements, `components` doubles each (1 for SCALAR, 2 for VEC2, ...).
struct AccessorData {
  int components = 0;
  std::vector<double> values;  ///< count × components
  std::size_t count() const { return components ? values.size() / std::size_t(components) : 0; }
};

/// Throws the glTF loader's InputError: "<file>: <JSON path>: <message>".
[[noreturn]] void failAt(const std::string& file, const std::string& path, const std::string& message);

/// Reads accessor `index` of `model` for `use`. `file` names the file in messages.
AccessorData readAccessor(const tinygltf::Model& model, int index, const AccessorUse& use, const std::string& file);

/// The bytes of buffer view `view` (an embedded image's), checked to lie inside its buffer.
std::span<const unsigned char> bufferViewBytes(const tinygltf::Model& model, int view, const std::string& file,
                                               const std::string& path);

/// The element count an accessor declares (before it is read), or 0 for an index out of range.
std::size_t declaredCount(const tinygltf::Model& model, int index);

}  // namespace orbit::scene
