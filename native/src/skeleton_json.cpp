// Bone lists from the JSON of shared/data/README.md, and bone fit results to JSON.
#include "graphcvt/skeleton_json.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace graphcvt {
namespace {

using nlohmann::json;

// Where a problem is, for messages: "joint 3 ('Hand.L')", or "joint 3" before the name is known.
std::string joint_label(std::size_t index, const std::string& name = "") {
  std::string label = "joint " + std::to_string(index);
  if (!name.empty()) label += " ('" + name + "')";
  return label;
}

const json& required_field(const json& joint, const char* key, const std::string& where) {
  const auto it = joint.find(key);
  if (it == joint.end()) throw std::runtime_error(where + ": missing field '" + key + "'");
  return *it;
}

bool read_bool(const json& joint, const char* key, const std::string& where) {
  const json& value = required_field(joint, key, where);
  if (!value.is_boolean()) throw std::runtime_error(where + ": '" + key + "' must be true or false");
  return value.get<bool>();
}

Vec3 read_point(const json& value, const char* key, const std::string& where) {
  if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() || !value[2].is_number())
    throw std::runtime_error(where + ": '" + key + "' must be a list of 3 numbers");
  return Vec3(value[0].get<double>(), value[1].get<double>(), value[2].get<double>());
}

// Index of the parent joint, -1 for a root.
long long read_parent_index(const json& joint, std::size_t joint_count, const std::string& where) {
  const json& value = required_field(joint, "parent", where);
  if (value.is_null()) return -1;
  if (!value.is_number_integer()) throw std::runtime_error(where + ": 'parent' must be a joint index or null");
  // nlohmann keeps non-negative integers as unsigned: a negative index is out of range like a too large one.
  if (!value.is_number_unsigned() || value.get<unsigned long long>() >= joint_count)
    throw std::runtime_error(where + ": parent index " + value.dump() + " out of range [0, " +
                             std::to_string(joint_count) + ")");
  return value.get<long long>();
}

struct FileJoint {
  Bone bone;              // with its parent's name still empty
  long long parent = -1;  // index of the parent joint, -1 for a root
};

FileJoint read_joint(const json& joint, std::size_t index, std::size_t joint_count) {
  if (!joint.is_object()) throw std::runtime_error(joint_label(index) + ": not a JSON object");
  const json& name = required_field(joint, "name", joint_label(index));
  if (!name.is_string() || name.get<std::string>().empty())
    throw std::runtime_error(joint_label(index) + ": 'name' must be a non-empty string");
  Bone bone;
  bone.name = name.get<std::string>();
  const std::string where = joint_label(index, bone.name);
  const long long parent = read_parent_index(joint, joint_count, where);
  bone.head = read_point(required_field(joint, "head", where), "head", where);
  const json& tail = required_field(joint, "tail", where);
  // A null tail never occurs in the shipped data (0 of 2684 joints); it would mark a joint known only as a
  // point. Rather than invent a direction, it becomes a zero-length bone: too short to fit, it follows its
  // nearest fitted ancestor rigidly (graph_to_bones), so nothing about it is made up. Blender cannot hold a
  // zero-length bone: whoever writes such a result into Blender must give it a length.
  bone.tail = tail.is_null() ? bone.head : read_point(tail, "tail", where);
  bone.connected = read_bool(joint, "use_connect", where);
  bone.deform = read_bool(joint, "use_deform", where);
  bone.fit = joint.contains("fit") ? read_bool(joint, "fit", where) : true;
  bone.fixed = joint.contains("fixed") ? read_bool(joint, "fixed", where) : false;
  return {bone, parent};
}

std::vector<Bone> read_joints(const json& document) {
  if (!document.is_object()) throw std::runtime_error("the document is not a JSON object");
  const auto joints = document.find("joints");
  if (joints == document.end()) throw std::runtime_error("missing the 'joints' list");
  if (!joints->is_array()) throw std::runtime_error("'joints' must be a list");
  std::vector<FileJoint> file_joints;
  for (std::size_t i = 0; i < joints->size(); ++i) file_joints.push_back(read_joint((*joints)[i], i, joints->size()));
  // Bones name their parent; the file gives its index, valid only once every joint is read.
  std::vector<Bone> bones;
  for (const FileJoint& joint : file_joints) {
    bones.push_back(joint.bone);
    if (joint.parent >= 0) bones.back().parent = file_joints[joint.parent].bone.name;
  }
  return bones;
}

using ordered_json = nlohmann::ordered_json;

template <typename Matrix>
ordered_json rows_of(const Matrix& M) {
  ordered_json rows = ordered_json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    ordered_json row = ordered_json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

ordered_json point_json(const Vec3& p) { return ordered_json::array({p.x(), p.y(), p.z()}); }

}  // namespace

std::vector<Bone> parse_skeleton_json(const std::string& text, const std::string& source) {
  const std::string prefix = "skeleton '" + source + "': ";
  json document;
  try {
    document = json::parse(text);
  } catch (const json::exception& e) {  // a syntax error, or a number out of range (1e400)
    throw std::runtime_error(prefix + "malformed JSON (" + e.what() + ")");
  }
  try {
    std::vector<Bone> bones = read_joints(document);
    validate_bones(bones);  // names unique, no cycle: what the file format cannot rule out
    return bones;
  } catch (const std::exception& e) {
    throw std::runtime_error(prefix + e.what());
  }
}

std::vector<Bone> read_skeleton_json(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw std::runtime_error("skeleton '" + path + "': file does not exist");
  // An ifstream opens a directory and then throws from inside the read, naming neither the file nor the problem.
  if (std::filesystem::is_directory(path, error))
    throw std::runtime_error("skeleton '" + path + "': is a directory, not a file");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("skeleton '" + path + "': file cannot be read");
  std::string text;
  try {  // libstdc++'s filebuf throws on a failed read (a directory made it "basic_filebuf::underflow error ...")
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::exception& e) {
    throw std::runtime_error("skeleton '" + path + "': file cannot be read (" + e.what() + ")");
  }
  if (in.bad()) throw std::runtime_error("skeleton '" + path + "': file cannot be read");
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw std::runtime_error("skeleton '" + path + "': file is empty");
  return parse_skeleton_json(text, path);
}

std::string bone_fit_result_json(const BoneFitResult& result, int indent) {
  // Keys in the order they are written, so the document reads in input order.
  ordered_json document;
  ordered_json bones = ordered_json::object();
  for (std::size_t b = 0; b < result.names.size(); ++b) {
    const bool fitted = b < result.graph.bone_head_joint.size() && result.graph.bone_head_joint[b] >= 0;
    bones[result.names[b]] = {{"head", point_json(result.head_tail[b].first)},
                              {"tail", point_json(result.head_tail[b].second)},
                              {"fitted", fitted}};
  }
  const FitResult& fit = result.fit;
  document["bones"] = std::move(bones);
  document["bone_names"] = result.group_names;
  document["vertex_labels"] = result.vertex_labels;
  ordered_json weights = ordered_json::array();
  for (Eigen::Index i = 0; i < result.vertex_weights.segment.rows(); ++i) {
    ordered_json pairs = ordered_json::array();
    for (int k = 0; k < weights_per_vertex && result.vertex_weights.segment(i, k) >= 0; ++k)
      pairs.push_back({result.vertex_weights.segment(i, k), result.vertex_weights.weight(i, k)});
    weights.push_back(std::move(pairs));
  }
  document["vertex_weights"] = std::move(weights);
  document["joints"] = rows_of(fit.joints);
  document["segments"] = rows_of(result.graph.segments);
  document["samples"] = rows_of(fit.samples);
  document["sample_edge"] = fit.sample_edge;
  document["iterations"] = fit.iterations;
  document["evaluations"] = fit.evaluations;
  document["rounds"] = fit.rounds;
  document["energy_history"] = fit.energy_history;
  document["gradient_norm_history"] = fit.gradient_norm_history;
  document["volume"] = fit.volume;
  document["flipped"] = fit.flipped;
  document["mirror_axis"] = fit.mirror_axis;
  document["cancelled"] = fit.cancelled;
  document["warnings"] = fit.warnings;
  document["seconds"] = fit.seconds;
  // Bone names come from the user's file: replace invalid UTF-8 rather than fail after a long fit.
  return document.dump(indent, ' ', false, ordered_json::error_handler_t::replace);
}

}  // namespace graphcvt
