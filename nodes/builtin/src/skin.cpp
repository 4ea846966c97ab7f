#include "furrow/nodes/skin.h"

#include "furrow/nodes/objects.h"
#include "registration.h"

#include <furrow/animation/frame_evaluator.h>

#include <mutex>

namespace furrow::nodes {

// The prepared evaluator and what it was built from (identity of the inputs, by object).
struct SkinEvaluatorCache {
  graph::ObjectPtr rest;
  std::shared_ptr<const SkeletonObject> skeleton;
  std::shared_ptr<const WrinkleBindingObject> binding;
  animation::FrameEvaluatorOptions options;
  std::mutex mutex;
  std::unique_ptr<animation::FrameEvaluator> evaluator;

  bool matches(const graph::ObjectPtr& r, const std::shared_ptr<const SkeletonObject>& s,
               const std::shared_ptr<const WrinkleBindingObject>& b, const animation::FrameEvaluatorOptions& o) const {
    return rest == r && skeleton == s && binding == b && options.skinning == o.skinning &&
           options.wrinkle_mode == o.wrinkle_mode && options.wrinkle_normals == o.wrinkle_normals &&
           options.fold_guard == o.fold_guard &&
           options.fold_guard_options.release_area_ratio == o.fold_guard_options.release_area_ratio;
  }
};

void Skin::declare(graph::NodeTypeBuilder& t) {
  t.doc("Skins the rest mesh by the pose, applying the frame's wrinkle displacement in the same pass.");
  t.objectInput(Plugs::restMesh).doc("The rest mesh: a Mesh or MergedMesh with skin weights and normals.");
  t.objectInput(Plugs::skeleton).doc("The skeleton.");
  t.objectInput(Plugs::pose).doc("The pose (pose.pose).");
  t.objectInput(Plugs::deformation).doc("The frame's wrinkle displacement (wrinkleDeformer.deformation); unconnected = none.");
  t.input(Plugs::method, "lbs").choices({"lbs", "dqs"}).doc("lbs: linear blend skinning (glTF's); dqs: dual quaternions.");
  t.input(Plugs::wrinkleNormals, true).doc("Tilt the normals with the wrinkle's slope (shading).");
  t.input(Plugs::foldGuard, true)
      .doc("Lower the depth where the wrinkle would turn over a triangle that bare skinning leaves the right way up.");
  t.input(Plugs::foldRelease, animation::FoldGuardOptions{}.release_area_ratio)
      .minimum(0.0)
      .maximum(1.0)
      .doc(
          "A triangle that bare skinning squeezes below this share of its rest area holds the depth down less and less "
          "as it nears its fold (and may be turned over by the wrinkle just before bare skinning turns it over), so the "
          "depth does not jump in the frame it folds; 0: held down fully until then.");
  t.objectOutput(Plugs::mesh).doc("The posed, wrinkled mesh.");
  t.output(Plugs::foldGuardCapped).doc("Depth stations the fold guard lowered this frame.");
  t.output(Plugs::foldGuardUnresolved)
      .doc("Triangles the fold guard's passes left turned over this frame (0 expected; above 0 it warns).");
  t.affects({Plugs::restMesh, Plugs::skeleton, Plugs::pose, Plugs::deformation, Plugs::method, Plugs::wrinkleNormals,
             Plugs::foldGuard, Plugs::foldRelease},
            {Plugs::mesh, Plugs::foldGuardCapped, Plugs::foldGuardUnresolved});
}

void Skin::compute(graph::ComputeContext& c) const {
  const graph::ObjectPtr rest = c.getOptional(Plugs::restMesh);
  if (!rest) throw std::invalid_argument("input 'restMesh': no mesh connected");
  const mesh::TriangleMesh* restMesh = restMeshOf(*rest);
  if (!restMesh || dynamic_cast<const PosedMeshObject*>(rest.get()))
    throw std::invalid_argument("input 'restMesh': expects a Mesh or MergedMesh object, got " + std::string(rest->typeName()));
  auto skeleton = c.get(Plugs::skeleton);
  auto pose = c.get(Plugs::pose);
  const std::shared_ptr<const WrinkleDeformationObject> deformation = c.getOptional(Plugs::deformation);
  if (deformation && deformation->binding->merged.get() != rest.get())
    throw std::invalid_argument("input 'deformation' was bound to another mesh than input 'restMesh'");
  animation::FrameEvaluatorOptions options;
  options.skinning =
      c.get(Plugs::method) == "dqs" ? animation::SkinningMethod::DualQuaternion : animation::SkinningMethod::LinearBlend;
  options.wrinkle_mode = deformation ? deformation->mode : animation::WrinkleMode::RestSpace;
  options.fold_guard = c.get(Plugs::foldGuard);
  const double release = c.get(Plugs::foldRelease);
  if (!(release >= 0 && release <= 1))
    throw std::invalid_argument("input 'foldRelease' must be in [0, 1] (a share of a triangle's rest area), not " +
                                std::to_string(release));
  options.fold_guard_options.release_area_ratio = release;
  options.wrinkle_normals = c.get(Plugs::wrinkleNormals);
  const auto binding = deformation ? deformation->binding : nullptr;

  std::shared_ptr<SkinEvaluatorCache> cache;
  auto result = std::make_shared<PosedMeshObject>();
  // The untyped previous value: its use count must be the graph's alone (a typed previous()
  // would add an owner).
  if (auto* previous = std::get_if<graph::ObjectPtr>(&c.previous(Plugs::mesh.name)); previous && *previous) {
    const auto& old = static_cast<const PosedMeshObject&>(**previous);
    if (old.evaluatorCache && old.evaluatorCache->matches(rest, skeleton, binding, options)) cache = old.evaluatorCache;
    // The last frame's arrays, if nobody but the graph holds that frame any more: reusing them
    // saves an allocation and the first-touch page faults of 2 x N x 3 doubles per frame. The
    // object is about to be replaced and no reader can see it, so taking its arrays is safe.
    if (previous->use_count() == 1 && old.positions.rows() == restMesh->vertexCount()) {
      auto& reusable = const_cast<PosedMeshObject&>(old);
      result->positions.swap(reusable.positions);
      result->normals.swap(reusable.normals);
    }
  }
  if (!cache) {
    cache = std::make_shared<SkinEvaluatorCache>();
    cache->rest = rest;
    cache->skeleton = skeleton;
    cache->binding = binding;
    cache->options = options;
    try {
      cache->evaluator = std::make_unique<animation::FrameEvaluator>(
          *restMesh, skeleton->skeleton, binding ? binding->binding : animation::WrinkleBinding{}, options);
    } catch (const std::exception& e) { throw std::invalid_argument(std::string("input 'restMesh': ") + e.what()); }
  }
  result->rest = rest;
  result->restMesh = restMesh;
  result->pose = pose;
  result->deformation = deformation;
  {
    std::lock_guard<std::mutex> lock(cache->mutex);
    cache->evaluator->evaluate(pose->pose, deformation ? deformation->depths : Eigen::VectorXd(), result->positions,
                               result->normals);
    if (deformation) result->appliedDepths = cache->evaluator->appliedDepths();
    const animation::FoldGuardResult& guard = cache->evaluator->lastFoldGuard();
    c.set(Plugs::foldGuardCapped, graph::Int(guard.capped_entries));
    c.set(Plugs::foldGuardUnresolved, graph::Int(guard.unresolved_triangles));
    if (guard.unresolved_triangles > 0)
      c.warn("fold guard: " + std::to_string(guard.unresolved_triangles) +
             " triangle(s) still turned over by the wrinkle after " + std::to_string(guard.passes) +
             " passes at this pose (please report the rig and pose)");
  }
  result->evaluatorCache = std::move(cache);
  c.set(Plugs::mesh, std::move(result));
}

FURROW_BUILTIN_NODE(Skin, "skin", 1)

}  // namespace furrow::nodes
