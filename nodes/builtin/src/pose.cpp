#include "furrow/nodes/pose.h"

#include "furrow/nodes/objects.h"
#include "registration.h"

#include <furrow/animation/pose_animation.h>
#include <furrow/animation/pose_file.h>
#include <furrow/mesh/read_mesh.h>

#include <optional>

#include <filesystem>

namespace furrow::nodes {

using graph::Json;

// The parsed pose file, kept on the published pose so the next frame need not re-read it.
struct PoseObjectCache {
  std::filesystem::path path;
  std::string animationName;
  std::filesystem::file_time_type modified;
  const SkeletonObject* skeleton = nullptr;
  animation::PoseAnimation animation;   // a pose JSON file
  std::optional<mesh::Animation> gltf;  // or a glTF file's animation
};

namespace {

using Plugs = PoseNode::Plugs;

bool isGltf(const std::filesystem::path& path) {
  const std::string e = mesh::lowercaseExtension(path);
  return e == ".glb" || e == ".gltf";
}

// The named (or first) animation of a glTF file whose skin has the skeleton's joints.
mesh::Animation readGltfAnimation(const std::filesystem::path& path, const std::string& name, const mesh::Skeleton& s) {
  const mesh::LoadedMesh file = mesh::readMesh(path);
  if (!file.skeleton) throw std::invalid_argument(path.string() + ": no skin, so no joint animation");
  const auto& joints = file.skeleton->joints;
  if (joints.size() != s.joints.size())
    throw std::invalid_argument(path.string() + ": its skin has " + std::to_string(joints.size()) + " joints, the skeleton " +
                                std::to_string(s.joints.size()));
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name != s.joints[j].name)
      throw std::invalid_argument(path.string() + ": skin joint " + std::to_string(j) + " is '" + joints[j].name +
                                  "', the skeleton's '" + s.joints[j].name + "'");
  if (file.animations.empty()) throw std::invalid_argument(path.string() + ": the file has no animation");
  if (name.empty()) return file.animations.front();
  for (const auto& a : file.animations)
    if (a.name == name) return a;
  throw std::invalid_argument(path.string() + ": no animation named '" + name + "'");
}

// The parsed pose file: the previous frame's when the file (path, modification time), the
// animation name and the skeleton are unchanged, else read afresh.
std::shared_ptr<const PoseObjectCache> poseFileCache(graph::ComputeContext& c, const std::filesystem::path& path,
                                                     const std::shared_ptr<const SkeletonObject>& skeleton) {
  std::error_code ec;
  const auto modified = std::filesystem::last_write_time(path, ec);
  const std::string& animationName = c.get(Plugs::animation);
  if (const auto previous = c.previous(Plugs::pose)) {
    auto old = previous->fileCache;
    if (old && old->path == path && old->animationName == animationName && !ec && old->modified == modified &&
        old->skeleton == skeleton.get())
      return old;
  }
  auto fresh = std::make_shared<PoseObjectCache>();
  fresh->path = path;
  fresh->animationName = animationName;
  fresh->modified = modified;
  fresh->skeleton = skeleton.get();
  if (isGltf(path)) fresh->gltf = readGltfAnimation(path, animationName, skeleton->skeleton);
  else fresh->animation = animation::readPoseAnimation(path, skeleton->skeleton);
  return fresh;
}

// The file's pose at the context's frame (glTF: its time) into `pose`; sets keyCount, firstFrame
// and lastFrame (a glTF animation's span over its joint tracks, in frames).
void samplePoseFile(graph::ComputeContext& c, const PoseObjectCache& cache, const mesh::Skeleton& s, animation::Pose& pose) {
  if (cache.gltf) {
    pose = animation::sampleGltfAnimation(*cache.gltf, s, c.context().time);
    double first = 0, last = 0;
    size_t keys = 0;
    for (const auto& track : cache.gltf->joint_tracks) {
      if (track.times.empty()) continue;
      first = keys ? std::min(first, track.times.front()) : track.times.front();
      last = keys ? std::max(last, track.times.back()) : track.times.back();
      keys = std::max(keys, track.times.size());
    }
    c.set(Plugs::keyCount, graph::Int(keys));
    c.set(Plugs::firstFrame, first * c.context().fps);
    c.set(Plugs::lastFrame, last * c.context().fps);
  } else {
    animation::samplePoseAnimation(cache.animation, c.context().frame, pose);
    c.set(Plugs::keyCount, graph::Int(cache.animation.keys.size()));
    c.set(Plugs::firstFrame, cache.animation.firstFrame());
    c.set(Plugs::lastFrame, cache.animation.lastFrame());
  }
}

// The host's per-joint overrides (input 'joints') on top of `pose`: local TRS replaced, or
// model-space targets when space is "model".
void applyJointOverrides(graph::ComputeContext& c, const mesh::Skeleton& s, animation::Pose& pose) {
  const Json& joints = c.get(Plugs::joints);
  if (joints.empty()) return;
  const animation::Pose overrides = animation::parsePoseJoints(joints, s, "node '" + c.nodeName() + "' input 'joints'");
  if (c.get(Plugs::space) == "model") {
    std::vector<animation::ModelSpaceJointPose> targets;
    for (int j = 0; j < s.jointCount(); ++j) {
      const auto& o = overrides.joints[static_cast<size_t>(j)];
      if (o.rotation || o.translation) targets.push_back({j, o.rotation, o.translation});
    }
    animation::setModelSpaceJoints(pose, s, targets);
  } else {
    for (int j = 0; j < s.jointCount(); ++j) {
      const auto& o = overrides.joints[static_cast<size_t>(j)];
      auto& target = pose.joints[static_cast<size_t>(j)];
      if (o.rotation) target.rotation = o.rotation;
      if (o.translation) target.translation = o.translation;
    }
  }
}

}  // namespace

void PoseNode::declare(graph::NodeTypeBuilder& t) {
  t.doc(
      "The skeleton's pose at the context frame: a pose file (single pose or keyed animation) "
      "sampled at that frame, with a host's per-joint overrides on top.");
  t.objectInput(Plugs::skeleton).doc("The skeleton (meshSource.skeleton).");
  t.input(Plugs::file, "")
      .path()
      .doc("Pose JSON file (nodes/animation/README.md), or a .glb/.gltf whose skin animation is played; empty = the rest pose.");
  t.input(Plugs::animation, "").doc("glTF files: the animation's name; empty = the first.");
  t.input(Plugs::joints, Json::object())
      .doc("Overrides {\"<joint>\": {\"rotation\": [x, y, z, w], \"translation\": [x, y, z]}} over the file's pose.");
  t.input(Plugs::space, "local")
      .choices({"local", "model"})
      .doc("local: overrides replace the joint's local TRS (glTF channels); model: they are model-space targets.");
  t.objectOutput(Plugs::pose).doc("The pose at the context frame.");
  t.output(Plugs::keyCount).doc("Keys in the pose file (0 without one).");
  t.output(Plugs::firstFrame).doc("First key's frame.");
  t.output(Plugs::lastFrame).doc("Last key's frame.");
  t.affects({Plugs::skeleton, Plugs::file, Plugs::animation, Plugs::joints, Plugs::space},
            {Plugs::pose, Plugs::keyCount, Plugs::firstFrame, Plugs::lastFrame});
  t.timeDependent({Plugs::pose});
}

void PoseNode::compute(graph::ComputeContext& c) const {
  auto skeleton = c.get(Plugs::skeleton);
  const mesh::Skeleton& s = skeleton->skeleton;
  auto result = std::make_shared<PoseObject>();
  result->skeleton = skeleton;
  result->frame = c.context().frame;
  result->pose = animation::restPose(s);

  const std::string& file = c.get(Plugs::file);
  if (!file.empty()) {
    std::shared_ptr<const PoseObjectCache> cache = poseFileCache(c, c.resolvePath(file), skeleton);
    samplePoseFile(c, *cache, s, result->pose);
    result->fileCache = std::move(cache);
  } else {
    c.set(Plugs::keyCount, graph::Int(0));
    c.set(Plugs::firstFrame, 0.0);
    c.set(Plugs::lastFrame, 0.0);
  }
  applyJointOverrides(c, s, result->pose);
  animation::validatePose(result->pose, s);
  c.set(Plugs::pose, std::move(result));
}

FURROW_BUILTIN_NODE(PoseNode, "pose", 1)

}  // namespace furrow::nodes
