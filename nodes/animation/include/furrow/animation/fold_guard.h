#pragma once
// The fold guard: a wrinkle never turns over a triangle that bare skinning leaves the right way up
// (and unsqueezed: see release_area_ratio).
// Method: docs/method.md#fold-guard
//
// Per frame, with B_v the bare skinned position of vertex v, D_v its skinned displacement per
// unit depth (restSpace: the blended matrix times u = phi taper n; skinnedNormal: phi taper times
// the skinned normal) and h_v its depth (vertexDepth of the depth entries), the wrinkled triangle
// (i, j, k) has edges e(lambda) = (B_j - B_i) + lambda (h_j D_j - h_i D_i) (and likewise for k)
// when its depths are scaled by lambda. Its orientation against the bare face n = (B_j - B_i) x
// (B_k - B_i) is the quadratic g(lambda) = (e1 x e2) . n, with g(0) = |n|^2 > 0. A triangle is
// turned over when g(1) < min_area_ratio |n|^2, or when its wrinkled face turns against N, the
// sum of its corners' skinned normals (the reference a fold is counted against; a face that bare
// skinning leaves leaning can pass it while within 90 degrees of its bare face):
// g_N(lambda) = (e1 x e2) . N below min_area_ratio of g_N(0). The guard finds the largest lambda_t
// in [0, 1] with both above their floors on [0, lambda_t] and scales the depth of every depth
// entry the triangle's corners interpolate by at most lambda_t (an entry takes the smallest over
// its triangles); a few passes settle entries shared by triangles with different limits. A
// triangle's limit holds when its corners' depths scale alike, which the entries' minimum breaks,
// so a few triangles can stay a hair below the floor pass after pass (a shared-end branch on a
// posed palm cycled past 64 passes). So from pass `uniform_after` on, the entries of the triangles
// still turned over are scaled alike, group by group (entries linked through such triangles take
// the smallest limit among them): each of those triangles is then within its own limit.
// Triangles that bare skinning itself turns over (their bare face against N) or that have no
// area are left alone: the wrinkle cannot unfold them.
// So that the depth does not jump in the frame where bare skinning folds a triangle (its limit
// went from near 0 to none: the sample fist's finger creases popped from 0.04 to 0.57 mm in one
// frame), a triangle bare skinning has squeezed below release_area_ratio of its rest area (its
// bare face's component along those normals, against its rest face) has its say faded out as it
// nears the fold: its limit is 1 - (1 - lambda_t) smoothstep(squeezed area / release ratio), taken
// on the first pass only (later passes would compound it). Such a triangle may then be turned
// over by the wrinkle, just before bare skinning turns it over itself.
// The depth is so limited per depth station, so a glTF export of the capped depths plays the
// guarded mesh exactly; the limit is continuous in the pose (roots of a quadratic).
//
// Inputs: the binding, the rest positions and the mesh's triangles (construction); per frame, for
// vertices() in order, B, D and the skinned normals (3 doubles each), and the entries' depths.
// Errors: InvalidPoseInput for rest positions of another vertex count or a release_area_ratio
// outside [0, 1], or negative passes / uniform_after.
// Outputs: the depths, capped in place; the number of entries capped and of triangles still
// turned over after the passes (0 in every test so far; squeezed triangles, limited on the first
// pass only, are not counted).
// Complexity: O(triangles touching wrinkle vertices) for the first pass, then O(triangles of the
// entries the last pass changed) per pass. Deterministic.
// Threading: const after construction; cap() may run on several threads with their own workspaces.
#include "furrow/animation/wrinkle_displacement.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace furrow::animation {

struct FoldGuardOptions {
  double min_area_ratio = 1e-3;  ///< a guarded triangle keeps at least this share of its bare face
  /// Below this share of its rest area (squeezed by bare skinning towards a fold) a triangle's
  /// limit fades out, to none at the fold. 0: full limit until the fold (the depth then jumps
  /// there).
  double release_area_ratio = 0.25;
  int passes = 16;  ///< at most this many capping passes (each followed by a check)
  /// From this pass on, entries linked through triangles still turned over are scaled alike.
  int uniform_after = 8;
};

struct FoldGuardResult {
  int capped_entries = 0;        ///< depth entries whose depth was lowered
  int unresolved_triangles = 0;  ///< triangles still turned over after the last pass
  int passes = 0;                ///< capping passes run (0: nothing was turned over)
};

/// What cap() works in: sized on first use, kept between frames so a frame allocates nothing.
struct FoldGuardWorkspace {
  std::vector<double> frame;  // per guard vertex: B_v, h_v D_v, the skinned normal
  std::vector<double> limit;  // per depth entry
  std::vector<char> capped, changed;
  std::vector<int> stamp, check, turned;
};

class FoldGuard {
 public:
  /// rest_positions: the rest mesh's, one row per vertex of the binding.
  FoldGuard(const WrinkleBinding& binding, const mesh::Positions& rest_positions, const mesh::Triangles& triangles,
            const FoldGuardOptions& options = {});

  /// The vertices whose bare positions, unit displacements and skinned normals cap() reads, ascending.
  const std::vector<int>& vertices() const { return vertices_; }

  /// bare, unit, normals: 3 doubles per entry of vertices(). depths: the frame's depth entries.
  /// `work` is the caller's (one per thread).
  FoldGuardResult cap(const double* bare, const double* unit, const double* normals, Eigen::VectorXd& depths,
                      FoldGuardWorkspace& work) const;
  FoldGuardResult cap(const double* bare, const double* unit, const double* normals, Eigen::VectorXd& depths) const {
    FoldGuardWorkspace work;
    return cap(bare, unit, normals, depths, work);
  }

 private:
  struct VertexDepth {
    int first = -1, second = -1;  // depth entries (-1: not a wrinkle vertex)
    double fraction = 0.0;
  };
  static constexpr int kFrameStride = 9;  // doubles per guard vertex in the workspace's frame
  // lambda_t of triangle `triangle` (its corners index vertices(); 1 = nothing to cap) from the
  // guard vertices' bare positions, displacements h_v D_v and skinned normals, kFrameStride
  // doubles per vertex. A triangle squeezed below the release ratio is limited on the first pass
  // only.
  double limitOf(int triangle, const double* frame, bool first_pass) const;
  // Calls f(entry) for each depth entry the triangle's corners interpolate (repeats possible).
  template <class F>
  void forEachEntry(int triangle, F&& f) const {
    for (int slot : triangles_[static_cast<size_t>(triangle)]) {
      const VertexDepth& k = vertex_depth_[static_cast<size_t>(slot)];
      if (k.first < 0) continue;
      f(k.first), f(k.second);
    }
  }
  // Entries linked through the `turned` triangles all take the smallest limit among them.
  void scaleLinkedEntriesAlike(const std::vector<int>& turned, std::vector<double>& limit) const;

  std::vector<int> vertices_;
  std::vector<VertexDepth> vertex_depth_;          // per guard vertex
  std::vector<std::array<int, 3>> triangles_;      // corners as indices into vertices()
  std::vector<double> rest_area_;                  // per triangle, |rest face| (twice its area)
  std::vector<std::vector<int>> entry_triangles_;  // per depth entry, the triangles that interpolate it
  FoldGuardOptions options_;
};

}  // namespace furrow::animation
