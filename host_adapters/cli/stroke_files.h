#pragma once
// Stroke files for `furrow lines add`: 3-D polylines in the base mesh's model space, with
// optional per-stroke line parameters.
//
//   OBJ (--from-obj): `v x y z [w]` vertices and `l i j ...` polylines (1-based or negative
//   indices; `i/t` corners keep i). `o` / `g` name the strokes that follow. Every other statement
//   (vt, vn, f, s, usemtl, mtllib, comments) is ignored. The `l` elements of one object that share
//   end vertices are joined into one stroke (Blender exports a polyline as one `l` per edge), in
//   the order of the element that starts it; a stroke is named after its object ("stroke" if
//   none), with "-1", "-2", ... when the object has several.
//   JSON (--from-json): [{"name": "crease", "points": [[x, y, z], ...], "a0"?: A, "h0"?: H,
//   "joint"?: "J", "parentJoint"?: "P"}, ...]; other keys are refused (typos).
//
// Errors: UsageError naming the file and the line (OBJ) or the stroke (index and name) and key
// (JSON): missing or unreadable file, a file over kMaxStrokeFileBytes, a malformed or non-finite
// number, an index of no vertex, an `l` with fewer than 2 vertices, a vertex where strokes
// branch (three or more `l` ends), a closed loop (wrinkle lines are open), no stroke at all.
#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace furrow::cli {

/// Largest stroke file read: 256 MiB (a stroke file is read whole, as a rig file is).
inline constexpr std::uintmax_t kMaxStrokeFileBytes = std::uintmax_t{256} << 20;

struct StrokeRecord {
  std::string name;
  std::vector<Eigen::Vector3d> points;
  std::optional<double> a0, h0;
  std::optional<std::string> joint, parent_joint;
  std::string origin;  ///< where it came from, for messages: "strokes.obj:12" or "strokes.json: stroke 3"
};

std::vector<StrokeRecord> readStrokesObj(const std::string& path);
std::vector<StrokeRecord> readStrokesJson(const std::string& path);

}  // namespace furrow::cli
