// The scenario schema's tables (app/config/schema.h): one per section, in the order a run's scenario.yaml writes them.
// Each row parses its key, writes it back and documents it; the Custom rows and `after` rules are the rules across keys.
#include <limits>
#include <sstream>

#include "app/config/scenario_parse.h"
#include "app/config/schema.h"
#include "sensors/chip_errors.h"
#include "sensors/registers.h"

namespace imubench {

namespace {

using S = Scenario;

void parseName(const Ctx& c, const YAML::Node& n, const std::string& path, S& s) {
  s.name = asString(c, n, path);
  if (s.name.empty() || s.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") !=
                            std::string::npos)
    fail(c, n, path,
         msgText("use letters, digits, '_', '-' and '.' only (it names the run directory)",
                 "lettres, chiffres, « _ », « - » et « . » seulement (il nomme le dossier du calcul)"));
}

const std::vector<Field<S>>& rootRows() {
  static const std::vector<Field<S>> rows = {
      require(custom<S>("name", "text: letters, digits, _ - .", "names the run directory", parseName,
                        [](YAML::Emitter& e, const S& s) { e << s.name; })),
      require(text("description", &S::description, "one line for `list` and the report")),
      text("description_fr", &S::description_fr,
           "the same in French: `list`, the report, the catalogue's index and the video's panel under --lang fr "
           "(default: the English one)"),
      require(number("duration_s", &S::duration_s, 0, 86400, "simulated time [s]", true)),
      integer("seed", &S::seed, 0, std::numeric_limits<long long>::max(),
              "the device's error draw and its noise: the same seed gives the same bytes"),
      require(custom<S>("setup", "rig / table / wedge / motor_bench / hand, or a mapping (kind, wedge_deg, start, locked, control)",
                        "what is simulated (docs/scenario-reference.md, \"Setups\")", parseSetup, emitSetup)),
      section<S>("temperature",
                 {number("start_c", &S::temp_start_c, -40, 85, "die temperature at t = 0 [degC]"),
                  number("end_c", &S::temp_end_c, -40, 85, "at the end, linear in between (default: start_c) [degC]")},
                 true, "the die's temperature ramp"),
      section<S>("physics",
                 {number("timestep_s", &S::timestep_s, 1e-4, 5e-3, "MuJoCo's timestep [s]"),
                  number("blend_s", &S::blend_s, 0, 2, "a rate's edges are smoothed over this [s]")},
                 true, "the simulation"),
      require(custom<S>("motion", "list of segments", "hold_s, move, rate, sine, free, trajectory, hand (docs/scenario-reference.md, \"Motion\")",
                        parseMotion, emitMotion)),
      chipSection(),
      firmwareSection(),
      estimatorsRow(),
      outputsSection(),
  };
  return rows;
}

}  // namespace

void parseRoot(const Ctx& c, const YAML::Node& root, S& s) {
  if (!root.IsMap())
    fail(c, root, "(top level)",
         msgText("a scenario is a mapping, got ", "un scénario est un dictionnaire YAML, pas ") + describe(root));
  for (const auto& e : estimatorCatalogue()) s.estimators.push_back(defaultSpec(e));
  for (const auto& k : chipErrorKeys()) s.chip_errors.emplace_back(k.key, k.datasheet);
  s.registers = registerPresets().front().second;
  parseRows(c, rootRows(), root, "", s);
  if (const YAML::Node t = root["temperature"])
    if (!t["end_c"]) s.temp_end_c = s.temp_start_c;
  if (s.video.ghost != "none") {
    bool found = false;
    for (const auto& e : s.estimators) found |= e.name == s.video.ghost;
    if (!found) {
      if (root["outputs"] && root["outputs"]["video"] && root["outputs"]["video"].IsMap() && root["outputs"]["video"]["ghost"])
        fail(c, root["outputs"]["video"]["ghost"], "outputs.video.ghost",
             msgText("estimator '", "l'estimateur « ") + s.video.ghost +
                 msgText("' does not run in this scenario (estimators)",
                         " » ne tourne pas dans ce scénario (estimators)"));
      s.video.ghost = s.estimators.back().name;  // the default's estimator is not run: pose the ghost by the last one
    }
  }
  const double steps = s.duration_s / s.timestep_s;
  if (steps < 1)
    fail(c, root["duration_s"], "duration_s",
         msgText("shorter than one physics step", "plus courte qu'un pas de la simulation physique"));
  if (steps > 2e9)
    fail(c, root["duration_s"], "duration_s",
         msgText("too many physics steps for this timestep", "trop de pas de simulation pour ce physics.timestep_s"));
}

void emitRoot(YAML::Emitter& e, const S& s) {
  e << YAML::BeginMap;
  emitRows(e, rootRows(), s);
  e << YAML::EndMap;
}

std::string schemaNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

namespace {

// Every key of the reference, in its order (docs/scenario-reference.md's key table).
std::vector<SchemaRow> schemaRows() {
  const S defaults;
  std::vector<SchemaRow> rows;
  documentRows(rows, rootRows(), "", defaults);
  std::vector<SchemaRow> out;
  for (const auto& r : rows) {
    out.push_back(r);
    if (r.key == "chip.errors")
      for (const auto& k : chipErrorKeys()) {
        const bool corr = std::string(k.key).find("_corr_s") != std::string::npos;
        out.push_back({r.key + "." + k.key, std::string("number, 0 ") + (corr ? "< x ≤ " : "… ") + schemaNumber(k.max),
                       schemaNumber(k.datasheet),
                       corr ? "correlation time of the bias instability [s]" : "1 sigma of the device's draw, in the key's unit"});
      }
    if (r.key == "firmware.registers")
      for (const auto& kv : registerPresets().front().second) {
        char def[8];
        std::snprintf(def, sizeof def, "0x%02X", kv.second);
        out.push_back({r.key + "." + kv.first, "integer, 0 … 255", def, "reserved bits must be 0 (datasheet §9)"});
      }
    if (r.key == "motion") {
      out.push_back({"motion.N.fade_s", "number, 0 < x ≤ for_s / 2", "min(1 / (4 freq_hz), for_s / 3)",
                     "a sine's fade in and out (quintic envelope) [s]: the default ends on the first crest"});
      documentRows(out, handRows(), "motion.N.hand", HandMotionSpec{});
    }
    if (r.key == "outputs.video") documentRows(out, videoRows(), r.key, defaults.video);
    if (r.key == "firmware.press") documentRows(out, pressRows(), r.key, S::Press{});
  }
  return out;
}

}  // namespace

bool schemaKeyIsText(const std::string& path) {
  std::string key;  // list indices read as the reference's N
  for (size_t from = 0; from <= path.size();) {
    const size_t dot = std::min(path.find('.', from), path.size());
    const std::string k = path.substr(from, dot - from);
    const bool index = !k.empty() && k.find_first_not_of("0123456789") == std::string::npos;
    key += (key.empty() ? "" : ".") + (index ? std::string("N") : k);
    from = dot + 1;
  }
  static const std::vector<SchemaRow> rows = schemaRows();
  for (const auto& r : rows)
    if (r.key == key) return r.type == "text";
  return false;
}

std::string schemaMarkdown() {
  const std::vector<SchemaRow> out = schemaRows();
  std::ostringstream md;
  md << "| key | type | default | what it does |\n|---|---|---|---|\n";
  for (const auto& r : out) md << "| `" << r.key << "` | " << r.type << " | " << r.def << " | " << r.doc << " |\n";
  return md.str();
}

}  // namespace imubench
