#pragma once
/// @file config.h
/// YAML configuration for the CLI: loading, `--set key=value` overrides by dotted path, typed
/// access whose errors name the key and the value, and a check that every key is known.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sotp::cli {

/// `text` as a number when all of it is one (std::stod's syntax; trailing blanks allowed), else
/// nullopt. The one number syntax of config values and of command-line lists; callers decide
/// what else they accept (the words inf / none) and whether inf and nan are allowed.
std::optional<double> ParseWholeNumber(const std::string& text);

class Config {
 public:
  /// Loads `path` and applies `sets` ("a.b.c=value"; value parsed as YAML).
  /// @throws sotp::InputError for unreadable or malformed files and bad overrides.
  static Config Load(const std::string& path, const std::vector<std::string>& sets);
  /// Parses YAML text (for tests and embedded configs).
  static Config Parse(const std::string& text, const std::vector<std::string>& sets);

  Config();
  ~Config();
  Config(Config&&) noexcept;
  Config& operator=(Config&&) noexcept;

  bool Has(const std::string& key) const;
  std::string GetString(const std::string& key, const std::string& fallback) const;
  std::string GetRequiredString(const std::string& key) const;
  int GetInt(const std::string& key, int fallback) const;
  double GetDouble(const std::string& key, double fallback) const;
  bool GetBool(const std::string& key, bool fallback) const;
  /// A list of numbers, or a single number repeated `n` times when `n` > 0 (also accepts
  /// the words inf / none for +infinity).
  std::vector<double> GetVector(const std::string& key, int n = 0) const;
  /// Whether the key is present and its value is a map (a section).
  bool IsMap(const std::string& key) const;
  /// Whether the value is the word `none` / `off` / null.
  bool IsNone(const std::string& key) const;
  /// Scalars of a map, as strings (e.g. solver.options).
  std::vector<std::pair<std::string, std::string>> GetScalarMap(const std::string& key) const;
  /// The raw YAML text of a subtree (for parsers of other modules), "" if absent.
  std::string Dump(const std::string& key) const;
  /// Keys (dotted) of a map node's children.
  std::vector<std::string> Children(const std::string& key) const;

  /// Every key must match one of `allowed` (dotted paths; a trailing ".*" allows any child
  /// subtree). @throws sotp::InputError naming the first unknown key.
  void CheckKnownKeys(const std::vector<std::string>& allowed) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sotp::cli
