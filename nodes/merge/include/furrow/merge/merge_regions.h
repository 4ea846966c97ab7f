#pragma once
// Merge (paper section 3.3, Fig. 5): put the region meshes of the wrinkle groups into the base mesh.
// Method: docs/method.md#merge-uv-charts-and-seams
//
// Per group, in the base mesh's UV space:
//  1. Chart: every point of every line of the group must lie in one UV chart of the base mesh
//     (mesh::computeUvCharts); a point outside every chart, or a group spanning two charts, is a
//     MergeError naming the line and point.
//  2. Clip: region triangles that leave the chart or come closer than `clip_margin` to the chart
//     boundary are dropped, so the chart boundary (the UV seam) is never touched: its base
//     vertices keep their index and data and its edges stay edges, so the seam stays closed in
//     3-D. Vertices of the clip get clip_fade = 0; the fade rises to 1 over clip_fade_length.
//  3. Cut: the base triangles of the chart that overlap the kept region, or come closer than
//     `cut_margin` to it, are removed.
//  4. Band: the area between the cut boundary (the boundary of the removed triangles) and the
//     region boundary is triangulated in UV by a constrained Delaunay triangulation (CGAL) whose
//     only constraints are those boundary loops; a face belongs to the band when its centroid lies
//     in the cut area and outside the region. The band adds no vertices, and lies where the
//     profile is flat (f(reach) = f'(reach) = 0), so it is never displaced.
//  5. Join: the region mesh's triangles are added; its boundary vertices are the band's.
//  6. Lift: each new vertex is placed on the ORIGINAL base triangle that contains its UV (PN
//     triangles from the corner normals, faded to the flat facet over the outer part of the
//     reach so the region meets the band and base with continuous position and normal; or flat
//     barycentric); normal and skin interpolated from the corners (surface_lift.h, LiftFade);
//     with ProfileDistance::Skin it is first moved along its UV offset from its foot onto its
//     level on the skin (within 2 a0, fading to no move at the reach and clip edges), and its
//     profile distance x0 is measured on the rest surface (skin_distance.h); or x0 = UV * sigma.
//
// Everything is deterministic: the same input gives a bit-identical MergedMesh.
#include "furrow/merge/merged_mesh.h"

#include "furrow/mesh/types.h"
#include "furrow/mesh/uv_charts.h"
#include "furrow/region/remesh_region.h"
#include "furrow/region/voronoi_region.h"

#include <memory>
#include <stdexcept>
#include <vector>

namespace furrow::merge {

// Bad input: the message names the group, line (name and index) and point, or the mesh field.
struct MergeError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

enum class LiftMode {
  PnTriangles,  // cubic PN patch of the base triangle (Vlachos et al. 2001), faded to the facet at the boundary
  Flat,         // barycentric on the flat base triangle
};

// What the profile's distance x0 (WrinkleAttributes::distance) measures.
enum class ProfileDistance {
  Skin,  // on the rest surface (skin_distance.h): the crease is a0 wide however the UV map stretches
  Uv,    // UV distance times the line's sigma (the region mesh's distance_model)
};

struct MergeOptions {
  LiftMode lift = LiftMode::PnTriangles;
  ProfileDistance profile_distance = ProfileDistance::Skin;
  // Base triangles closer than cut_margin * h_g to a group's kept region are removed too (h_g:
  // median UV length of the group's region-boundary edges). Keeps band triangles from being
  // slivers between the cut boundary and the region boundary. Default 0.5; > 0.
  double cut_margin = 0.5;
  // Region triangles closer than clip_margin * h_g to their chart's boundary are dropped (the
  // clip). Default 0.5; > 0 (the chart boundary must never be touched).
  double clip_margin = 0.5;
  // Length (model units) over which clip_fade rises from 0 at the clip to 1 (smoothstep of the
  // UV distance to the clip edges, converted with the line's sigma). 0 = the line's reach A.
  double clip_fade_length = 0.0;
  mesh::UvChartOptions charts;  // how charts are found (weld and UV tolerance)
  // The line set the output's line ids refer to; null = the groups' common one. Given, a group
  // whose region was built from another LineSet (an unchanged group kept by an incremental
  // rebuild) is accepted if its lines are the same in both sets (region::sameRegionInputs: the
  // fields a region reads), else MergeError.
  const region::LineSet* line_set = nullptr;
};

// One group to merge. Both pointers must be non-null and outlive the call; every group's
// region->line_set must be the same LineSet (the line ids of the attributes index it), unless
// MergeOptions::line_set names the current one.
struct MergeGroup {
  const region::Region* region = nullptr;    // the group's lines (via line_set) and boundary
  const region::RegionMesh* mesh = nullptr;  // its mesh, in the base mesh's UV space
  // When region and mesh are renumbered copies (region/renumber_lines.h) of a region and mesh a
  // previous merge was given, those two: mergeRegionsReusing then reuses that merge's part under
  // the new line ids. Null otherwise; mergeRegions ignores them.
  const region::Region* renumbered_from_region = nullptr;
  const region::RegionMesh* renumbered_from_mesh = nullptr;
};

// Inputs: base mesh (positions, unit normals and UVs N rows; triangles F x 3; skin optional),
// groups (their regions must not overlap: region::validateLines groups lines whose regions could).
// Output: see merged_mesh.h.
// Errors (MergeError): base mesh without UVs or normals, mis-shaped or non-finite arrays, a null
// or inconsistent group, a line point outside every chart, a group spanning two charts, bad
// options (a region clipped away entirely is not an error: MergeStats::group_clipped_away), a
// band under which the base's UV map folds over itself (naming the triangles).
// std::runtime_error if the band triangulation fails otherwise (a constraint split by another:
// please report the input).
// Complexity: O((N + F) log F) for charts and locator, plus O(m log m) for m region vertices
// (location, CDT) and O(b * c) for b region-boundary edges near c chart-boundary / cut edges.
MergedMesh mergeRegions(const mesh::TriangleMesh& base, const std::vector<MergeGroup>& groups, const MergeOptions& options = {});

// ---- Incremental merging -------------------------------------------------------------------
// Steps 1, 2, 3 and 6 of a group (its chart, clip, the base triangles it cuts, its lifted
// vertices and their attributes) read only the base mesh, that group's region and region mesh,
// the line fields a region reads (region::sameRegionInputs) and the options; the rest (numbering,
// joining, the band per chart) is cheap. A merge can therefore keep each group's part for the
// next one, which recomputes only the groups whose region or mesh changed: after a one-line edit,
// one group's lift instead of all of them. The output is bit-identical to mergeRegions without
// reuse (tests/merge/merge_reuse_test.cpp): the parts hold exactly what a full merge computes.
struct MergeBaseIndex;  // the base mesh's UV charts, locator and chart-boundary grids (private)
struct MergeGroupPart;  // one group's chart, clip, cut and lifted vertices (private)

// What one merge leaves for the next. Immutable parts, shared (copying a MergeReuse is cheap).
struct MergeReuse {
  const mesh::TriangleMesh* base = nullptr;  // the base it was computed on (matched by address)
  MergeOptions options;                      // line_set unused
  std::shared_ptr<const MergeBaseIndex> base_index;
  std::vector<std::shared_ptr<const MergeGroupPart>> parts;  // per group of that merge
};

struct IncrementalMerge {
  MergedMesh merged;
  MergeReuse reuse;                // for the next call
  std::vector<int> merged_groups;  // groups computed anew (ascending); the others were reused
};

// mergeRegions, reusing `previous` (may be null) where it applies: the base index if `base` is
// the same object with the same chart options; a group's part if, besides, its region and region
// mesh (or the ones they were renumbered from, MergeGroup::renumbered_from_*, the part then
// copied with the new line ids) are the objects a part of `previous` was computed from (matched by address, so the caller
// must keep everything `previous` was computed from alive and unchanged: the Merge node keeps it
// in its previous MergedMesh object) and the lift, margins and clip fade are the same. Errors
// and complexity as mergeRegions, the per-group terms only for the groups computed anew.
IncrementalMerge mergeRegionsReusing(const mesh::TriangleMesh& base, const std::vector<MergeGroup>& groups,
                                     const MergeOptions& options, const MergeReuse* previous);

}  // namespace furrow::merge
