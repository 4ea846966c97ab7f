#include "furrow/animation/pose_file.h"

#include "furrow/animation/errors.h"

#include <furrow/mesh/atomic_file.h>
#include <furrow/mesh/types.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

namespace furrow::animation {
namespace {

using nlohmann::json;

/// Rotations this close to unit length are kept bit for bit, so written files read back exactly.
constexpr double kKeepVerbatim = 1e-15;

/// The largest pose file read: 256 MiB (the whole file is parsed in memory).
constexpr std::uintmax_t kMaxPoseFileBytes = std::uintmax_t{256} << 20;

/// A translation may be at most this many times the skeleton's size (see translationLimit).
constexpr double kTranslationPerSkeletonSize = 1e6;

/// The largest translation a pose may give a joint: kTranslationPerSkeletonSize times the
/// skeleton's size (its longest joint rest translation, at least 1 model unit). Far beyond any
/// pose, far below what overflows the products of forward kinematics and skinning.
double translationLimit(const mesh::Skeleton& skeleton) {
  double size = 1.0;
  for (const auto& joint : skeleton.joints) size = std::max(size, joint.rest_local.translation.norm());
  return kTranslationPerSkeletonSize * size;
}

struct Reader {
  std::string file;
  const mesh::Skeleton& skeleton;
  const PoseFileOptions& options;
  double max_translation = translationLimit(skeleton);
  std::vector<Eigen::Matrix4d> rest_global = mesh::jointGlobalRestTransforms(skeleton);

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

  Eigen::Quaterniond rotation(const json& value, const std::string& at) const {
    const Eigen::Vector4d xyzw = vector<4>(value, at + ": rotation");
    const double len = xyzw.norm();
    if (!(std::abs(len - 1.0) <= options.unit_tolerance)) {
      std::ostringstream m;
      m.precision(17);
      m << "rotation is not a unit quaternion (|q| = " << len << ", tolerance " << options.unit_tolerance << ")";
      fail(at, m.str());
    }
    Eigen::Quaterniond q(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
    if (std::abs(len - 1.0) > kKeepVerbatim) q.normalize();
    return q;
  }

  Eigen::Vector3d translation(const json& value, const std::string& at) const {
    const Eigen::Vector3d t = vector<3>(value, at + ": translation");
    if (!(t.stableNorm() <= max_translation)) {  // stableNorm: 1e308 does not overflow to inf
      std::ostringstream m;
      m.precision(6);
      m << "translation of length " << t.stableNorm() << " exceeds the limit " << max_translation << " ("
        << kTranslationPerSkeletonSize << " times the skeleton's size)";
      fail(at, m.str());
    }
    return t;
  }

  /// "rotate": {"axis": [x, y, z], "degrees": d}: a bend from rest, as rotateJoint applies it,
  /// with the axis in the joint's parent frame (local) or in model space at the rest pose (model,
  /// mapped into the parent frame at rest), so the joint follows its parents either way.
  Eigen::Quaterniond rotate(const json& value, int joint, bool model, const std::string& at) const {
    if (!value.is_object()) fail(at + ": rotate", "must be an object {\"axis\": [x, y, z], \"degrees\": d}");
    onlyFields(value, {"axis", "degrees"}, at + ": rotate");
    if (!value.contains("axis") || !value.contains("degrees")) fail(at + ": rotate", "needs \"axis\" and \"degrees\"");
    Eigen::Vector3d axis = vector<3>(value["axis"], at + ": rotate: axis");
    if (!(axis.norm() > 0)) fail(at + ": rotate: axis", "must not be zero");
    const double degrees = number(value["degrees"], at + ": rotate: degrees");
    const mesh::Joint& jt = skeleton.joints[static_cast<size_t>(joint)];
    if (model) {
      const Eigen::Matrix4d base =
          (jt.parent >= 0 ? rest_global[static_cast<size_t>(jt.parent)] : Eigen::Matrix4d::Identity()) * jt.parent_offset;
      axis = base.topLeftCorner<3, 3>().inverse() * axis;  // the parent frame may carry a scale
    }
    const Eigen::AngleAxisd bend(degrees * EIGEN_PI / 180.0, axis.normalized());
    return (Eigen::Quaterniond(bend) * jt.rest_local.rotation).normalized();
  }

  /// One joint's entry; a model-space rotation / translation is queued in `model` (converted
  /// once the key's local entries are known, so the parents' pose is the key's).
  void joint(const std::string& name, const json& entry, const std::string& where, bool file_fields, Pose& pose,
             std::vector<ModelSpaceJointPose>& model) const {
    const std::string at = where + ": joint '" + name + "'";
    const int j = skeleton.findJoint(name);
    if (j < 0) fail(where, "unknown joint '" + name + "' (not in skeleton '" + skeleton.skin_name + "')");
    if (!entry.is_object()) fail(at, "must be an object with \"rotation\" and/or \"translation\"");
    if (file_fields) onlyFields(entry, {"space", "rotation", "rotate", "translation"}, at);
    else onlyFields(entry, {"rotation", "translation"}, at);
    bool in_model = false;
    if (entry.contains("space")) {
      const json& space = entry["space"];
      if (!space.is_string() || (space != "local" && space != "model"))
        fail(at + ": space", "must be \"local\" or \"model\" (got " + space.dump() + ")");
      in_model = space == "model";
    }
    if (entry.contains("rotation") && entry.contains("rotate")) fail(at, "give \"rotation\" or \"rotate\", not both");
    std::optional<Eigen::Quaterniond> q;
    std::optional<Eigen::Vector3d> t;
    if (entry.contains("rotation")) q = rotation(entry["rotation"], at);
    if (entry.contains("translation")) t = translation(entry["translation"], at);
    JointPose& jp = pose.joints[static_cast<size_t>(j)];
    if (entry.contains("rotate")) jp.rotation = rotate(entry["rotate"], j, in_model, at);
    if (!in_model) {
      if (q) jp.rotation = q;
      if (t) jp.translation = t;
    } else if (q || t) {
      model.push_back({j, q, t});
    }
  }

  Pose joints(const json& value, const std::string& where, bool file_fields = true) const {
    if (!value.is_object()) fail(where, "must be an object mapping joint names to {rotation, translation}");
    Pose pose = restPose(skeleton);
    std::vector<ModelSpaceJointPose> model;
    for (auto it = value.begin(); it != value.end(); ++it) joint(it.key(), *it, where, file_fields, pose, model);
    if (!model.empty()) {
      try {
        setModelSpaceJoints(pose, skeleton, model);
      } catch (const InvalidPoseInput& e) { fail(where, e.what()); }
    }
    return pose;
  }
};

// The 1-based line of the first occurrence of `token` in `text` (0 if absent): where a number the
// parser could not hold (1e400) is, since the parser's own message does not say.
size_t lineOf(const std::string& text, const std::string& token) {
  const size_t at = text.find(token);
  return at == std::string::npos
             ? 0
             : 1 + static_cast<size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

json parseFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw PoseFileError(file, "is a directory, not a pose file");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxPoseFileBytes)
    throw PoseFileError(
        file, "is " + std::to_string(size) + " bytes; pose files are limited to " + std::to_string(kMaxPoseFileBytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PoseFileError(file, "cannot open the file (missing or unreadable)");
  std::stringstream text;
  text << in.rdbuf();
  const std::string content = text.str();
  try {
    return json::parse(content);
  } catch (const json::parse_error& e) {
    throw PoseFileError(file, std::string("malformed JSON: ") + e.what());
  } catch (const json::exception& e) {  // a number out of double range: name its line
    const std::string message = e.what();
    const auto open = message.find('\''), close = message.rfind('\'');
    const size_t line =
        open != std::string::npos && close > open ? lineOf(content, message.substr(open + 1, close - open - 1)) : 0;
    throw PoseFileError(file, (line ? "line " + std::to_string(line) + ": " : std::string()) +
                                  "a number is out of range (not finite as a double): " + message);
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
  std::ostringstream out;
  prettyPrint(out, doc, 0);
  out << "\n";
  mesh::writeFileAtomically(path, out.str());  // complete or not at all; PoseFileError naming `path`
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
  if (single == keyed)
    r.fail("", single ? "has both \"joints\" and \"keys\"" : "needs \"joints\" (a pose) or \"keys\" (an animation)");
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
      r.fail(where + ": frame",
             "frames must be strictly increasing (" + key["frame"].dump() + " after " + keys[k - 1]["frame"].dump() + ")");
    if (!key.contains("joints")) r.fail(where, "missing field \"joints\"");
    std::ostringstream at;
    at << where << " (frame " << frame << "): joints";
    animation.keys.push_back(PoseKey{frame, r.joints(key["joints"], at.str())});
  }
  return animation;
}

Pose parsePoseJoints(const json& joints, const mesh::Skeleton& skeleton, const std::string& source,
                     const PoseFileOptions& options) {
  return Reader{source, skeleton, options}.joints(joints, "joints", false);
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
