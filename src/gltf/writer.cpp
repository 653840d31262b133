#include "gltf/writer.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include "io/text_file.hpp"
#include "text/json_text.hpp"

namespace mocapkf::gltf {

double metres_per_unit(const motion::Skeleton& skeleton) {
  return skeleton.unit_to_cm > 0.0 ? skeleton.unit_to_cm / 100.0 : 1.0;
}

namespace {

// `text` with every byte that is not part of a valid UTF-8 sequence replaced by U+FFFD
// (nlohmann's decoder, the one the CLI's JSON output uses).
std::string valid_utf8(const std::string& text) {
  const std::string quoted = mocapkf::text::json_text(nlohmann::json(text));
  return nlohmann::json::parse(quoted).get<std::string>();
}

}  // namespace

std::vector<std::string> node_names(const motion::Skeleton& skeleton) {
  const std::size_t n = skeleton.joints.size();
  std::vector<std::string> wanted(n), out(n);
  for (std::size_t j = 0; j < n; ++j) {
    wanted[j] = valid_utf8(skeleton.joints[j].name);
    if (wanted[j].empty()) wanted[j] = "joint" + std::to_string(j);
  }
  // Names kept as they are claim theirs first, so a later duplicate is the one renamed.
  std::set<std::string> used;
  std::vector<bool> kept(n, false);
  for (std::size_t j = 0; j < n; ++j)
    if (wanted[j] == skeleton.joints[j].name && used.insert(wanted[j]).second) {
      out[j] = wanted[j];
      kept[j] = true;
    }
  for (std::size_t j = 0; j < n; ++j) {
    if (kept[j]) continue;
    std::string name = wanted[j];
    for (int k = 2; used.count(name); ++k) name = wanted[j] + "_" + std::to_string(k);
    used.insert(name);
    out[j] = name;
  }
  return out;
}

std::vector<io::RenamedJoint> renamed_nodes(const motion::Skeleton& skeleton) {
  const std::vector<std::string> names = node_names(skeleton);
  std::vector<io::RenamedJoint> out;
  for (std::size_t j = 0; j < names.size(); ++j)
    if (names[j] != skeleton.joints[j].name) out.push_back({static_cast<int>(j), skeleton.joints[j].name, names[j]});
  return out;
}

namespace {

// One buffer, each accessor's data in its own tightly packed view (4-byte aligned throughout).
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model) : model_(model) {
    model_.buffers.emplace_back();
    model_.buffers.back().name = "data";
  }

  template <typename T>
  int add(const std::vector<T>& values, int component_type, int type, std::size_t count, int target = 0,
          std::vector<double> min = {}, std::vector<double> max = {}) {
    std::vector<unsigned char>& data = model_.buffers.front().data;
    while (data.size() % 4) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    data.insert(data.end(), bytes, bytes + view.byteLength);
    model_.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    accessor.byteOffset = 0;
    accessor.componentType = component_type;
    accessor.count = count;
    accessor.type = type;
    accessor.minValues = std::move(min);
    accessor.maxValues = std::move(max);
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
};

// Per-component minimum and maximum of `values` taken `width` at a time (float32, as stored).
void bounds(const std::vector<float>& values, int width, std::vector<double>& min, std::vector<double>& max) {
  min.assign(static_cast<std::size_t>(width), std::numeric_limits<double>::infinity());
  max.assign(static_cast<std::size_t>(width), -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::size_t c = i % static_cast<std::size_t>(width);
    min[c] = std::min(min[c], static_cast<double>(values[i]));
    max[c] = std::max(max[c], static_cast<double>(values[i]));
  }
}

// One octahedron per node at its rest position, skinned to that node alone: a visible stand-in
// for the skeleton (glTF has no bone display) that importers bind to the armature.
void add_mesh(tinygltf::Model& model, BufferBuilder& buffer, const motion::FramePositions& rest, double radius) {
  std::vector<float> positions;
  std::vector<std::uint16_t> joints;
  std::vector<float> weights;
  std::vector<std::uint32_t> indices;
  static constexpr int kFaces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                       {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (Eigen::Index j = 0; j < rest.cols(); ++j) {
    const auto base = static_cast<std::uint32_t>(positions.size() / 3);
    for (int v = 0; v < 6; ++v) {
      Eigen::Vector3d p = rest.col(j);
      p[v < 2 ? 0 : v < 4 ? 2 : 1] += (v % 2 == 0 ? radius : -radius);
      for (int c = 0; c < 3; ++c) positions.push_back(static_cast<float>(p[c]));
      joints.insert(joints.end(), {static_cast<std::uint16_t>(j), 0, 0, 0});
      weights.insert(weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
    }
    for (const auto& face : kFaces)
      for (int k : face) indices.push_back(base + static_cast<std::uint32_t>(k));
  }
  std::vector<double> min, max;
  bounds(positions, 3, min, max);
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] = buffer.add(positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                                positions.size() / 3, TINYGLTF_TARGET_ARRAY_BUFFER, min, max);
  primitive.attributes["JOINTS_0"] = buffer.add(joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4,
                                                joints.size() / 4, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.attributes["WEIGHTS_0"] = buffer.add(weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4,
                                                 weights.size() / 4, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.indices = buffer.add(indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size(),
                                 TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  tinygltf::Mesh mesh;
  mesh.name = "joints";
  mesh.primitives.push_back(primitive);
  model.meshes.push_back(mesh);
}

}  // namespace

std::string glb_bytes(const motion::Skeleton& skeleton, const Animation& animation, GlbSummary* summary) {
  const double scale = metres_per_unit(skeleton);
  const std::vector<std::string> names = node_names(skeleton);
  const auto n = static_cast<int>(skeleton.joints.size());
  if (n == 0) throw std::invalid_argument("the skeleton has no joints");
  if (n > std::numeric_limits<std::uint16_t>::max())
    throw std::invalid_argument("the skeleton has " + std::to_string(n) + " joints; a glTF skin holds at most 65535");

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "mocapkf";
  // How the times map to the file's frames, for importers that key by frame number
  // (scripts/blender/import_mocapkf.py): time = file frame · frame_time.
  {
    tinygltf::Value::Array key_frames;
    for (const int k : animation.keys) key_frames.emplace_back(k + animation.first_frame);
    tinygltf::Value::Object info{{"frame_time", tinygltf::Value(animation.frame_time)},
                                 {"first_frame", tinygltf::Value(animation.first_frame)},
                                 {"file_frames", tinygltf::Value(animation.first_frame + animation.frames)},
                                 {"keys", tinygltf::Value(key_frames)}};
    model.asset.extras = tinygltf::Value(tinygltf::Value::Object{{"mocapkf", tinygltf::Value(info)}});
  }
  BufferBuilder buffer(model);

  // Nodes 0 … n − 1 are the joints, in joint order; node n holds the mesh.
  tinygltf::Scene scene;
  scene.name = "mocapkf";
  for (int j = 0; j < n; ++j) {
    const motion::Joint& joint = skeleton.joints[static_cast<std::size_t>(j)];
    tinygltf::Node node;
    node.name = names[static_cast<std::size_t>(j)];
    node.translation = {joint.offset.x() * scale, joint.offset.y() * scale, joint.offset.z() * scale};
    model.nodes.push_back(node);
    if (joint.parent < 0)
      scene.nodes.push_back(j);
    else
      model.nodes[static_cast<std::size_t>(joint.parent)].children.push_back(j);
  }

  // The bind pose is the rest pose (offsets, no rotation): its inverse is a translation.
  const motion::FramePositions rest = motion::rest_positions(skeleton) * scale;
  std::vector<float> inverse_bind;
  tinygltf::Skin skin;
  skin.name = "skeleton";
  for (int j = 0; j < n; ++j) {
    skin.joints.push_back(j);
    const Eigen::Vector3d p = rest.col(j);
    const float m[16] = {1,
                         0,
                         0,
                         0,
                         0,
                         1,
                         0,
                         0,
                         0,
                         0,
                         1,
                         0,
                         static_cast<float>(-p.x()),
                         static_cast<float>(-p.y()),
                         static_cast<float>(-p.z()),
                         1};
    inverse_bind.insert(inverse_bind.end(), m, m + 16);
  }
  if (scene.nodes.size() == 1) skin.skeleton = scene.nodes.front();
  skin.inverseBindMatrices =
      buffer.add(inverse_bind, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, static_cast<std::size_t>(n));
  model.skins.push_back(skin);

  const double height = motion::skeleton_height(skeleton) * scale;
  add_mesh(model, buffer, rest, height > 0 ? 0.01 * height : 0.01);
  tinygltf::Node mesh_node;
  mesh_node.name = "joints";
  mesh_node.mesh = 0;
  mesh_node.skin = 0;
  model.nodes.push_back(mesh_node);
  scene.nodes.push_back(n);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  // One input accessor of key times shared by every sampler.
  std::vector<float> times;
  for (const double t : animation.times) {
    const auto f = static_cast<float>(t);
    if (!times.empty() && !(f > times.back()))
      throw std::invalid_argument("key times " + std::to_string(times.back()) + " s and " + std::to_string(t) +
                                  " s are equal in float32; glTF needs strictly increasing times");
    times.push_back(f);
  }
  const int input = buffer.add(times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, times.size(), 0,
                               {static_cast<double>(times.front())}, {static_cast<double>(times.back())});
  tinygltf::Animation anim;
  anim.name = "keys";
  check_tangents(animation);
  const bool cubic = animation.sampling == Sampling::CubicSpline;
  const std::string interpolation = cubic ? "CUBICSPLINE" : "LINEAR";
  const auto add_channel = [&](int node, const char* path, const std::vector<float>& values, int type,
                               std::size_t count) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = buffer.add(values, TINYGLTF_COMPONENT_TYPE_FLOAT, type, cubic ? 3 * count : count);
    sampler.interpolation = interpolation;
    anim.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(anim.samplers.size()) - 1;
    channel.target_node = node;
    channel.target_path = path;
    anim.channels.push_back(channel);
  };
  // CUBICSPLINE stores each key as (in-tangent, value, out-tangent); LINEAR the value alone.
  const auto push = [](std::vector<float>& out, const auto& v, double factor) {
    for (Eigen::Index c = 0; c < v.size(); ++c) out.push_back(static_cast<float>(v[c] * factor));
  };
  for (const JointTrack& track : animation.tracks) {
    if (!track.rotations.empty()) {
      std::vector<float> values;
      for (std::size_t k = 0; k < track.rotations.size(); ++k) {
        if (cubic) push(values, track.rotation_in[k], 1.0);
        push(values, track.rotations[k].coeffs(), 1.0);  // x, y, z, w
        if (cubic) push(values, track.rotation_out[k], 1.0);
      }
      add_channel(track.joint, "rotation", values, TINYGLTF_TYPE_VEC4, track.rotations.size());
    }
    if (!track.translations.empty()) {
      std::vector<float> values;
      for (std::size_t k = 0; k < track.translations.size(); ++k) {
        if (cubic) push(values, track.translation_in[k], scale);
        push(values, track.translations[k], scale);
        if (cubic) push(values, track.translation_out[k], scale);
      }
      add_channel(track.joint, "translation", values, TINYGLTF_TYPE_VEC3, track.translations.size());
    }
  }
  model.animations.push_back(anim);

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true))
    throw std::runtime_error("tinygltf could not serialise the glTF model");
  std::string bytes = out.str();
  if (summary) {
    summary->renamed = renamed_nodes(skeleton);
    summary->metres_per_unit = scale;
    summary->unit_known = skeleton.unit_to_cm > 0.0;
    summary->nodes = n;
    summary->channels = static_cast<int>(anim.channels.size());
    summary->bytes = bytes.size();
  }
  return bytes;
}

GlbSummary write_glb_file(const motion::Skeleton& skeleton, const Animation& animation,
                          const std::filesystem::path& path) {
  GlbSummary summary;
  const std::string bytes = glb_bytes(skeleton, animation, &summary);
  io::write_text_file(path,
                      [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
  return summary;
}

}  // namespace mocapkf::gltf
