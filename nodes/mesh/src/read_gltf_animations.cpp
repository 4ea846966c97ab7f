#include "read_gltf_animations.h"

#include <set>
#include <string>

namespace furrow::mesh::detail {

namespace {

constexpr std::initializer_list<int> kAnimationTypes = {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                                                        TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
                                                        TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};

// The morph weight track of sampler s: target_count weights per key time (MeshFileError otherwise).
MorphWeightTrack readWeightTrack(const GltfContext& ctx, const tinygltf::AnimationSampler& s, const std::string& at,
                                 const std::vector<double>& times, Interpolation interpolation, int target_count) {
  const auto flat = ctx.read(s.output, at + " output", TINYGLTF_TYPE_SCALAR, kAnimationTypes, true);
  if (flat.size() != static_cast<Eigen::Index>(times.size()) * target_count)
    ctx.fail(at + ": " + std::to_string(flat.size()) + " weights for " + std::to_string(times.size()) + " keys and " +
             std::to_string(target_count) + " morph targets");
  MorphWeightTrack track;
  track.times = times;
  track.interpolation = interpolation;
  track.weights = Eigen::Map<const RowMatrixXd>(flat.data(), static_cast<Eigen::Index>(times.size()), target_count);
  return track;
}

// The rotation, translation or scale track of `joint` from sampler s: one value per key time
// (MeshFileError otherwise, or for another target path).
JointTrack readJointTrack(const GltfContext& ctx, const tinygltf::AnimationChannel& ch, const tinygltf::AnimationSampler& s,
                          const std::string& at, int joint, const std::vector<double>& times, Interpolation interpolation) {
  JointTrack track;
  track.joint = joint;
  track.times = times;
  track.interpolation = interpolation;
  if (ch.target_path == "rotation") {
    track.path = JointTrack::Path::Rotation;
    track.values = ctx.read(s.output, at + " output", TINYGLTF_TYPE_VEC4, kAnimationTypes, true);
  } else if (ch.target_path == "translation" || ch.target_path == "scale") {
    track.path = ch.target_path == "scale" ? JointTrack::Path::Scale : JointTrack::Path::Translation;
    track.values = ctx.read(s.output, at + " output", TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT});
  } else {
    ctx.fail(at + ": unknown target path '" + ch.target_path + "'");
  }
  if (track.values.rows() != static_cast<Eigen::Index>(times.size()))
    ctx.fail(at + ": " + std::to_string(times.size()) + " key times but " + std::to_string(track.values.rows()) + " values");
  return track;
}

// Animation a's joint tracks and mesh weights; CUBICSPLINE channels, weights of another node and
// channels on nodes that are not joints are skipped with a warning.
Animation readAnimation(const GltfContext& ctx, size_t a, const std::vector<int>& joint_of_node, int mesh_node, int target_count,
                        Warnings& warnings) {
  const tinygltf::Model& model = ctx.model();
  const tinygltf::Animation& ga = model.animations[a];
  const std::string who = "animation " + std::to_string(a) + " ('" + ga.name + "')";
  Animation anim;
  anim.name = ga.name;
  int skipped_channels = 0;
  std::set<int> skipped_nodes;  // channels on nodes that are not joints: one warning per animation
  for (size_t c = 0; c < ga.channels.size(); ++c) {
    const tinygltf::AnimationChannel& ch = ga.channels[c];
    const std::string at = who + " channel " + std::to_string(c);
    if (ch.sampler < 0 || ch.sampler >= static_cast<int>(ga.samplers.size())) ctx.fail(at + " refers to a missing sampler");
    const tinygltf::AnimationSampler& s = ga.samplers[static_cast<size_t>(ch.sampler)];
    if (s.interpolation == "CUBICSPLINE") {
      warnings.push_back(ctx.path() + ": " + at + ": CUBICSPLINE interpolation is not supported; channel skipped");
      continue;
    }
    const Interpolation interpolation = s.interpolation == "STEP" ? Interpolation::Step : Interpolation::Linear;
    const auto input = ctx.read(s.input, at + " input", TINYGLTF_TYPE_SCALAR, {TINYGLTF_COMPONENT_TYPE_FLOAT});
    std::vector<double> times(input.data(), input.data() + input.size());
    if (ch.target_path == "weights") {
      if (ch.target_node != mesh_node || target_count == 0) {
        warnings.push_back(ctx.path() + ": " + at + ": weights of another node skipped");
        continue;
      }
      anim.morph_weights = readWeightTrack(ctx, s, at, times, interpolation, target_count);
      continue;
    }
    const int joint = ch.target_node >= 0 && ch.target_node < static_cast<int>(joint_of_node.size())
                          ? joint_of_node[static_cast<size_t>(ch.target_node)]
                          : -1;
    if (joint < 0) {
      ++skipped_channels;
      skipped_nodes.insert(ch.target_node);
      continue;
    }
    anim.joint_tracks.push_back(readJointTrack(ctx, ch, s, at, joint, times, interpolation));
  }
  if (skipped_channels > 0) {
    std::string nodes;
    for (int n : skipped_nodes)
      nodes +=
          (nodes.empty() ? "" : ", ") + std::to_string(n) +
          (n >= 0 && n < static_cast<int>(model.nodes.size()) ? " ('" + model.nodes[static_cast<size_t>(n)].name + "')" : "");
    warnings.push_back(ctx.path() + ": " + who + ": " + std::to_string(skipped_channels) +
                       " channel(s) target nodes that are not joints of the skin (" + nodes + "); skipped");
  }
  return anim;
}

}  // namespace

std::vector<Animation> readGltfAnimations(const GltfContext& ctx, const Skeleton& skeleton, int mesh_node, int target_count,
                                          Warnings& warnings) {
  const tinygltf::Model& model = ctx.model();
  std::vector<int> joint_of_node(model.nodes.size(), -1);
  for (int j = 0; j < skeleton.jointCount(); ++j) joint_of_node[static_cast<size_t>(skeleton.joints[j].node)] = j;
  std::vector<Animation> out;
  for (size_t a = 0; a < model.animations.size(); ++a) {
    Animation anim = readAnimation(ctx, a, joint_of_node, mesh_node, target_count, warnings);
    if (anim.joint_tracks.empty() && !anim.morph_weights) {
      warnings.push_back(ctx.path() + ": animation " + std::to_string(a) + " ('" + model.animations[a].name +
                         "') animates nothing Furrow reads; skipped");
      continue;
    }
    out.push_back(std::move(anim));
  }
  return out;
}

}  // namespace furrow::mesh::detail
