// The glTF model of an export as tinygltf holds it, and its serialization: the export stage's
// own (and its tests'), so that the public export.hpp includes no third-party glTF header.
#pragma once
#include <doodle/export.hpp>
#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace doodle {

// Appends typed data to the model's first buffer, each view 4-byte aligned (glTF's alignment rule
// for every accessor component type we use): our own exports and a character rig's keys.
class BufferWriter {
 public:
  explicit BufferWriter(tinygltf::Model& model) : model_(model) {
    if (model_.buffers.empty()) model_.buffers.emplace_back();
  }

  template <class T>
  int add_view(const std::vector<T>& values, int target, int byte_stride = 0) {
    auto& data = model_.buffers[0].data;
    while (data.size() % 4 != 0) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    view.byteStride = size_t(byte_stride);
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    data.insert(data.end(), bytes, bytes + view.byteLength);
    model_.bufferViews.push_back(view);
    return int(model_.bufferViews.size()) - 1;
  }

  // An accessor over a whole view; min/max when given (POSITION and animation inputs need them).
  int add_accessor(int view, int component_type, size_t count, int type, std::vector<double> min = {},
                   std::vector<double> max = {}) {
    tinygltf::Accessor accessor;
    accessor.bufferView = view;
    accessor.byteOffset = 0;
    accessor.componentType = component_type;
    accessor.count = count;
    accessor.type = type;
    accessor.minValues = std::move(min);
    accessor.maxValues = std::move(max);
    model_.accessors.push_back(accessor);
    return int(model_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
};

// One animation whose channels share one time input (the clip's times as floats, with their
// bounds) and move with LINEAR keys: the animation of every export.
class AnimationWriter {
 public:
  AnimationWriter(BufferWriter& writer, const std::vector<double>& times, std::string name) : writer_(writer) {
    std::vector<float> keys;
    for (double t : times) keys.push_back(float(t));
    count_ = keys.size();
    input_ = writer_.add_accessor(writer_.add_view(keys, 0), TINYGLTF_COMPONENT_TYPE_FLOAT, count_,
                                  TINYGLTF_TYPE_SCALAR, {double(keys.front())}, {double(keys.back())});
    animation.name = std::move(name);
  }

  // `node`'s `path` ("translation", "rotation") through `values`: one VEC3 or VEC4 (`type`) per time.
  void add_channel(int node, const char* path, const std::vector<float>& values, int type) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input_;
    sampler.output = writer_.add_accessor(writer_.add_view(values, 0), TINYGLTF_COMPONENT_TYPE_FLOAT, count_, type);
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = int(animation.samplers.size()) - 1;
    channel.target_node = node;
    channel.target_path = path;
    animation.channels.push_back(channel);
  }

  tinygltf::Animation animation;

 private:
  BufferWriter& writer_;
  int input_ = -1;
  size_t count_ = 0;
};

// glTF 2.0: one node per rig joint in the rig's hierarchy, one skin over them with inverse bind
// matrices of the reference pose, a root node holding the strokes' ribbon mesh (each vertex
// bound with weight 1 to the joint that carries its bone), and one animation "doodle" with
// LINEAR translation (hip) and rotation keys at the clip's times. Fails on an empty clip.
Result<tinygltf::Model> build_gltf_model(const Skeleton& skeleton, const ExportClip& clip,
                                         const ExportOptions& options = {});

enum class GltfContainer { binary, json };  // .glb, or .gltf with the buffer embedded as a data URI
Result<std::string> serialize_gltf(const tinygltf::Model& model, GltfContainer container);

}  // namespace doodle
