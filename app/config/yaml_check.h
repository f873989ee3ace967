// Checking a scenario's YAML tree: where a value came from (the file's line and column, or the --set that gave it), one
// message format ("FILE:LINE:COL: key 'a.b': ..."), "did you mean" suggestions, and the readers of one value each (a
// number in a range, an integer, true/false, one of a list of names). app/config/schema.h builds the tables on these.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace imubench {

// Where a value came from, for messages: the file, or a --set argument that replaced part of the tree.
struct Ctx {
  std::string file;
  struct Override {
    std::string path;   // the key path it replaced
    std::string label;  // "--set ARG" or "--estimators LIST"
    bool own_values;    // the values below the path are its own (--set), or only the nodes it created (--estimators)
  };
  std::vector<Override> sets;
};

std::string joinPath(const std::string& parent, const std::string& key);
// Throws ScenarioError "FILE:LINE:COL: key 'PATH': MSG" (or "--set ARG: key 'PATH': MSG" for a value a --set gave).
[[noreturn]] void fail(const Ctx& c, const YAML::Node& at, const std::string& path, const std::string& msg);
// 'value', a list, a mapping, nothing.
std::string describe(const YAML::Node& n);
// "did you mean 'x'? " for the nearest of `allowed` within a third of the key's length, else "".
std::string suggestion(const std::string& key, const std::vector<std::string>& allowed);
// "a, b, c"
std::string joinNames(const std::vector<std::string>& names, const char* sep = ", ");
// A mapping whose keys must all be in `allowed`; duplicate keys are errors too.
void checkKeys(const Ctx& c, const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed);
YAML::Node requireMap(const Ctx& c, const YAML::Node& n, const std::string& path);
YAML::Node required(const Ctx& c, const YAML::Node& map, const std::string& key, const std::string& path);
double asNumber(const Ctx& c, const YAML::Node& n, const std::string& path, double lo, double hi, bool open_lo = false);
long long asInteger(const Ctx& c, const YAML::Node& n, const std::string& path, long long lo, long long hi);
std::string asString(const Ctx& c, const YAML::Node& n, const std::string& path);
bool asBool(const Ctx& c, const YAML::Node& n, const std::string& path);
// The index of the node's name in `names` ("expected a, b or c, got 'x'" otherwise).
size_t asChoice(const Ctx& c, const YAML::Node& n, const std::string& path, const std::vector<std::string>& names);

}  // namespace imubench
