// --set and --estimators: edits of a scenario's YAML tree before it is checked, so that their values go through the same
// tables and messages as the file's (a message names the --set that gave the value).
#include <algorithm>
#include <cstdio>
#include <set>

#include "app/config/scenario_parse.h"

namespace imubench {

namespace {

// Where a YAML comment begins in a one-line value ('#' at the start or after a blank, outside quotes), or npos.
size_t yamlCommentAt(const std::string& text) {
  char quote = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quote) {
      if (quote == '"' && ch == '\\') ++i;
      else if (ch == quote) quote = 0;
    } else if (ch == '"' || ch == '\'') {
      if (i == 0 || std::string(" \t[{,:").find(text[i - 1]) != std::string::npos) quote = ch;
    } else if (ch == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) {
      return i;
    }
  }
  return std::string::npos;
}

// `s` on one line, for a message: line breaks and other control bytes as C escapes.
std::string oneLine(const std::string& s) {
  std::string out;
  for (unsigned char ch : s) {
    if (ch == '\n') out += "\\n";
    else if (ch == '\r') out += "\\r";
    else if (ch < 0x20 && ch != '\t') {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02X", ch);
      out += b;
    } else out += static_cast<char>(ch);
  }
  return out;
}

}  // namespace

// Applies "a.b.0.c=value" to the tree. Intermediate mappings are created as needed (validation then judges the keys).
void applySet(YAML::Node root, const std::string& raw, Ctx& c) {
  const std::string arg = oneLine(raw);  // as messages show it
  const auto eq = raw.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ScenarioError("--set " + arg + msgText(": expected key.path=value", ": forme attendue : clé.chemin=valeur"));
  const std::string path = raw.substr(0, eq), text = raw.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    if (!schemaKeyIsText(path))
      throw ScenarioError("--set " + arg +
                          msgText(": the value is not valid YAML: ", ": la valeur n'est pas du YAML valide : ") +
                          e.msg);
  }
  if (schemaKeyIsText(path)) {
    // A text key takes the value as written ('#', ':' and all), unless it is one quoted YAML scalar.
    const bool quoted = !text.empty() && (text[0] == '"' || text[0] == '\'') && value && value.IsScalar() &&
                        yamlCommentAt(text) == std::string::npos;
    if (!quoted) value = YAML::Node(text);
  } else if (const size_t at = yamlCommentAt(text); at != std::string::npos) {
    throw ScenarioError("--set " + arg + msgText(": '", ": « ") + oneLine(text.substr(at)) +
                        msgText("' would be read as a YAML comment and dropped; ",
                                " » serait lu comme un commentaire YAML et perdu ; ") +
                        msgText("quote the value (--set '", "mettez la valeur entre guillemets (--set '") +
                        oneLine(path) +
                        msgText("=\"…\"') or leave the comment out", "=\"…\"') ou retirez le commentaire"));
  }
  std::vector<std::string> keys;
  for (size_t from = 0;;) {
    const size_t dot = path.find('.', from);
    const std::string k = path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (k.empty())
      throw ScenarioError("--set " + arg + msgText(": empty key in '", ": clé vide dans « ") + path +
                          msgText("'", " »"));
    keys.push_back(k);
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  YAML::Node cur = root;
  std::string walked;
  for (size_t i = 0; i < keys.size(); ++i) {
    const std::string& k = keys[i];
    const bool last = i + 1 == keys.size();
    if (cur.IsSequence()) {
      const bool digits = k.size() <= 9 && k.find_first_not_of("0123456789") == std::string::npos;
      const size_t idx = digits ? std::stoul(k) : cur.size();
      if (!digits || idx >= cur.size())
        throw ScenarioError("--set " + arg + msgText(": '", ": « ") + walked +
                            msgText("' is a list of ", " » est une liste de longueur ") + std::to_string(cur.size()) +
                            msgText(" items; '", " ; « ") + k +
                            msgText("' is not an index into it", " » n'en est pas un indice"));
      if (last) {
        cur[idx] = value;
      } else {
        YAML::Node next = cur[idx];
        cur.reset(next);
      }
    } else {
      if (!cur.IsMap() && !cur.IsNull())
        throw ScenarioError("--set " + arg + msgText(": '", ": « ") + walked +
                            msgText("' is a single value, it has no key '", " » est une valeur simple, sans clé « ") +
                            k + msgText("'", " »"));
      if (last) {
        cur[k] = value;
      } else {
        if (!cur[k]) cur[k] = YAML::Node(YAML::NodeType::Map);
        YAML::Node next = cur[k];
        cur.reset(next);
      }
    }
    walked = joinPath(walked, k);
  }
  c.sets.push_back({path, "--set " + arg, true});
}

// The command line gives each key once (--seed N and --duration S are --set seed=N, --set duration_s=S), and a --set of
// an estimator's parameter names one that --estimators keeps: otherwise one value would be dropped without a word.
void checkCommandLine(const Ctx& c) {
  std::vector<const Ctx::Override*> seen;
  const Ctx::Override* selection = nullptr;
  for (const auto& s : c.sets) {
    if (!s.own_values) {
      selection = &s;
      continue;
    }
    auto within = [](const std::string& a, const std::string& b) { return a == b || a.rfind(b + ".", 0) == 0; };
    for (const Ctx::Override* o : seen)
      if (within(o->path, s.path) || within(s.path, o->path))
        throw ScenarioError(
            s.label + msgText(": key '", ": clé '") + s.path + msgText("' is also given by ", "' : déjà donnée par ") +
            o->label +
            msgText(" (--seed and --duration are --set seed=, --set duration_s=): give it once",
                    " (--seed et --duration valent --set seed=, --set duration_s=) : donnez-la une seule "
                    "fois"));
    seen.push_back(&s);
    const std::string prefix = "estimators.";
    if (selection && s.path.rfind(prefix, 0) == 0) {
      const std::string name = s.path.substr(prefix.size(), s.path.find('.', prefix.size()) - prefix.size());
      std::string list = "," + selection->label.substr(selection->label.find(' ') + 1) + ",";
      list.erase(std::remove_if(list.begin(), list.end(), [](char ch) { return ch == ' ' || ch == '\t'; }), list.end());
      if (list.find("," + name + ",") == std::string::npos)
        throw ScenarioError(s.label + msgText(": estimator '", ": l'estimateur « ") + name +
                            msgText("' is not among ", " » ne fait pas partie de ") + selection->label +
                            msgText(" (add it there, or leave this --set out)", " (ajoutez-le, ou retirez ce --set)"));
    }
  }
}

// "estimators: [a, b]" is short for "estimators: { a: {}, b: {} }", and no estimators key for every estimator of the
// catalogue: a --set of one parameter or an --estimators selection needs the long form, which keeps the others.
void estimatorsAsMap(YAML::Node root) {
  const YAML::Node list = root["estimators"];
  if (!list) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& e : estimatorCatalogue()) map[std::string(e.name)] = YAML::Node(YAML::NodeType::Map);
    root["estimators"] = map;
  } else if (list.IsSequence()) {
    YAML::Node map(YAML::NodeType::Map);
    for (size_t i = 0; i < list.size(); ++i)
      if (list[i].IsScalar()) map[list[i].Scalar()] = YAML::Node(YAML::NodeType::Map);
    if (map.size() == list.size()) root["estimators"] = map;
  }
}

// --estimators a,b: those estimators, in that order, each with its parameters from the file if it has any.
void selectEstimators(YAML::Node root, const std::string& list, Ctx& c) {
  const std::string label = "--estimators " + list;
  estimatorsAsMap(root);
  const YAML::Node old = root["estimators"];
  YAML::Node map(YAML::NodeType::Map);
  std::set<std::string> seen;
  for (size_t from = 0;;) {
    const size_t comma = list.find(',', from);
    std::string name = list.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    const auto a = name.find_first_not_of(" \t"), b = name.find_last_not_of(" \t");
    name = a == std::string::npos ? "" : name.substr(a, b - a + 1);
    if (name.empty() || list.find_first_not_of(" \t,") == std::string::npos)
      throw ScenarioError(label +
                          msgText(": an empty estimator name (expected names separated by commas)",
                                  ": un nom d'estimateur vide (des noms séparés par des virgules sont attendus)"));
    if (!seen.insert(name).second)
      throw ScenarioError(label + msgText(": estimator '", ": l'estimateur « ") + name +
                          msgText("' listed twice", " » figure deux fois"));
    YAML::Node params;
    if (old.IsMap())
      for (auto it = old.begin(); it != old.end(); ++it)
        if (it->first.IsScalar() && it->first.Scalar() == name) params = it->second;
    map[name] = params && !params.IsNull() ? params : YAML::Node(YAML::NodeType::Map);
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  root["estimators"] = map;
  c.sets.push_back({"estimators", label, false});
}

std::string sketchSet(const std::string& path) {
  std::string q;  // a YAML double-quoted scalar: every byte kept, a line break too (refused at the key, not folded)
  for (char c : path) {
    if (c == '\\' || c == '"') q += '\\', q += c;
    else if (c == '\n') q += "\\n";
    else if (c == '\r') q += "\\r";
    else if (c == '\t') q += "\\t";
    else q += c;
  }
  return "firmware.sketch=\"" + q + "\"";
}

}  // namespace imubench
