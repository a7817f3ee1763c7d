#pragma once
/// @file yaml_util.h
/// yaml-cpp helpers for the config parsers (internal: yaml-cpp never reaches a public header).
/// Every yaml-cpp exception becomes sotp::InputError naming the key.

#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "checks.h"

namespace sotp::recipes::internal {

inline YAML::Node Load(const std::string& text, const std::string& section) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(section + ": malformed YAML: " + e.what());
  }
  if (node.IsNull()) return YAML::Node(YAML::NodeType::Map);
  if (!node.IsMap()) throw InputError(section + ": must be a mapping of key: value");
  return node;
}

inline double ReadDouble(const YAML::Node& n, const std::string& key) {
  try {
    if (n.IsScalar()) return n.as<double>();
  } catch (const YAML::Exception&) {
  }
  throw InputError(key + " = '" + (n.IsScalar() ? n.Scalar() : YAML::Dump(n)) +
                   "': expected a number");
}

inline bool ReadBool(const YAML::Node& n, const std::string& key) {
  try {
    if (n.IsScalar()) return n.as<bool>();
  } catch (const YAML::Exception&) {
  }
  throw InputError(key + " = '" + YAML::Dump(n) + "': expected true or false");
}

inline std::vector<double> ReadList(const YAML::Node& n, const std::string& key, size_t size) {
  if (!n.IsSequence() || n.size() != size)
    throw InputError(key + " = " + YAML::Dump(n) + ": expected a list of " + std::to_string(size) +
                     " numbers");
  std::vector<double> out;
  for (size_t i = 0; i < size; ++i)
    out.push_back(ReadDouble(n[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

inline Eigen::Vector3d ReadVec3(const YAML::Node& n, const std::string& key) {
  const auto v = ReadList(n, key, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

/// Every key of `node` must be in `allowed`.
inline void CheckKeys(const YAML::Node& node, const std::set<std::string>& allowed,
                      const std::string& prefix, const std::string& context) {
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(prefix + key + ": unknown key" + context + " (allowed: " + list + ")");
    }
  }
}

}  // namespace sotp::recipes::internal
