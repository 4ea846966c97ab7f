#pragma once
// The heavy objects that flow between the builtin nodes. Each wraps a kernel library's plain
// data type and is immutable once a compute has published it (graph/value.h).
#include <furrow/graph/value.h>
#include <furrow/merge/merged_mesh.h>
#include <furrow/mesh/skeleton.h>
#include <furrow/mesh/types.h>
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
  std::vector<int> chart;           // per line; -1 without a base mesh
  std::vector<double> anisotropy;   // per line; 1 without a base mesh
  static constexpr std::string_view kTypeName = "LineSet";
  std::string_view typeName() const override { return kTypeName; }
  std::string summary() const override;
};

// The deformation region of every line group ("Regions"). Each region refers to the line set it
// was built from, which the object keeps alive; a region is shared (not copied) between
// successive evaluations while its group's lines do not change.
struct RegionsObject final : graph::Object {
  struct Group {
    std::shared_ptr<const region::Region> region;
    std::shared_ptr<const LineSetObject> builtFrom;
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
  static constexpr std::string_view kTypeName = "MergedMesh";
  std::string_view typeName() const override { return kTypeName; }
  std::string summary() const override;
};

}  // namespace furrow::nodes
