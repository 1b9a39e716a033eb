// Small text helpers of the kernel (parsing run-file values, suggestions).
#pragma once
#include <string>
#include <vector>

#include "ovoid/params.hpp"

namespace ovoid {

std::string trim(const std::string& s);
std::string join(const std::vector<std::string>& items, const std::string& sep);
std::vector<std::string> split(const std::string& s, char sep);
bool parse_double(const std::string& s, double& out);  // whole string, finite
bool parse_int(const std::string& s, long long& out);
bool parse_bool(const std::string& s, bool& out);      // true/false/yes/no/on/off/1/0
bool parse_doubles(const std::string& s, std::vector<double>& out);  // comma-separated
std::size_t edit_distance(const std::string& a, const std::string& b);
// The candidate nearest to word (edit distance), "" if none is close.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);
// A number for messages with `digits` significant digits (1.5e-07, not
// std::to_string's 0.000000).
std::string num(double x, int digits = 4);
// Text from a run file or command line quoted into a message: control
// characters (escape sequences) are written as \xNN, and a long text is cut
// after max_bytes with the count of what was left out.
std::string echo(const std::string& text, std::size_t max_bytes = 120);
// Describes a valid-choice accepted text for a spec (used in messages).
std::string accepted_values(const ParamSpec& spec);

}  // namespace ovoid
