#pragma once
// The heavy objects that flow between the builtin nodes. Each wraps a kernel library's plain
// data type and is immutable once a compute has published it (graph/value.h).
#include <furrow/animation/pose.h>
#include <furrow/animation/wrinkle_displacement.h>
#include <furrow/graph/value.h>
#include <furrow/merge/merge_regions.h>
#include <furrow/merge/merged_mesh.h>
#include <furrow/mesh/skeleton.h>
#include <furrow/mesh/types.h>
#include <furrow/region/line_stations.h>
#include <furrow/region/remesh_region.h>
#include <furrow/region/voronoi_region.h>
#include <furrow/region/wrinkle_lines.h>

#include <memory>
#include <string>
#include <vector>

namespace furrow::nodes {

// A triangle mesh with UVs and optional skin weights ("Mesh").
struct MeshObject final : graph::Object {
  explicit MeshObject(mesh::TriangleMesh m) : mesh(std::move(m)) {}
  mesh::TriangleMesh mesh;
  static constexpr std::string_view kTypeName = "Mesh";
  std::string_view typeName() const override { return kTypeName; }
  std::string summary() const override;
};

// A skin's joints and the scene hierarchy around them ("Skeleton").
struct SkeletonObject final : graph::Object {
  explicit SkeletonObject(mesh::Skeleton s) : skeleton(std::move(s)) {}
  mesh::Skeleton skeleton;
  static constexpr std::string_view kTypeName = "Skeleton";
  std::string_view typeName() const override { return kTypeName; }
  std::string summary() const override;
};

// Validated wrinkle lines with their groups ("LineSet"); per line, the UV chart it lies in and
// the anisotropy of the UV layout under it (1 = conformal) when a base mesh gave sigma.
struct LineSetObject final : graph::Object {
  region::LineSet set;
  std::vector<int> chart;          // per line; -1 without a base mesh
  std::vector<double> anisotropy;  // per line; 1 without a base mesh
  // Per line, its (noded) points lifted onto the base mesh (model units, rest pose); empty
  // without a base mesh. What joint drivers measure the bend at.
  std::vector<std::vector<Eigen::Vector3d>> restPoints;
  // Where each line's depth is sampled (furrow/region/line_stations.h): what a per-station
  // shrink, the solver's station depths and the deformer's binding are indexed by.
  region::LineStations stations;
  static constexpr std::string_view kTypeName = "LineSet";
  std::string_view typeName() const override { return kTypeName; }
  std::string summary() const override;
};

// The deformation region of every line group ("Regions"). Each region refers to the line set it
// was built from, which the object keeps alive; a region is shared (not copied) between
// successive evaluations while its group's lines do not change in what a region reads of
// them (region::sameRegionInputs); every other line field is read from `lines`.
struct RegionsObject final : graph::Object {
  struct Group {
    std::shared_ptr<const region::Region> region;
    std::shared_ptr<const LineSetObject> builtFrom;
    // Set only by the evaluation that renumbered a previous region (region/renumber_lines.h):
    // that region and its line set, so that Remesh and Merge find what they made of it.
    std::shared_ptr<const region::Region> renumberedFrom;
    std::shared_ptr<const LineSetObject> renumberedFromLines;
  };
  std::vector<Group> groups;
  region::RegionOptions options;
  std::shared_ptr<const LineSetObject> lines;  // the current line set
  static constexpr std::string_view kTypeName = "Regions";
  std::string_view typeName() const override { return kTypeName; }
  std::string summary() const override;
};

// The triangle mesh of every group's region ("RegionMeshes"), with per-vertex site and
// distance; meshes[g] belongs to regions->groups[g].
struct RegionMeshesObject final : graph::Object {
  std::vector<std::shared_ptr<const region::RegionMesh>> meshes;
  // Per group: the previous mesh that meshes[g] renumbers (with regions->groups[g].renumberedFrom), else null.
  std::vector<std::shared_ptr<const region::RegionMesh>> renumberedFrom;
  std::shared_ptr<const RegionsObject> regions;
  region::RemeshOptions options;
  static constexpr std::string_view kTypeName = "RegionMeshes";
  std::string_view typeName() const override { return kTypeName; }
  std::string summary() const override;
};

// The base mesh with the region meshes merged in ("MergedMesh"): the mesh, per-vertex wrinkle
// attributes (line, site, rest distance x0, rest normal, clip fade) and where every vertex came
// from. Its topology is fixed from here on: posing never changes it.
struct MergedMeshObject final : graph::Object {
  merge::MergedMesh merged;
  std::shared_ptr<const RegionMeshesObject> regionMeshes;  // keeps the line set alive
  // For the next merge (merge::mergeRegionsReusing): every group's part, matched by the address
  // of its region and region mesh, which `regionMeshes` keeps alive, and of the base mesh, which
  // `base` keeps alive.
  merge::MergeReuse reuse;
  std::shared_ptr<const MeshObject> base;
  static constexpr std::string_view kTypeName = "MergedMesh";
  std::string_view typeName() const override { return kTypeName; }
  std::string summary() const override;
};

// A pose of a skeleton at one frame ("Pose"): per joint, the local rotation / translation that
// replaces the rest value (furrow/animation/pose.h), and the skeleton it belongs to.
struct PoseObjectCache;  // pose.cpp: the parsed pose file, reused while it does not change
struct PoseObject final : graph::Object {
  animation::Pose pose;
  std::shared_ptr<const SkeletonObject> skeleton;
  double frame = 0.0;  // the context frame it was sampled at
  std::shared_ptr<const PoseObjectCache> fileCache;
  static constexpr std::string_view kTypeName = "Pose";
  std::string_view typeName() const override { return kTypeName; }
  std::string summary() const override;
};

// The wrinkle binding of a merged mesh (w = phi(x0/a0) taper and u = w n per vertex, normal deltas),
// fixed at bind time ("WrinkleBinding"); shared between frames while the merged mesh is the same.
struct WrinkleBindingObject final : graph::Object {
  animation::WrinkleBinding binding;
  std::vector<std::string> lineNames;              // per line
  std::shared_ptr<const MergedMeshObject> merged;  // what it was bound from
  double widthBlend = 0.0;                         // wrinkleDeformer.widthBlend it was bound with
  bool posedDistanceBound = false;                 // binding.posed_distance filled (posedDistance mode)
  std::vector<std::string> warnings;               // the binding's (a shared width held at 0.4 A)
  static constexpr std::string_view kTypeName = "WrinkleBinding";
  std::string_view typeName() const override { return kTypeName; }
  std::string summary() const override;
};

// One frame's wrinkle displacement ("WrinkleDeformation"): the binding, each line's depth h(t)
// and where the depth is applied (rest space before skinning, or along the skinned normal).
struct WrinkleDeformationObject final : graph::Object {
  std::shared_ptr<const WrinkleBindingObject> binding;
  Eigen::VectorXd depths;  // one per line, model units
  animation::WrinkleMode mode = animation::WrinkleMode::RestSpace;
  static constexpr std::string_view kTypeName = "WrinkleDeformation";
  std::string_view typeName() const override { return kTypeName; }
  std::string summary() const override;
};

// A posed mesh ("PosedMesh"): new positions and normals over the topology, UVs and skin of a rest
// mesh that it shares (never copies). `rest` keeps that mesh alive; `pose` and `deformation` say
// what made this frame (deformation may be null: bare skinning), so exporters can rebuild it.
struct SkinEvaluatorCache;  // skin.cpp: the prepared per-frame evaluator, reused by the next compute
struct PosedMeshObject final : graph::Object {
  graph::ObjectPtr rest;                         // a MeshObject or MergedMeshObject
  const mesh::TriangleMesh* restMesh = nullptr;  // the mesh inside `rest`
  std::shared_ptr<const PoseObject> pose;
  std::shared_ptr<const WrinkleDeformationObject> deformation;
  mesh::Positions positions;  // N x 3
  mesh::Normals normals;      // N x 3, unit
  // The depth entries applied (the deformation's, capped by the skin node's fold guard); empty
  // without a deformation. What an animated export plays.
  Eigen::VectorXd appliedDepths;
  std::shared_ptr<SkinEvaluatorCache> evaluatorCache;
  static constexpr std::string_view kTypeName = "PosedMesh";
  std::string_view typeName() const override { return kTypeName; }
  std::string summary() const override;
  // The depth entries the frame shows: appliedDepths, or the deformation's where none were
  // recorded (a frame made without the skin node); empty without a deformation.
  const Eigen::VectorXd& shownDepths() const {
    static const Eigen::VectorXd none;
    return appliedDepths.size() ? appliedDepths : deformation ? deformation->depths : none;
  }
};

// The triangle mesh inside any mesh-carrying object (Mesh, MergedMesh, PosedMesh's rest), or null.
const mesh::TriangleMesh* restMeshOf(const graph::Object& object);

}  // namespace furrow::nodes
