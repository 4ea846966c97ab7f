#include "furrow/animation/pose_file.h"

#include "furrow/animation/errors.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace furrow::animation {
namespace {

using nlohmann::json;

/// Rotations this close to unit length are kept bit for bit, so written files read back exactly.
constexpr double kKeepVerbatim = 1e-15;

struct Reader {
  std::string file;
  const mesh::Skeleton& skeleton;
  const PoseFileOptions& options;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw PoseFileError(file, where.empty() ? what : where + ": " + what);
  }

  void onlyFields(const json& object, std::initializer_list<const char*> allowed, const std::string& where) const {
    for (auto it = object.begin(); it != object.end(); ++it) {
      bool known = false;
      for (const char* a : allowed) known = known || it.key() == a;
      if (!known) fail(where, "unknown field '" + it.key() + "'");
    }
  }

  double number(const json& value, const std::string& where) const {
    if (!value.is_number()) fail(where, "must be a number (got " + value.dump() + ")");
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(where, "must be finite");
    return x;
  }

  template <int N>
  Eigen::Matrix<double, N, 1> vector(const json& value, const std::string& where) const {
    if (!value.is_array() || value.size() != N)
      fail(where, "must be an array of " + std::to_string(N) + " numbers (got " + value.dump() + ")");
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = number(value[static_cast<size_t>(i)], where + "[" + std::to_string(i) + "]");
    return v;
  }

  Pose joints(const json& value, const std::string& where) const {
    if (!value.is_object()) fail(where, "must be an object mapping joint names to {rotation, translation}");
    Pose pose = restPose(skeleton);
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string at = where + ": joint '" + it.key() + "'";
      const int j = skeleton.findJoint(it.key());
      if (j < 0) fail(where, "unknown joint '" + it.key() + "' (not in skeleton '" + skeleton.skin_name + "')");
      if (!it->is_object()) fail(at, "must be an object with \"rotation\" and/or \"translation\"");
      onlyFields(*it, {"rotation", "translation"}, at);
      JointPose& jp = pose.joints[static_cast<size_t>(j)];
      if (it->contains("rotation")) {
        const Eigen::Vector4d xyzw = vector<4>(it->at("rotation"), at + ": rotation");
        const double len = xyzw.norm();
        if (!(std::abs(len - 1.0) <= options.unit_tolerance)) {
          std::ostringstream m;
          m.precision(17);
          m << "rotation is not a unit quaternion (|q| = " << len << ", tolerance " << options.unit_tolerance << ")";
          fail(at, m.str());
        }
        jp.rotation = Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
        if (std::abs(len - 1.0) > kKeepVerbatim) jp.rotation->normalize();
      }
      if (it->contains("translation")) jp.translation = vector<3>(it->at("translation"), at + ": translation");
    }
    return pose;
  }
};

json parseFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PoseFileError(path.string(), "cannot open the file (missing or unreadable)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return json::parse(text.str());
  } catch (const json::exception& e) {  // parse errors, and numbers out of double range
    throw PoseFileError(path.string(), std::string("malformed JSON: ") + e.what());
  }
}

nlohmann::ordered_json jointsToJson(const Pose& pose, const mesh::Skeleton& skeleton) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const JointPose& jp = pose.joints[static_cast<size_t>(j)];
    if (!jp.rotation && !jp.translation) continue;
    nlohmann::ordered_json entry = nlohmann::ordered_json::object();
    if (jp.rotation) entry["rotation"] = {jp.rotation->x(), jp.rotation->y(), jp.rotation->z(), jp.rotation->w()};
    if (jp.translation) entry["translation"] = {jp.translation->x(), jp.translation->y(), jp.translation->z()};
    out[skeleton.joints[static_cast<size_t>(j)].name] = entry;
  }
  return out;
}

/// Like dump(2), but arrays of numbers on one line (a quaternion per line reads better).
void prettyPrint(std::ostream& out, const nlohmann::ordered_json& value, int indent) {
  const std::string pad(static_cast<size_t>(indent), ' '), inner(static_cast<size_t>(indent + 2), ' ');
  if (value.is_object() && !value.empty()) {
    out << "{\n";
    size_t i = 0;
    for (auto it = value.begin(); it != value.end(); ++it, ++i) {
      out << inner << nlohmann::ordered_json(it.key()).dump() << ": ";
      prettyPrint(out, *it, indent + 2);
      out << (i + 1 < value.size() ? ",\n" : "\n");
    }
    out << pad << "}";
  } else if (value.is_array() && !value.empty() && value.front().is_structured()) {
    out << "[\n";
    for (size_t i = 0; i < value.size(); ++i) {
      out << inner;
      prettyPrint(out, value[i], indent + 2);
      out << (i + 1 < value.size() ? ",\n" : "\n");
    }
    out << pad << "]";
  } else {
    out << value.dump();  // scalars and arrays of numbers: shortest round-trip form
  }
}

void writeJson(const std::filesystem::path& path, const nlohmann::ordered_json& doc) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw PoseFileError(path.string(), "cannot open the file for writing");
  prettyPrint(out, doc, 0);
  out << "\n";
  if (!out) throw PoseFileError(path.string(), "write failed");
}

}  // namespace

PoseAnimation readPoseAnimation(const std::filesystem::path& path, const mesh::Skeleton& skeleton,
                                const PoseFileOptions& options) {
  const Reader r{path.string(), skeleton, options};
  const json doc = parseFile(path);
  if (!doc.is_object()) r.fail("", "the document must be a JSON object");
  if (!doc.contains("format")) r.fail("", "missing field \"format\" (expected 1)");
  if (!doc["format"].is_number_integer() || doc["format"].get<long long>() != 1)
    r.fail("format", "unsupported format " + doc["format"].dump() + " (expected 1)");
  const bool single = doc.contains("joints"), keyed = doc.contains("keys");
  if (single == keyed) r.fail("", single ? "has both \"joints\" and \"keys\"" : "needs \"joints\" (a pose) or \"keys\" (an animation)");
  PoseAnimation animation;
  if (single) {
    r.onlyFields(doc, {"format", "joints"}, "");
    animation.keys.push_back(PoseKey{0.0, r.joints(doc["joints"], "joints")});
    return animation;
  }
  r.onlyFields(doc, {"format", "fps", "keys"}, "");
  if (doc.contains("fps")) {
    animation.fps = r.number(doc["fps"], "fps");
    if (!(animation.fps > 0)) r.fail("fps", "must be > 0 (got " + doc["fps"].dump() + ")");
  }
  const json& keys = doc["keys"];
  if (!keys.is_array() || keys.empty()) r.fail("keys", "must be a non-empty array");
  for (size_t k = 0; k < keys.size(); ++k) {
    const std::string where = "keys[" + std::to_string(k) + "]";
    const json& key = keys[k];
    if (!key.is_object()) r.fail(where, "must be an object {\"frame\": ..., \"joints\": {...}}");
    r.onlyFields(key, {"frame", "joints"}, where);
    if (!key.contains("frame")) r.fail(where, "missing field \"frame\"");
    const double frame = r.number(key["frame"], where + ": frame");
    if (k > 0 && !(frame > animation.keys.back().frame))
      r.fail(where + ": frame", "frames must be strictly increasing (" + key["frame"].dump() + " after " +
                                    keys[k - 1]["frame"].dump() + ")");
    if (!key.contains("joints")) r.fail(where, "missing field \"joints\"");
    std::ostringstream at;
    at << where << " (frame " << frame << "): joints";
    animation.keys.push_back(PoseKey{frame, r.joints(key["joints"], at.str())});
  }
  return animation;
}

Pose parsePoseJoints(const json& joints, const mesh::Skeleton& skeleton, const std::string& source,
                     const PoseFileOptions& options) {
  return Reader{source, skeleton, options}.joints(joints, "joints");
}

Pose readPose(const std::filesystem::path& path, const mesh::Skeleton& skeleton, const PoseFileOptions& options) {
  const json doc = parseFile(path);
  if (doc.is_object() && doc.contains("keys"))
    throw PoseFileError(path.string(), "is an animation (\"keys\"); a single pose (\"joints\") is expected here");
  return readPoseAnimation(path, skeleton, options).keys.front().pose;
}

void writePose(const std::filesystem::path& path, const Pose& pose, const mesh::Skeleton& skeleton) {
  validatePose(pose, skeleton);
  nlohmann::ordered_json doc;
  doc["format"] = 1;
  doc["joints"] = jointsToJson(pose, skeleton);
  writeJson(path, doc);
}

void writePoseAnimation(const std::filesystem::path& path, const PoseAnimation& animation, const mesh::Skeleton& skeleton) {
  validatePoseAnimation(animation, skeleton);
  nlohmann::ordered_json doc;
  doc["format"] = 1;
  doc["fps"] = animation.fps;
  doc["keys"] = nlohmann::ordered_json::array();
  for (const PoseKey& key : animation.keys) {
    nlohmann::ordered_json k;
    k["frame"] = key.frame;
    k["joints"] = jointsToJson(key.pose, skeleton);
    doc["keys"].push_back(k);
  }
  writeJson(path, doc);
}

}  // namespace furrow::animation
