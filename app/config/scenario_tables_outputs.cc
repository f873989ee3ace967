// The scenario schema's estimators and outputs sections (app/config/schema.h): the estimators run (app/config/estimators.h's
// registry) and their parameters; what the run directory holds (CSV decimation, language, plots, report, angles, video).
#include <algorithm>

#include "app/config/scenario_parse.h"

namespace imubench {

namespace {

using S = Scenario;

EstimatorSpec parseEstimator(const Ctx& c, const YAML::Node& key, const YAML::Node& params, const std::string& path) {
  const std::string name = asString(c, key, path);
  const EstimatorInfo* info = findEstimator(name);
  if (!info) {
    std::vector<std::string> names;
    for (const auto& e : estimatorCatalogue()) names.push_back(e.name);
    fail(c, key, path,
         msgText("unknown estimator '", "estimateur inconnu « ") + name +
             msgText("' (expected one of: ", " » (au choix : ") + joinNames(names) + ")");
  }
  EstimatorSpec spec = defaultSpec(*info);
  if (!params || params.IsNull()) return spec;
  const std::string pp = joinPath("estimators", name);
  requireMap(c, params, pp);
  std::vector<std::string> allowed;
  for (const auto& p : info->params) allowed.push_back(p.key);
  checkKeys(c, params, pp, allowed);
  for (const auto& p : info->params) {
    const YAML::Node v = params[p.key];
    if (!v) continue;
    const std::string kp = joinPath(pp, p.key);
    const double value = p.is_bool  ? (asBool(c, v, kp) ? 1 : 0)
                         : p.is_int ? static_cast<double>(asInteger(c, v, kp, static_cast<long long>(p.min),
                                                                    static_cast<long long>(p.max)))
                                    : asNumber(c, v, kp, p.min, p.max);
    for (auto& kv : spec.params)
      if (kv.first == p.key) kv.second = value;
  }
  return spec;
}

// estimators: a list of names (default parameters) or name -> parameters (app/config/estimators.cc's registry).
void parseEstimators(const Ctx& c, const YAML::Node& n, const std::string& path, S& s) {
  s.estimators.clear();
  // "none": no bench estimator (a student's sketch prints its own; its run's scenario.yaml says so).
  if (n.IsScalar() && n.Scalar() == "none") return void(s.estimators_none = true);
  auto add = [&](EstimatorSpec spec, const YAML::Node& at, const std::string& ip) {
    for (const auto& e : s.estimators)
      if (e.name == spec.name)
        fail(c, at, ip,
             msgText("estimator '", "l'estimateur « ") + spec.name + msgText("' listed twice", " » figure deux fois"));
    s.estimators.push_back(std::move(spec));
  };
  if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string ip = joinPath(path, std::to_string(i));
      add(parseEstimator(c, n[i], YAML::Node(), ip), n[i], ip);
    }
  } else if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string ip = joinPath(path, it->first.Scalar());
      add(parseEstimator(c, it->first, it->second, ip), it->first, ip);
    }
  } else {
    fail(c, n, path,
         msgText("expected a list of names or a mapping name -> parameters, got ",
                 "une liste de noms ou un dictionnaire nom -> paramètres est attendu, pas ") +
             describe(n));
  }
  if (s.estimators.empty()) fail(c, n, path, msgText("names no estimator", "ne nomme aucun estimateur"));
}

void emitEstimators(YAML::Emitter& e, const S& s) {
  if (s.estimators.empty()) {
    e << "none";
    return;
  }
  e << YAML::BeginMap;
  for (const auto& est : s.estimators) {
    e << YAML::Key << est.name << YAML::Value << YAML::Flow << YAML::BeginMap;
    const EstimatorInfo* info = findEstimator(est.name);
    for (size_t i = 0; i < est.params.size(); ++i) {
      e << YAML::Key << est.params[i].first << YAML::Value;
      if (info->params[i].is_bool)
        e << (est.params[i].second != 0);
      else if (info->params[i].is_int)
        e << static_cast<long long>(est.params[i].second);
      else
        e << est.params[i].second;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
}

}  // namespace

const std::vector<Field<Scenario::Video>>& videoRows() {
  using S = Scenario;
  using V = S::Video;
  static const std::vector<Field<V>> rows = {
      flag("enabled", &V::enabled, "write video.mp4 (also `video: false`)"),
      integer("width", &V::width, 16, 1920, "frame width, even (H.264 yuv420p) [px]"),
      integer("height", &V::height, 16, 1080, "frame height, even [px]"),
      integer("fps", &V::fps, 1, 120, "frames per second of simulated time: a 12 s scenario gives a 12 s video"),
      text("camera", &V::camera, "front, top (the model's cameras) or free (the three keys below)"),
      number("azimuth_deg", &V::azimuth_deg, -360, 360, "free camera: azimuth [deg]"),
      number("elevation_deg", &V::elevation_deg, -90, 90, "free camera: elevation [deg]"),
      number("distance_m", &V::distance_m, 0.01, 10, "free camera: distance to the chip [m]", true),
      flag("track", &V::track, "the free camera follows the board"),
      text("ghost", &V::ghost, "the estimator posing the translucent ghost board (none: no ghost)"),
      choice("quality", &V::quality, {"fast", "high"}, "fast: no MSAA, no shadows; high: 4x MSAA, shadows, reflections"),
  };
  return rows;
}

namespace {

// outputs.video: false, or the mapping of videoRows().
void parseVideo(const Ctx& c, const YAML::Node& v, const std::string& path, S& s) {
  if (v.IsScalar()) {
    s.video.enabled = asBool(c, v, path);
    return;
  }
  parseRows(c, videoRows(), v, path, s.video);
  // Every model has the cameras front and top (tests/test_video.cc checks the MJCF files): a typo is found here, at its key.
  if (s.video.camera != "front" && s.video.camera != "top" && s.video.camera != "free") {
    const std::vector<std::string> cams = {"front", "top", "free"};
    const std::string hint = suggestion(s.video.camera, cams);
    fail(c, v["camera"], joinPath(path, "camera"),
         msgText("unknown camera '", "caméra inconnue « ") + s.video.camera + msgText("'", " »") +
             (hint.empty() ? " " : msgText("; ", " ; ") + hint) + msgText("(expected one of: ", "(au choix : ") +
             joinNames(cams) + ")");
  }
  for (const char* key : {"width", "height"}) {
    const int px = key[0] == 'w' ? s.video.width : s.video.height;
    if (px % 2)
      fail(c, v[key] ? v[key] : v, joinPath(path, key),
           msgText("value ", "la valeur ") + std::to_string(px) +
               msgText(" is odd; frames are even (H.264 with yuv420p)",
                       " est impaire ; les images ont des dimensions paires "
                       "(H.264 en yuv420p)"));
  }
}

void emitVideo(YAML::Emitter& e, const S& s) {
  e << YAML::Flow << YAML::BeginMap;
  emitRows(e, videoRows(), s.video);
  e << YAML::EndMap;
}

// outputs.plots: true | false, or { enabled: true, estimators: [names] } choosing the estimators plotted.
void parsePlots(const Ctx& c, const YAML::Node& n, const std::string& path, S& s) {
  if (n.IsScalar()) {
    s.plots = asBool(c, n, path);
    return;
  }
  requireMap(c, n, path);
  checkKeys(c, n, path, {"enabled", "estimators"});
  if (n["enabled"]) s.plots = asBool(c, n["enabled"], joinPath(path, "enabled"));
  if (const YAML::Node l = n["estimators"]) {
    const std::string lp = joinPath(path, "estimators");
    if (!l.IsSequence())
      fail(c, l, lp,
           msgText("expected a list of estimator names, got ", "une liste de noms d'estimateurs est attendue, pas ") +
               describe(l));
    for (size_t i = 0; i < l.size(); ++i) {
      const std::string ip = joinPath(lp, std::to_string(i));
      const std::string name = asString(c, l[i], ip);
      if (!findEstimator(name))
        fail(c, l[i], ip, msgText("unknown estimator '", "estimateur inconnu « ") + name + msgText("'", " »"));
      s.plot_estimators.push_back(name);
    }
  }
}

void emitPlots(YAML::Emitter& e, const S& s) {
  if (s.plot_estimators.empty()) {
    e << s.plots;
    return;
  }
  e << YAML::Flow << YAML::BeginMap << YAML::Key << "enabled" << YAML::Value << s.plots << YAML::Key << "estimators"
    << YAML::Value << s.plot_estimators << YAML::EndMap;
}

Field<S> langRow() {
  Field<S> f = defaultDoc(
      choice("lang", &S::lang, {"en", "fr"},
             "report, HUD, plots, tables and printed summary in English or French (run --lang); default from "
             "LC_ALL / LC_MESSAGES / LANG (fr* gives fr). CSV files never change; errors follow --lang or the locale"),
      "the locale's");
  f.set_number = [](S& s, double v) {
    s.lang = static_cast<Lang>(static_cast<int>(v));
    s.lang_given = true;
  };
  return f;
}

// outputs.serial: { angles: { roll: LABEL, pitch: LABEL, yaw: LABEL, convention: ... } }.
void parseSerial(const Ctx& c, const YAML::Node& n, const std::string& path, S& s) {
  requireMap(c, n, path);
  checkKeys(c, n, path, {"angles"});
  if (!n["angles"]) return;
  const std::string ap = joinPath(path, "angles");
  const YAML::Node a = requireMap(c, n["angles"], ap);
  checkKeys(c, a, ap, {"roll", "pitch", "yaw", "convention"});
  for (auto [key, member] : {std::pair{"roll", &S::SerialAngles::roll}, std::pair{"pitch", &S::SerialAngles::pitch},
                             std::pair{"yaw", &S::SerialAngles::yaw}})
    if (a[key]) {
      s.serial_angles.*member = asString(c, a[key], joinPath(ap, key));
      const std::string& l = s.serial_angles.*member;
      if (l.empty() || l.front() == ' ' || l.back() == ' ' || l.front() == '\t' || l.back() == '\t')
        fail(c, a[key], joinPath(ap, key),
             msgText("a label as the sketch prints it, without spaces around it",
                     "une étiquette telle que le sketch l'imprime, sans espace autour"));
    }
  if (a["convention"]) {
    const std::string v = asString(c, a["convention"], joinPath(ap, "convention"));
    const std::vector<std::string> ok = {"course", "zyx", "madgwick", "choice1", "choice2", "choice3"};
    if (std::find(ok.begin(), ok.end(), v) == ok.end())
      fail(c, a["convention"], joinPath(ap, "convention"),
           msgText("unknown convention '", "convention inconnue « ") + v +
               msgText("' (expected one of: ", " » (au choix : ") + joinNames(ok) + msgText("); ", ") ; ") +
               suggestion(v, ok));
    s.serial_angles.convention = v;
  }
  if (!s.serial_angles.any())
    fail(c, a, ap,
         msgText("map at least one of roll, pitch, yaw to a printed label",
                 "associez au moins un angle parmi roll, pitch, yaw à une étiquette imprimée"));
}

void emitSerial(YAML::Emitter& e, const S& s) {
  if (!s.serial_angles.any()) {
    e << YAML::Flow << YAML::BeginMap << YAML::EndMap;
    return;
  }
  e << YAML::Flow << YAML::BeginMap << YAML::Key << "angles" << YAML::Value << YAML::BeginMap;
  for (auto [key, v] : {std::pair{"roll", &s.serial_angles.roll}, std::pair{"pitch", &s.serial_angles.pitch},
                        std::pair{"yaw", &s.serial_angles.yaw}})
    if (!v->empty()) e << YAML::Key << key << YAML::Value << *v;
  e << YAML::Key << "convention" << YAML::Value << s.serial_angles.convention << YAML::EndMap << YAML::EndMap;
}

}  // namespace

Field<S> estimatorsRow() {
  return custom<S>("estimators", "list of names, or name -> parameters; none (a sketch)",
                   "which estimators run (docs/firmware-library.md, \"Estimators\")",
                   parseEstimators, emitEstimators);
}

Field<S> outputsSection() {
  return section<S>(
      "outputs",
      {integer("truth_every", &S::truth_every, 1, 1000000, "write every Nth physics step to truth.csv"), langRow(),
       defaultDoc(custom<S>("plots", "true / false, or { enabled, estimators: [names] }",
                            "the PNGs (docs/outputs.md); `estimators` chooses those plotted (default: under angles: course the "
                            "course's, accel_tilt, gyro sums, complementary, madgwick, kalman; else all)",
                            parsePlots, emitPlots),
                  "true"),
       flag("report", &S::report, "report.md"),
       choice("angles", &S::own_angles, {"course", "own"},
              "the angles the report and plots show: the course convention, or each estimator's own"),
       custom<S>("video", "false, or a mapping", "video.mp4", parseVideo, emitVideo),
       custom<S>("serial", "{ angles: { roll, pitch, yaw: LABEL, convention } }",
                 "the sketch's printed labels scored as angles (docs/your-sketch.en.md)", parseSerial, emitSerial)},
      false, "what the run directory holds");
}

}  // namespace imubench
