// glTF accessors: typed, strided, sparse views into buffers, read with every bound checked so
// a malformed file is an error naming the accessor, never a read past the end of a buffer.

#include <cstring>
#include <limits>

#include "schemas/gltf_internal.h"

namespace hds::gltf {
namespace {

int ComponentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return 8;
    default:
      return 0;
  }
}

int ComponentsPerElement(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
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

// One component at `p`, with the glTF normalization rules for integer types.
double DecodeComponent(const unsigned char* p, int componentType, bool normalized) {
  auto load = [p](auto sample) {
    decltype(sample) v;
    std::memcpy(&v, p, sizeof v);  // unaligned-safe
    return v;
  };
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = load(int8_t());
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const double v = load(uint8_t());
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double v = load(int16_t());
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double v = load(uint16_t());
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT:
      return load(int32_t());
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      const double v = load(uint32_t());
      return normalized ? v / 4294967295.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return load(float());
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return load(double());
    default:
      return 0.0;
  }
}

// A validated strided range of bytes inside one buffer.
struct ByteView {
  const unsigned char* data = nullptr;
  size_t stride = 0;
};

// Checks that `count` elements of `elementBytes` at `byteOffset` inside bufferView `viewIndex`
// (stride `stride`, 0 = packed) lie inside the view and the view inside its buffer.
ByteView ValidatedView(const tinygltf::Model& model, int viewIndex, size_t byteOffset, size_t count,
                       size_t elementBytes, bool allowStride, const std::string& what) {
  if (viewIndex < 0 || size_t(viewIndex) >= model.bufferViews.size())
    throw GltfError(what + " names bufferView " + std::to_string(viewIndex) +
                    ", which does not exist (the file has " +
                    std::to_string(model.bufferViews.size()) + ")");
  const tinygltf::BufferView& view = model.bufferViews[size_t(viewIndex)];
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
    throw GltfError(what + ": bufferView " + std::to_string(viewIndex) + " names buffer " +
                    std::to_string(view.buffer) + ", which does not exist");
  const tinygltf::Buffer& buffer = model.buffers[size_t(view.buffer)];
  const std::string beyond = what + " reads beyond buffer " + std::to_string(view.buffer);
  if (view.byteOffset > buffer.data.size() ||
      view.byteLength > buffer.data.size() - view.byteOffset)
    throw GltfError(beyond + " (bufferView " + std::to_string(viewIndex) + " spans bytes " +
                    std::to_string(view.byteOffset) + "+" + std::to_string(view.byteLength) +
                    " of a " + std::to_string(buffer.data.size()) + "-byte buffer)");
  const size_t stride = (allowStride && view.byteStride != 0) ? view.byteStride : elementBytes;
  if (stride < elementBytes)
    throw GltfError(what + ": byteStride " + std::to_string(stride) +
                    " is smaller than one element (" + std::to_string(elementBytes) + " bytes)");
  if (count > 0) {
    // offset + stride*(count-1) + elementBytes <= byteLength, without overflow.
    const size_t maxSize = std::numeric_limits<size_t>::max();
    if (count - 1 > (maxSize - elementBytes) / stride)
      throw GltfError(beyond + " (count " + std::to_string(count) + " x stride " +
                      std::to_string(stride) + " overflows)");
    const size_t span = stride * (count - 1) + elementBytes;
    if (byteOffset > view.byteLength || span > view.byteLength - byteOffset)
      throw GltfError(beyond + " (" + std::to_string(count) + " elements of " +
                      std::to_string(elementBytes) + " bytes, stride " + std::to_string(stride) +
                      ", from offset " + std::to_string(byteOffset) + " need " +
                      std::to_string(span) + " bytes; bufferView " + std::to_string(viewIndex) +
                      " has " + std::to_string(view.byteLength) + ")");
  }
  return {buffer.data.data() + view.byteOffset + byteOffset, stride};
}

const tinygltf::Accessor& CheckedAccessor(const tinygltf::Model& model, int accessor,
                                          const std::string& user) {
  if (accessor < 0 || size_t(accessor) >= model.accessors.size())
    throw GltfError(user + ": accessor " + std::to_string(accessor) +
                    " does not exist (the file has " + std::to_string(model.accessors.size()) +
                    ")");
  return model.accessors[size_t(accessor)];
}

}  // namespace

size_t AccessorCount(const tinygltf::Model& model, int accessor, const std::string& user) {
  return CheckedAccessor(model, accessor, user).count;
}

std::vector<float> ReadAccessorFloats(const tinygltf::Model& model, int accessorIndex,
                                      const std::string& user, int* components) {
  const tinygltf::Accessor& acc = CheckedAccessor(model, accessorIndex, user);
  const std::string what = user + ": accessor " + std::to_string(accessorIndex);
  const int n = ComponentsPerElement(acc.type);
  const int bytes = ComponentBytes(acc.componentType);
  if (n == 0 || bytes == 0)
    throw GltfError(what + " has an unknown type " + std::to_string(acc.type) +
                    " / componentType " + std::to_string(acc.componentType));
  *components = n;
  const size_t elementBytes = size_t(n) * size_t(bytes);
  ByteView view;
  if (acc.bufferView >= 0)
    view =
        ValidatedView(model, acc.bufferView, acc.byteOffset, acc.count, elementBytes, true, what);
  else if (acc.count > (size_t(1) << 28) / size_t(n))  // zeros not backed by any buffer
    throw GltfError(what + " has an implausible count " + std::to_string(acc.count));
  std::vector<float> out(acc.count * size_t(n), 0.0f);  // no bufferView: zeros (spec)
  if (acc.bufferView >= 0) {
    for (size_t i = 0; i < acc.count; ++i)
      for (int c = 0; c < n; ++c)
        out[i * size_t(n) + size_t(c)] =
            float(DecodeComponent(view.data + i * view.stride + size_t(c) * size_t(bytes),
                                  acc.componentType, acc.normalized));
  }
  if (acc.sparse.isSparse) {
    const size_t sparseCount = size_t(std::max(acc.sparse.count, 0));
    const int indexBytes = ComponentBytes(acc.sparse.indices.componentType);
    if (indexBytes == 0 || acc.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
      throw GltfError(what + ": sparse indices have component type " +
                      std::to_string(acc.sparse.indices.componentType));
    const ByteView indices =
        ValidatedView(model, acc.sparse.indices.bufferView, size_t(acc.sparse.indices.byteOffset),
                      sparseCount, size_t(indexBytes), false, what + " (sparse indices)");
    const ByteView values =
        ValidatedView(model, acc.sparse.values.bufferView, size_t(acc.sparse.values.byteOffset),
                      sparseCount, elementBytes, false, what + " (sparse values)");
    for (size_t s = 0; s < sparseCount; ++s) {
      const double target = DecodeComponent(indices.data + s * indices.stride,
                                            acc.sparse.indices.componentType, false);
      if (target < 0 || target >= double(acc.count))
        throw GltfError(what + ": sparse index " + std::to_string(size_t(target)) +
                        " is out of range (count " + std::to_string(acc.count) + ")");
      for (int c = 0; c < n; ++c)
        out[size_t(target) * size_t(n) + size_t(c)] =
            float(DecodeComponent(values.data + s * values.stride + size_t(c) * size_t(bytes),
                                  acc.componentType, acc.normalized));
    }
  }
  return out;
}

std::vector<uint32_t> ReadAccessorIndices(const tinygltf::Model& model, int accessorIndex,
                                          const std::string& user) {
  const tinygltf::Accessor& acc = CheckedAccessor(model, accessorIndex, user);
  const std::string what = user + ": accessor " + std::to_string(accessorIndex);
  if (acc.type != TINYGLTF_TYPE_SCALAR ||
      (acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
       acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
       acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
    throw GltfError(what + " is used as indices but is not an unsigned byte/short/int scalar");
  // Decoded directly: the float path would lose precision above 2^24.
  const int bytes = ComponentBytes(acc.componentType);
  ByteView view;
  if (acc.bufferView >= 0)
    view =
        ValidatedView(model, acc.bufferView, acc.byteOffset, acc.count, size_t(bytes), true, what);
  else if (acc.count > (size_t(1) << 28))
    throw GltfError(what + " has an implausible count " + std::to_string(acc.count));
  std::vector<uint32_t> out(acc.count, 0);
  if (acc.bufferView >= 0) {
    for (size_t i = 0; i < acc.count; ++i)
      out[i] = uint32_t(DecodeComponent(view.data + i * view.stride, acc.componentType, false));
  }
  if (acc.sparse.isSparse) {
    int components = 0;
    const std::vector<float> dense = ReadAccessorFloats(model, accessorIndex, user, &components);
    for (size_t i = 0; i < acc.count; ++i) out[i] = uint32_t(dense[i]);
  }
  return out;
}

}  // namespace hds::gltf
