#pragma once
// A skinned, UV-mapped cylinder "finger" made in code, for tests that must not need the download.

#include "furrow/mesh/skeleton.h"
#include "furrow/mesh/types.h"

namespace furrow::mesh {

struct FingerOptions {
  double radius = 0.008;  ///< model units (metres, like the WebXR hand)
  double length = 0.08;   ///< along +y, from y = 0
  int bones = 3;          ///< joints "finger_0".."finger_{bones-1}", a chain, 1..8
  int around = 16;        ///< vertices around the circumference (>= 3)
  int along = 24;         ///< rings of quads along the length (>= 1)
  bool caps = true;       ///< closed ends (fans around a centre vertex), each its own UV chart
  /// Blend zone at each interior joint: weights go linearly from the parent bone to the child
  /// over this length, centred on the joint (model units, >= 0; 0 = rigid).
  double blend_width = 0.01;
  /// Rest rotation of joint 1 about its y axis (radians), so the skeleton has a non-trivial
  /// rotation; the cylinder is symmetric about y, so the geometry does not change.
  double joint1_twist = 0.5;
};

struct ProceduralFinger {
  TriangleMesh mesh;
  Skeleton skeleton;
};

/// Layout.
/// - Side: a grid (around+1) x (along+1); column 0 and column `around` coincide in 3-D (the UV
///   seam along the cylinder, at angle 0 = +x). UV: u = column/around in [0, 1], v in [0, 0.5]
///   (v = 0.5 at y = 0; glTF's v points down, so the finger tip is at the top of the texture).
/// - Caps (optional): the end rings repeated with axial normals plus a centre vertex, each cap a
///   disc in UV of radius 0.2 centred at (0.25, 0.75) (base, y = 0) and (0.75, 0.75) (tip).
/// Counts: side (around+1)(along+1) vertices, 2*around*along triangles; caps add 2(around+1)
/// vertices and 2*around triangles. Charts: 1 (+2 with caps). Seam positions: along+1 (+2*around-2
/// with caps, the end rings). Welded in 3-D the capped finger is closed (0 boundary edges);
/// without caps it has 2*around boundary edges.
/// Normals: radial on the side, -y / +y on the caps. Counter-clockwise winding seen from outside.
/// Skin: joint b at y = b * length / bones (joint 0 at the base is the root); a vertex at height y
/// belongs to the bone whose span contains it, blended with the neighbour bone inside the blend
/// zone; weights sum to 1 exactly, at most 2 influences.
/// Errors: std::invalid_argument for out-of-range options (names the option and value).
ProceduralFinger makeProceduralFinger(const FingerOptions& options = {});

}  // namespace furrow::mesh
