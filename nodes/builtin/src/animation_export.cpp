#include "furrow/nodes/animation_export.h"

#include <furrow/animation/wrinkle_morph_targets.h>
#include <furrow/mesh/write_mesh.h>

namespace furrow::nodes {

size_t writeAnimatedGltf(const std::filesystem::path& path, const std::vector<std::shared_ptr<const PosedMeshObject>>& frames,
                         const AnimationExportOptions& options) {
  if (frames.empty()) throw std::invalid_argument("writeAnimatedGltf: no frames");
  const PosedMeshObject& first = *frames.front();
  const auto& skeleton = first.pose->skeleton->skeleton;
  const auto binding = first.deformation ? first.deformation->binding : nullptr;
  for (size_t k = 0; k < frames.size(); ++k) {
    const PosedMeshObject& f = *frames[k];
    const std::string at = "writeAnimatedGltf: frame " + std::to_string(f.pose->frame);
    if (f.restMesh != first.restMesh) throw std::invalid_argument(at + " has another rest mesh than the first frame");
    if (f.pose->skeleton != first.pose->skeleton) throw std::invalid_argument(at + " has another skeleton");
    if ((f.deformation ? f.deformation->binding : nullptr) != binding)
      throw std::invalid_argument(at + " has another wrinkle binding (the lines changed between frames)");
    if (k > 0 && !(f.pose->frame > frames[k - 1]->pose->frame)) throw std::invalid_argument(at + " is out of order");
  }
  if (!first.restMesh->hasSkin()) throw std::invalid_argument("writeAnimatedGltf: the rest mesh has no skin");

  std::vector<double> times;
  for (const auto& f : frames) times.push_back(f->pose->frame / options.fps);
  mesh::Animation animation;
  animation.name = options.animationName;
  const int n_frames = static_cast<int>(frames.size());
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    bool rotated = false, moved = false;
    for (const auto& f : frames) {
      rotated |= f->pose->pose.joints[static_cast<size_t>(j)].rotation.has_value();
      moved |= f->pose->pose.joints[static_cast<size_t>(j)].translation.has_value();
    }
    const mesh::RestTransform& rest = skeleton.joints[static_cast<size_t>(j)].rest_local;
    if (rotated) {
      mesh::JointTrack track{j, mesh::JointTrack::Path::Rotation, times, {}, mesh::Interpolation::Linear};
      track.values.resize(n_frames, 4);
      for (int k = 0; k < n_frames; ++k) {
        const auto& q =
            frames[static_cast<size_t>(k)]->pose->pose.joints[static_cast<size_t>(j)].rotation.value_or(rest.rotation);
        track.values.row(k) << q.x(), q.y(), q.z(), q.w();
      }
      animation.joint_tracks.push_back(std::move(track));
    }
    if (moved) {
      mesh::JointTrack track{j, mesh::JointTrack::Path::Translation, times, {}, mesh::Interpolation::Linear};
      track.values.resize(n_frames, 3);
      for (int k = 0; k < n_frames; ++k)
        track.values.row(k) = frames[static_cast<size_t>(k)]
                                  ->pose->pose.joints[static_cast<size_t>(j)]
                                  .translation.value_or(rest.translation)
                                  .transpose();
      animation.joint_tracks.push_back(std::move(track));
    }
  }
  mesh::GltfExtras extras;
  if (binding && binding->binding.line_count > 0) {
    std::vector<Eigen::VectorXd> depths;
    for (const auto& f : frames) depths.push_back(f->shownDepths());
    const auto channels = animation::wrinkleChannels(binding->binding, depths, binding->lineNames);
    extras.morph_targets = animation::wrinkleMorphTargets(binding->binding, channels);
    animation.morph_weights = animation::wrinkleWeightTrack(binding->binding, channels, times, depths);
  }
  if (!animation.joint_tracks.empty() || animation.morph_weights) extras.animations.push_back(std::move(animation));
  mesh::writeGltf(path, *first.restMesh, &skeleton, extras);
  return extras.morph_targets.size();
}

void writePosedMesh(const std::filesystem::path& path, const PosedMeshObject& frame) {
  mesh::TriangleMesh posed;
  posed.positions = frame.positions;
  posed.normals = frame.normals;
  posed.uvs = frame.restMesh->uvs;
  posed.triangles = frame.restMesh->triangles;
  if (mesh::lowercaseExtension(path) == ".obj") {
    mesh::writeObj(path, posed);
  } else {
    mesh::writeGltf(path, posed, nullptr);
  }
}

}  // namespace furrow::nodes
