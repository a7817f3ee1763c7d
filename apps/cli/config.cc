#include "cli/config.h"

#include <algorithm>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "sotp/core/errors.h"
#include "sotp/core/files.h"

namespace sotp::cli {

struct Config::Impl {
  YAML::Node root;
};

namespace {

std::vector<std::string> SplitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  return parts;
}

// Read-only walk over const nodes (no insertion); undefined when absent. yaml-cpp's Node
// assignment rebinds shared data, so the walk only ever copy-constructs.
YAML::Node FindFrom(const YAML::Node& node, const std::vector<std::string>& parts, size_t i) {
  if (i == parts.size()) return node;
  if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node child = node[parts[i]];
  if (!child.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
  return FindFrom(child, parts, i + 1);
}

YAML::Node Find(const YAML::Node& root, const std::string& key) {
  return FindFrom(root, SplitKey(key), 0);
}

std::string Show(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

}  // namespace

std::optional<double> ParseWholeNumber(const std::string& text) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used == 0 || text.find_first_not_of(" \t", used) != std::string::npos) return std::nullopt;
  return v;
}

namespace {

double ParseNumber(const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) throw InputError(key + ": expected a number, got " + Show(n));
  const std::string& s = n.Scalar();
  if (s == "inf" || s == ".inf" || s == "none" || s == "+inf") {
    return std::numeric_limits<double>::infinity();
  }
  if (s == "-inf" || s == "-.inf") return -std::numeric_limits<double>::infinity();
  const std::optional<double> v = ParseWholeNumber(s);
  if (!v || std::isnan(*v)) throw InputError(key + ": expected a number, got '" + s + "'");
  return *v;
}

// More keys than any config of docs/plan.md or docs/framework.md has by far: a bound on YAML
// alias expansion (aliases share nodes, so `b: {x: *a, y: *a}` chains double the keys per level).
constexpr size_t kMaxConfigKeys = 100000;

// Collects the dotted keys of every map below `n`. A map that contains itself (a YAML alias to
// an enclosing anchor, `pp: &p {foo: *p}`) and a key given twice in one map are input errors:
// the first would recurse forever, the second would silently keep one of the values.
void Walk(const YAML::Node& n, const std::string& prefix, std::vector<std::string>* keys,
          std::vector<YAML::Node>* enclosing) {
  if (!n.IsMap()) return;
  for (const YAML::Node& e : *enclosing) {
    if (e.is(n)) {
      throw InputError("config: key '" + prefix +
                       "' refers to a map that encloses it (a YAML alias to its own anchor); "
                       "aliases may not refer to themselves");
    }
  }
  enclosing->push_back(n);
  std::vector<std::string> seen;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) {  // `{[1, 2]: x}` or `? {a: 1}`: YAML allows it, a config not
      throw InputError("config: a key must be a plain name, got " + Show(kv.first) +
                       (prefix.empty() ? "" : " in '" + prefix + "'"));
    }
    const std::string name = kv.first.Scalar();
    const std::string k = prefix.empty() ? name : prefix + "." + name;
    // Keys are looked up by their dotted path: a flat "solver.name" would pass the key check
    // as solver.name and then be found by no getter (they split at the dots).
    if (name.empty() || name.find('.') != std::string::npos) {
      throw InputError("config: key '" + k + "' " +
                       (name.empty()
                            ? std::string("is empty")
                            : "contains a '.'; write it nested (" + name.substr(0, name.find('.')) +
                                  ": {" + name.substr(name.find('.') + 1) +
                                  ": ...}) or pass it as an override (--set " + name + "=...)"));
    }
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
      throw InputError("config: duplicate key '" + k + "' (each key may appear once)");
    }
    seen.push_back(name);
    keys->push_back(k);
    if (keys->size() > kMaxConfigKeys) {
      throw InputError("config: more than " + std::to_string(kMaxConfigKeys) +
                       " keys after alias expansion (at '" + k +
                       "'); aliases may not multiply "
                       "the config");
    }
    Walk(kv.second, k, keys, enclosing);
  }
  enclosing->pop_back();
}

void ApplySet(YAML::Node& root, const std::string& set) {
  const auto eq = set.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set: expected key=value, got '" + set + "'");
  }
  const std::string key = set.substr(0, eq), text = set.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError("--set " + key + ": cannot parse value '" + text + "': " + e.msg);
  }
  // An empty value is the empty string; `null` and `~` are YAML's null (e.g. --set tp.limits=null
  // drops the section, as `limits: null` in the file does).
  const bool null_word = text == "null" || text == "~" || text == "Null" || text == "NULL";
  if (!value.IsDefined() || (value.IsNull() && !null_word)) value = YAML::Node(text);
  const auto parts = SplitKey(key);
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    const YAML::Node existing = chain.back()[parts[i]];
    if (existing.IsDefined() && !existing.IsNull() && !existing.IsMap()) {
      throw InputError("--set " + key + ": '" + parts[i] + "' is not a section");
    }
    if (!existing.IsDefined() || existing.IsNull()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
    }
    const YAML::Node next = chain.back()[parts[i]];
    chain.push_back(next);
  }
  chain.back()[parts.back()] = value;
}

}  // namespace

Config::Config() : impl_(std::make_unique<Impl>()) {}
Config::~Config() = default;
Config::Config(Config&&) noexcept = default;
Config& Config::operator=(Config&&) noexcept = default;

Config Config::Parse(const std::string& text, const std::vector<std::string>& sets) {
  Config c;
  try {
    c.impl_->root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError("config: malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " +
                     e.msg);
  }
  if (c.impl_->root.IsNull() || !c.impl_->root.IsDefined()) {
    c.impl_->root = YAML::Node(YAML::NodeType::Map);
  }
  if (!c.impl_->root.IsMap()) throw InputError("config: the top level must be a map of keys");
  for (const auto& s : sets) ApplySet(c.impl_->root, s);
  return c;
}

Config Config::Load(const std::string& path, const std::vector<std::string>& sets) {
  if (const std::string why = IrregularFileReason(path); !why.empty()) {
    throw InputError("config: '" + path + "' " + why + ", expected a YAML file");
  }
  std::ifstream in(path);
  if (!in) throw InputError("config: cannot read '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return Parse(ss.str(), sets);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

bool Config::Has(const std::string& key) const {
  const YAML::Node n = Find(impl_->root, key);
  return n.IsDefined() && !n.IsNull();
}

std::string Config::GetString(const std::string& key, const std::string& fallback) const {
  const YAML::Node n = Find(impl_->root, key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsScalar()) throw InputError(key + ": expected a string, got " + Show(n));
  return n.Scalar();
}

std::string Config::GetRequiredString(const std::string& key) const {
  if (!Has(key)) throw InputError(key + ": required key is missing");
  return GetString(key, "");
}

int Config::GetInt(const std::string& key, int fallback) const {
  const YAML::Node n = Find(impl_->root, key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  const double v = ParseNumber(key, n);
  if (v != std::floor(v) || std::abs(v) > 1e9) {
    throw InputError(key + ": expected an integer, got '" + n.Scalar() + "'");
  }
  return static_cast<int>(v);
}

double Config::GetDouble(const std::string& key, double fallback) const {
  const YAML::Node n = Find(impl_->root, key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  return ParseNumber(key, n);
}

bool Config::GetBool(const std::string& key, bool fallback) const {
  const YAML::Node n = Find(impl_->root, key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s == "true" || s == "on" || s == "yes" || s == "1") return true;
  if (s == "false" || s == "off" || s == "no" || s == "0") return false;
  throw InputError(key + ": expected true/false (on/off), got " + Show(n));
}

bool Config::IsMap(const std::string& key) const {
  const YAML::Node n = Find(impl_->root, key);
  return n.IsDefined() && n.IsMap();
}

bool Config::IsNone(const std::string& key) const {
  const YAML::Node n = Find(impl_->root, key);
  if (!n.IsDefined()) return false;
  if (n.IsNull()) return true;
  return n.IsScalar() && (n.Scalar() == "none" || n.Scalar() == "off");
}

std::vector<double> Config::GetVector(const std::string& key, int n) const {
  const YAML::Node node = Find(impl_->root, key);
  if (!node.IsDefined() || node.IsNull()) return {};
  std::vector<double> v;
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      v.push_back(ParseNumber(key + "[" + std::to_string(i) + "]", node[i]));
    }
    if (n > 0 && static_cast<int>(v.size()) != n) {
      throw InputError(key + ": expected " + std::to_string(n) + " values, got " +
                       std::to_string(v.size()));
    }
    return v;
  }
  const double x = ParseNumber(key, node);
  return std::vector<double>(n > 0 ? n : 1, x);
}

std::vector<std::pair<std::string, std::string>> Config::GetScalarMap(
    const std::string& key) const {
  const YAML::Node n = Find(impl_->root, key);
  std::vector<std::pair<std::string, std::string>> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsMap()) throw InputError(key + ": expected a map of options, got " + Show(n));
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (!kv.second.IsScalar()) {
      throw InputError(key + "." + k + ": expected a scalar value, got " + Show(kv.second));
    }
    out.emplace_back(k, kv.second.Scalar());
  }
  return out;
}

std::string Config::Dump(const std::string& key) const {
  const YAML::Node n = Find(impl_->root, key);
  if (!n.IsDefined()) return "";
  YAML::Emitter e;
  e << n;
  return e.c_str();
}

std::vector<std::string> Config::Children(const std::string& key) const {
  const YAML::Node n = key.empty() ? impl_->root : Find(impl_->root, key);
  std::vector<std::string> out;
  if (!n.IsDefined() || !n.IsMap()) return out;
  for (const auto& kv : n) out.push_back(kv.first.as<std::string>());
  return out;
}

void Config::CheckKnownKeys(const std::vector<std::string>& allowed) const {
  std::vector<std::string> keys;
  std::vector<YAML::Node> enclosing;
  Walk(impl_->root, "", &keys, &enclosing);
  for (const auto& k : keys) {
    bool ok = false;
    for (const auto& a : allowed) {
      if (a == k) ok = true;
      if (a.size() > 2 && a.compare(a.size() - 2, 2, ".*") == 0) {
        if (k == a.substr(0, a.size() - 2)) ok = true;
        const std::string prefix = a.substr(0, a.size() - 1);  // keeps the dot
        if (k.compare(0, prefix.size(), prefix) == 0) ok = true;
      }
      if (ok) break;
    }
    if (!ok) throw InputError("config: unknown key '" + k + "'");
  }
}

}  // namespace sotp::cli
