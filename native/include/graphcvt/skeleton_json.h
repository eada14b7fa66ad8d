// Bone lists in the JSON format of shared/data/README.md (`joints`: name, parent index or null, head, tail or null,
// use_connect, use_deform), and fit results as JSON (fields documented in docs/formats.md).
#pragma once

#include <string>
#include <vector>

#include "graphcvt/fit_bones.h"

namespace graphcvt {

// @throws std::runtime_error naming the file and the problem
std::vector<Bone> read_skeleton_json(const std::string& path);

// Parses the text of a skeleton file; `source` names it in error messages. Every joint needs name, parent, head,
// tail, use_connect and use_deform; "fit" (default true) leaves a bone out of the fit. A null tail gives a
// zero-length bone, which is not fitted and follows its nearest fitted ancestor.
std::vector<Bone> parse_skeleton_json(const std::string& text, const std::string& source);

// The result document written by graphcvt-fit.
// @param[in] indent  spaces per level; negative: everything on one line (the default, compact for big meshes)
std::string bone_fit_result_json(const BoneFitResult& result, int indent = -1);

}  // namespace graphcvt
