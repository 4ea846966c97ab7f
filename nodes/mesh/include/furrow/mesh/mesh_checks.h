#pragma once
// Consistency checks for a TriangleMesh (and its skin against a Skeleton).

#include "furrow/mesh/skeleton.h"
#include "furrow/mesh/types.h"

#include <string>

namespace furrow::mesh {

struct MeshCheckOptions {
  /// A vertex's skin weights must sum to 1 within this (glTF asks for "as close to 1 as
  /// reasonably possible"; exporters write float weights, so 1e-3 leaves room for 8-bit
  /// normalised weights, whose sums are off by up to 4/255/2 ~ 0.008 before renormalisation).
  double weight_sum_tolerance = 1e-3;
  /// Normals must have unit length within this.
  double normal_length_tolerance = 1e-3;
  bool require_uvs = true;
  bool require_normals = true;
};

/// Whether skin weights stored as float32 sum to 1 the way the Khronos glTF validator checks it:
/// the float32 sum of the non-zero weights, in slot order, within 2e-7 per non-zero weight
/// (ACCESSOR_WEIGHTS_NON_NORMALIZED otherwise). The readers call rows failing this "off" (more
/// than float storage explains) and renormalise them; writeGltf renormalises them before writing.
/// O(count).
bool floatWeightSumIsOne(const double* weights, int count);

/// Checks: array shapes agree (normals and uvs N rows, or empty if not required; joints and
/// weights both empty or both N x 4), at least one triangle, indices in [0, N), every value
/// finite, normals of unit length, weights >= 0 summing to 1, joint indices in
/// [0, skeleton->jointCount()) (only the lower bound if skeleton is null).
/// Errors: std::invalid_argument; the message starts with "`context`: " (unless context is empty)
/// and names the first bad vertex / triangle and its values. Complexity O(N + F).
void validateMesh(const TriangleMesh& mesh, const Skeleton* skeleton, const std::string& context,
                  const MeshCheckOptions& options = {});

}  // namespace furrow::mesh
