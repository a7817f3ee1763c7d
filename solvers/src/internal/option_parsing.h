#pragma once
// Internal helpers shared by the option code of the interface and the backends.

#include <string>
#include <vector>

namespace sotp::internal {

/// Parses a whole string (surrounding blanks allowed) as a finite or infinite double; NaN,
/// trailing characters and out-of-range values fail.
bool ParseDouble(const std::string& text, double* value);
/// Parses a whole string (surrounding blanks allowed) as a base-10 int.
bool ParseInt(const std::string& text, int* value);
/// Strips blanks (space, tab, CR, LF) at both ends.
std::string Trim(const std::string& s);
/// "; similar options: a, b" for up to three of `known` within edit distance 3 of `key` (or
/// sharing its first four letters), closest first; "" if none is close.
std::string SimilarNames(const std::string& key, const std::vector<std::string>& known);

}  // namespace sotp::internal
