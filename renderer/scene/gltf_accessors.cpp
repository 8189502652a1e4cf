#include "scene/gltf_accessors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "base/error.hpp"

namespace orbit::scene {
namespace {

/// Elements an accessor with no buffer view may have (it is zeros, filled by the sparse part):
/// a hostile count must not allocate gigabytes.
constexpr std::size_t kMaxGeneratedValues = std::size_t{1} << 26;

int componentsOf(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

std::size_t componentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

template <typename T>
T load(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);  // glTF is little-endian, as every machine Orbit runs on
  return v;
}

/// One component, normalized as the specification's table says when asked.
double readComponent(const unsigned char* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double c = load<std::int8_t>(p);
      return normalized ? std::max(c / 127.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? load<std::uint8_t>(p) / 255.0 : load<std::uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double c = load<std::int16_t>(p);
      return normalized ? std::max(c / 32767.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return normalized ? load<std::uint16_t>(p) / 65535.0 : load<std::uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return load<std::uint32_t>(p);
    default:
      return load<float>(p);
  }
}

/// Where `count` elements of `elementSize` bytes start in buffer view `view`, `byteOffset` into
/// it, and how far apart they are; every byte of them checked to be inside the view and the view
/// inside its buffer.
struct Located {
  const unsigned char* data;
  std::size_t stride;
};

Located locate(const tinygltf::Model& model, int view, std::size_t byteOffset, std::size_t count,
               std::size_t elementSize, bool strided, const std::string& file, const std::string& path,
               bool strideAllowed = true) {
  if (view < 0 || std::size_t(view) >= model.bufferViews.size())
    failAt(file, path,
           "buffer view " + std::to_string(view) + " does not exist (the file has " +
               std::to_string(model.bufferViews.size()) + ")");
  const tinygltf::BufferView& v = model.bufferViews[std::size_t(view)];
  const std::string viewPath = "bufferViews[" + std::to_string(view) + "]";
  if (v.buffer < 0 || std::size_t(v.buffer) >= model.buffers.size())
    failAt(file, viewPath, "buffer " + std::to_string(v.buffer) + " does not exist");
  const std::size_t bufferSize = model.buffers[std::size_t(v.buffer)].data.size();
  if (v.byteOffset > bufferSize || v.byteLength > bufferSize - v.byteOffset)
    failAt(file, viewPath,
           "bytes " + std::to_string(v.byteOffset) + " to " + std::to_string(v.byteOffset + v.byteLength) +
               " run past the buffer's " + std::to_string(bufferSize));
  if (!strideAllowed && v.byteStride != 0)
    failAt(file, viewPath,
           "byteStride " + std::to_string(v.byteStride) + " on a view of indices (only vertex attributes have one)");
  const std::size_t stride = strided && v.byteStride != 0 ? v.byteStride : elementSize;
  if (stride < elementSize)
    failAt(file, viewPath,
           "byteStride " + std::to_string(stride) + " is smaller than an element (" + std::to_string(elementSize) +
               " bytes)");
  // The last element's end, without overflow: count - 1 strides and one element past the offset.
  const std::size_t room = v.byteLength;
  const bool fits = byteOffset <= room && elementSize <= room - byteOffset &&
                    (count - 1) <= (room - byteOffset - elementSize) / stride;
  if (!fits)
    failAt(file, path,
           std::to_string(count) + " elements of " + std::to_string(elementSize) + " bytes at offset " +
               std::to_string(byteOffset) + " run past " + viewPath + "'s " + std::to_string(room) + " bytes");
  return {model.buffers[std::size_t(v.buffer)].data.data() + v.byteOffset + byteOffset, stride};
}

void checkUse(const tinygltf::Accessor& a, const AccessorUse& use, const std::string& file, const std::string& path) {
  if (std::find(use.types.begin(), use.types.end(), a.type) == use.types.end())
    failAt(file, path, std::string("its type is not one ") + use.what + " may have");
  if (std::find(use.componentTypes.begin(), use.componentTypes.end(), a.componentType) == use.componentTypes.end())
    failAt(file, path, "componentType " + std::to_string(a.componentType) + " is not one " + use.what + " may have");
  const bool integer = a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT;
  if (integer && use.integersNormalized && !a.normalized)
    failAt(file, path, std::string("integer components of ") + use.what + " must be normalized");
  if (integer && use.integersPlain && a.normalized)
    failAt(file, path, std::string(use.what) + " must not be normalized");
}

/// The sparse part's substitutions, applied to `out`.
void applySparse(const tinygltf::Model& model, const tinygltf::Accessor& a, int components, AccessorData& out,
                 const std::string& file, const std::string& path) {
  const auto& sparse = a.sparse;
  const std::string sparsePath = path + ".sparse";
  if (sparse.count < 1 || std::size_t(sparse.count) > a.count)
    failAt(file, sparsePath,
           "count " + std::to_string(sparse.count) + " is not between 1 and the accessor's " + std::to_string(a.count));
  const int indexType = sparse.indices.componentType;
  if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    failAt(file, sparsePath + ".indices", "componentType " + std::to_string(indexType) + " is not an unsigned integer");
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) failAt(file, sparsePath, "a negative byteOffset");
  const auto n = std::size_t(sparse.count);
  const std::size_t element = componentSize(a.componentType) * std::size_t(components);
  const Located indices = locate(model, sparse.indices.bufferView, std::size_t(sparse.indices.byteOffset), n,
                                 componentSize(indexType), false, file, sparsePath + ".indices");
  const Located values = locate(model, sparse.values.bufferView, std::size_t(sparse.values.byteOffset), n, element,
                                false, file, sparsePath + ".values");
  double previous = -1.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double index = readComponent(indices.data + j * indices.stride, indexType, false);
    if (index >= double(a.count) || index <= previous)
      failAt(file, sparsePath + ".indices",
             "index " + std::to_string(std::uint64_t(index)) + " (entry " + std::to_string(j) +
                 ") is out of range or not increasing");
    previous = index;
    for (int c = 0; c < components; ++c)
      out.values[std::size_t(index) * std::size_t(components) + std::size_t(c)] = readComponent(
          values.data + j * element + std::size_t(c) * componentSize(a.componentType), a.componentType, a.normalized);
  }
}

}  // namespace

AccessorData readAccessor(const tinygltf::Model& model, int index, const AccessorUse& use, const std::string& file) {
  if (index < 0 || std::size_t(index) >= model.accessors.size())
    throw InputError(file + ": " + use.what + ": accessor " + std::to_string(index) + " does not exist (the file has " +
                     std::to_string(model.accessors.size()) + ")");
  const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
  const std::string path = "accessors[" + std::to_string(index) + "]";
  const int components = componentsOf(a.type);
  const std::size_t size = componentSize(a.componentType);
  if (components == 0 || size == 0) failAt(file, path, "unknown type or componentType");
  checkUse(a, use, file, path);
  if (a.count == 0) failAt(file, path, "count is 0");
  AccessorData out;
  out.components = components;
  const std::size_t element = size * std::size_t(components);
  if (a.bufferView >= 0) {
    const Located at =
        locate(model, a.bufferView, a.byteOffset, a.count, element, true, file, path, use.vertexAttribute);
    out.values.resize(a.count * std::size_t(components));
    for (std::size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < components; ++c)
        out.values[i * std::size_t(components) + std::size_t(c)] =
            readComponent(at.data + i * at.stride + std::size_t(c) * size, a.componentType, a.normalized);
  } else {
    // Zeros, which only make sense under a sparse part; bounded, as the file cannot bound them.
    if (!a.sparse.isSparse) failAt(file, path, "has neither a buffer view nor a sparse part");
    if (a.count > kMaxGeneratedValues / std::size_t(components))
      failAt(file, path, "count " + std::to_string(a.count) + " without a buffer view is too large");
    out.values.assign(a.count * std::size_t(components), 0.0);
  }
  if (a.sparse.isSparse) applySparse(model, a, components, out, file, path);
  for (std::size_t i = 0; i < out.values.size(); ++i)
    if (!std::isfinite(out.values[i]))
      failAt(file, path, "element " + std::to_string(i / std::size_t(components)) + " is not finite (read as " + use.what + ")");
  return out;
}

std::span<const unsigned char> bufferViewBytes(const tinygltf::Model& model, int view, const std::string& file,
                                               const std::string& path) {
  if (view < 0 || std::size_t(view) >= model.bufferViews.size())
    failAt(file, path, "buffer view " + std::to_string(view) + " does not exist");
  const std::size_t length = model.bufferViews[std::size_t(view)].byteLength;
  if (length == 0) failAt(file, path, "its buffer view is empty");
  const Located at = locate(model, view, 0, 1, length, false, file, path);
  return {at.data, length};
}

std::size_t declaredCount(const tinygltf::Model& model, int index) {
  return index >= 0 && std::size_t(index) < model.accessors.size() ? model.accessors[std::size_t(index)].count : 0;
}

void failAt(const std::string& file, const std::string& path, const std::string& message) {
  throw InputError(file + ": " + path + ": " + message);
}

}  // namespace orbit::scene
