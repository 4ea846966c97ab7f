#pragma once
// Welding vertices that coincide in 3-D (seam and hard-edge splits) to canonical ids.

#include "furrow/mesh/types.h"

#include <vector>

namespace furrow::mesh {

struct WeldResult {
  std::vector<int> canonical;  ///< N: the smallest vertex index of each vertex's class
  std::vector<int> class_id;   ///< N: compact class number in [0, class_count), numbered by smallest member
  int class_count = 0;
};

/// Inputs: positions N x 3; tolerance >= 0 in model units.
/// Two vertices are in one class if they are linked by a chain of pairs closer than or equal to
/// `tolerance` (Euclidean; the transitive closure, so a class may span more than tolerance).
/// tolerance = 0 welds exactly equal positions only.
/// Errors: std::invalid_argument for a negative/non-finite tolerance or non-finite positions.
/// Complexity: O(N) expected (hash grid with cell size = tolerance), O(N log N) for tolerance 0.
/// Deterministic: the result does not depend on hash iteration order.
WeldResult weldByPosition(const Positions& positions, double tolerance);

/// Default weld tolerance for a mesh: 1e-6 times its bounding-box diagonal (float-stored glTF
/// positions of one point agree exactly; this only absorbs exporter round-off).
double defaultWeldTolerance(const Positions& positions);

}  // namespace furrow::mesh
