// The scenario schema as tables: one table per section, one row per key, {key, kind, lo, hi, member, doc}. The same row
// parses the key (app/config/yaml_check.h's readers, with the file's line and column in every message), emits it in the
// run's scenario.yaml (toYaml, in the table's order) and documents it (`imubench schema`, docs/scenario-reference.md's key table). Rules
// across keys (joints against the setup, the wedge's angles, locks, reserved register bits) are hand-written in
// scenario.cc as Custom rows or a section's `after` rule.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "app/config/yaml_check.h"
#include "app/util/lang.h"

namespace imubench {

enum class FieldKind {
  Number,   // a double in [lo, hi] (or (lo, hi] with open_lo)
  Integer,  // an integer in [lo, hi]
  Hex,      // an integer in [lo, hi], written back as 0x..
  Bool,     // true | false
  Choice,   // one of `choices`
  Text,     // a string
  Section,  // a mapping of its own rows (`rows`), written as a flow ({...}) or block mapping
  Custom,   // parsed and written by hand (`parse`, `emit`): lists, maps of joints, registers
};

// One key of a section of an object Obj (Scenario, Scenario::Video, HandMotionSpec...).
template <class Obj>
struct Field {
  const char* key = "";
  FieldKind kind = FieldKind::Number;
  double lo = 0, hi = 0;
  bool open_lo = false;
  std::vector<std::string> choices;                  // Choice
  const char* doc = "";
  std::string type_doc;                              // Custom / Section: its type as the reference table shows it
  std::string default_doc;                           // the reference table's default when the member does not say it
  bool required = false;
  long long ilo = 0, ihi = 0;                         // Integer / Hex
  // Number / Bool / Choice (index): the member's value as a double; Integer / Hex: as a long long; Text: as a string.
  std::function<void(Obj&, double)> set_number;
  std::function<double(const Obj&)> get_number;
  std::function<void(Obj&, const std::string&)> set_text;
  std::function<std::string(const Obj&)> get_text;
  std::function<void(Obj&, long long)> set_integer;
  std::function<long long(const Obj&)> get_integer;
  std::function<std::string(double)> check;           // an extra rule on the value: "" if it holds, else the message
  // Section
  std::vector<Field<Obj>> rows;
  bool flow = false;
  std::function<void(const Ctx&, const YAML::Node& map, Obj&)> after;  // rules across the section's keys
  // Custom
  std::function<void(const Ctx&, const YAML::Node& n, const std::string& path, Obj&)> parse;
  std::function<void(YAML::Emitter&, const Obj&)> emit;
};

template <class Obj>
Field<Obj> number(const char* key, double Obj::*m, double lo, double hi, const char* doc, bool open_lo = false) {
  Field<Obj> f;
  f.key = key, f.kind = FieldKind::Number, f.lo = lo, f.hi = hi, f.open_lo = open_lo, f.doc = doc;
  f.set_number = [m](Obj& o, double v) { o.*m = v; };
  f.get_number = [m](const Obj& o) { return o.*m; };
  return f;
}

template <class Obj, class I>
Field<Obj> integer(const char* key, I Obj::*m, long long lo, long long hi, const char* doc, bool hex = false) {
  Field<Obj> f;
  f.key = key, f.kind = hex ? FieldKind::Hex : FieldKind::Integer, f.ilo = lo, f.ihi = hi, f.doc = doc;
  f.lo = static_cast<double>(lo), f.hi = static_cast<double>(hi);
  f.set_integer = [m](Obj& o, long long v) { o.*m = static_cast<I>(v); };
  f.get_integer = [m](const Obj& o) { return static_cast<long long>(o.*m); };
  return f;
}

template <class Obj>
Field<Obj> flag(const char* key, bool Obj::*m, const char* doc) {
  Field<Obj> f;
  f.key = key, f.kind = FieldKind::Bool, f.doc = doc;
  f.set_number = [m](Obj& o, double v) { o.*m = v != 0; };
  f.get_number = [m](const Obj& o) { return o.*m ? 1.0 : 0.0; };
  return f;
}

// An enum member and its names, in the enum's order (names[i] is E(i)).
template <class Obj, class E>
Field<Obj> choice(const char* key, E Obj::*m, std::vector<std::string> names, const char* doc) {
  Field<Obj> f;
  f.key = key, f.kind = FieldKind::Choice, f.choices = std::move(names), f.doc = doc;
  f.set_number = [m](Obj& o, double v) { o.*m = static_cast<E>(static_cast<int>(v)); };
  f.get_number = [m](const Obj& o) { return static_cast<double>(static_cast<int>(o.*m)); };
  return f;
}

template <class Obj>
Field<Obj> text(const char* key, std::string Obj::*m, const char* doc) {
  Field<Obj> f;
  f.key = key, f.kind = FieldKind::Text, f.doc = doc;
  f.set_text = [m](Obj& o, const std::string& v) { o.*m = v; };
  f.get_text = [m](const Obj& o) { return o.*m; };
  return f;
}

template <class Obj>
Field<Obj> section(const char* key, std::vector<Field<Obj>> rows, bool flow, const char* doc) {
  Field<Obj> f;
  f.key = key, f.kind = FieldKind::Section, f.rows = std::move(rows), f.flow = flow, f.doc = doc;
  return f;
}

template <class Obj>
Field<Obj> custom(const char* key, std::string type_doc, const char* doc,
                  std::function<void(const Ctx&, const YAML::Node&, const std::string&, Obj&)> parse,
                  std::function<void(YAML::Emitter&, const Obj&)> emit) {
  Field<Obj> f;
  f.key = key, f.kind = FieldKind::Custom, f.type_doc = std::move(type_doc), f.doc = doc;
  f.parse = std::move(parse), f.emit = std::move(emit);
  return f;
}

template <class Obj>
Field<Obj> defaultDoc(Field<Obj> f, std::string def) {
  f.default_doc = std::move(def);
  return f;
}

template <class Obj>
Field<Obj> require(Field<Obj> f) {
  f.required = true;
  return f;
}

template <class Obj>
Field<Obj> checked(Field<Obj> f, std::function<std::string(double)> rule) {
  f.check = std::move(rule);
  return f;
}

template <class Obj>
std::vector<std::string> keysOf(const std::vector<Field<Obj>>& rows) {
  std::vector<std::string> keys;
  for (const auto& r : rows) keys.push_back(r.key);
  return keys;
}

// One value of a row.
template <class Obj>
void parseField(const Ctx& c, const Field<Obj>& f, const YAML::Node& n, const std::string& path, Obj& obj);

// A mapping of rows: unknown and duplicate keys refused, required ones checked, each given key read in the table's order,
// then the section's rule across keys.
template <class Obj>
void parseRows(const Ctx& c, const std::vector<Field<Obj>>& rows, const YAML::Node& map, const std::string& path, Obj& obj) {
  requireMap(c, map, path.empty() ? "(top level)" : path);
  checkKeys(c, map, path, keysOf(rows));
  for (const auto& f : rows) {
    const YAML::Node n = map[f.key];
    if (!n && f.required) fail(c, map, joinPath(path, f.key), msgText("missing (required)", "manquante (obligatoire)"));
    if (n) parseField(c, f, n, joinPath(path, f.key), obj);
  }
}

template <class Obj>
void parseField(const Ctx& c, const Field<Obj>& f, const YAML::Node& n, const std::string& path, Obj& obj) {
  double v = 0;
  switch (f.kind) {
    case FieldKind::Number: v = asNumber(c, n, path, f.lo, f.hi, f.open_lo); break;
    case FieldKind::Integer:
    case FieldKind::Hex: {
      const long long i = asInteger(c, n, path, f.ilo, f.ihi);
      if (f.check) {
        const std::string msg = f.check(static_cast<double>(i));
        if (!msg.empty()) fail(c, n, path, msg);
      }
      f.set_integer(obj, i);
      return;
    }
    case FieldKind::Bool: v = asBool(c, n, path) ? 1 : 0; break;
    case FieldKind::Choice: v = static_cast<double>(asChoice(c, n, path, f.choices)); break;
    case FieldKind::Text: {
      // One line: a line break would start a heading or a code fence in report.md, a control byte hide text.
      const std::string t = asString(c, n, path);
      for (unsigned char ch : t)
        if (ch < 0x20 && ch != '\t')
          fail(c, n, path,
               ch == '\n' || ch == '\r'
                   ? msgText("must be one line (it holds a line break)",
                             "doit tenir sur une seule ligne (la valeur contient un saut de ligne)")
                   : msgText("holds a control character (byte ", "contient un caractère de contrôle (octet ") +
                         std::to_string(ch) + ")");
      f.set_text(obj, t);
      return;
    }
    case FieldKind::Section:
      parseRows(c, f.rows, n, path, obj);
      if (f.after) f.after(c, n, obj);
      return;
    case FieldKind::Custom: f.parse(c, n, path, obj); return;
  }
  if (f.check) {
    const std::string msg = f.check(v);
    if (!msg.empty()) fail(c, n, path, msg);
  }
  f.set_number(obj, v);
}

// The rows as YAML keys and values, in the table's order.
template <class Obj>
void emitRows(YAML::Emitter& e, const std::vector<Field<Obj>>& rows, const Obj& obj) {
  for (const auto& f : rows) {
    e << YAML::Key << f.key << YAML::Value;
    switch (f.kind) {
      case FieldKind::Number: e << f.get_number(obj); break;
      case FieldKind::Integer: e << f.get_integer(obj); break;
      case FieldKind::Hex: e << YAML::Hex << f.get_integer(obj) << YAML::Dec; break;
      case FieldKind::Bool: e << (f.get_number(obj) != 0); break;
      case FieldKind::Choice: e << f.choices.at(static_cast<size_t>(f.get_number(obj))); break;
      case FieldKind::Text: e << f.get_text(obj); break;
      case FieldKind::Section:
        if (f.flow) e << YAML::Flow;
        e << YAML::BeginMap;
        emitRows(e, f.rows, obj);
        e << YAML::EndMap;
        break;
      case FieldKind::Custom: f.emit(e, obj); break;
    }
  }
}

// One line of the key reference: the key's path, its type and range, its default (from `defaults`), what it does.
struct SchemaRow {
  std::string key, type, def, doc;
};

std::string schemaNumber(double v);  // the shortest form that reads back (%.12g)

template <class Obj>
void documentRows(std::vector<SchemaRow>& out, const std::vector<Field<Obj>>& rows, const std::string& path, const Obj& defaults) {
  for (const auto& f : rows) {
    SchemaRow r;
    r.key = joinPath(path, f.key);
    r.doc = f.doc;
    const std::string range = f.kind == FieldKind::Integer || f.kind == FieldKind::Hex
                                  ? std::to_string(f.ilo) + " … " + std::to_string(f.ihi)
                                  : schemaNumber(f.lo) + (f.open_lo ? " < x ≤ " : " … ") + schemaNumber(f.hi);
    switch (f.kind) {
      case FieldKind::Number: r.type = "number, " + range, r.def = schemaNumber(f.get_number(defaults)); break;
      case FieldKind::Integer: r.type = "integer, " + range, r.def = std::to_string(f.get_integer(defaults)); break;
      case FieldKind::Hex: {
        char buf[32];
        std::snprintf(buf, sizeof buf, "0x%llX", f.get_integer(defaults));
        r.type = "integer, " + range, r.def = buf;
        break;
      }
      case FieldKind::Bool: r.type = "true / false", r.def = f.get_number(defaults) != 0 ? "true" : "false"; break;
      case FieldKind::Choice:
        r.type = joinNames(f.choices, " / ");
        r.def = f.choices.at(static_cast<size_t>(f.get_number(defaults)));
        break;
      case FieldKind::Text: r.type = "text", r.def = f.get_text(defaults); break;
      case FieldKind::Section: r.type = "mapping"; break;
      case FieldKind::Custom: r.type = f.type_doc; break;
    }
    if (!f.default_doc.empty()) r.def = f.default_doc;
    if (f.required) r.def = "required";
    out.push_back(r);
    if (f.kind == FieldKind::Section) documentRows(out, f.rows, r.key, defaults);
  }
}

}  // namespace imubench
