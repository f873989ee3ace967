#include "app/outputs/report_html.h"

#include <nlohmann/json.hpp>

#include <deque>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "app/outputs/plots.h"
#include "app/outputs/report_page.h"
#include "app/util/lang.h"

namespace imubench {

std::string dygraphsDir() {
  const char* d = std::getenv("IMUBENCH_DYGRAPHS_DIR");
  return d && *d ? d : "/usr/share/javascript/dygraphs";
}

namespace {

// A string as a JavaScript literal safe inside <script> (no "</" that could close it).
std::string jsString(const std::string& s) {
  std::string j = nlohmann::json(s).dump();
  std::string o;
  for (size_t i = 0; i < j.size(); ++i) {
    if (j[i] == '<' && i + 1 < j.size() && j[i + 1] == '/') {
      o += "<\\/";
      ++i;
    } else {
      o += j[i];
    }
  }
  return o;
}

void num(std::ostringstream& o, float a) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.5g", static_cast<double>(a));
  o << b;
}

// One series on the shared grid (two points a column): null where empty, NaN where broken.
std::string values(const DecimatedSeries& s) {
  std::ostringstream o;
  o << "[";
  for (int c = 0; c < s.columns(); ++c) {
    float a, b;
    if (c) o << ",";
    if (!s.points(c, a, b)) {
      o << "null,null";
    } else if (std::isnan(a)) {
      o << "NaN,NaN";
    } else {
      num(o, a);
      o << ",";
      num(o, b);
    }
  }
  o << "]";
  return o.str();
}

struct JsSeries {
  std::string label, colour;
  std::string dash;  // JS array
  double width;
  int est;  // index in RUN.est, -1 for the truth and sensors
  const DecimatedSeries* s;
};

struct Chart {
  std::string title, ylabel;
  bool log = false;
  std::vector<JsSeries> series;
  std::vector<std::pair<double, double>> shade;  // time spans drawn grey (an angle undefined there)
};

// The estimators with a plotted estimate, and each one's dash pattern (the n-th of its family's).
struct PageEstimators {
  std::vector<const PlotSeries::Estimator*> est;
  std::vector<std::string> dash;
};

// dygraphs' script and style sheet as installed, without their source-map comments (no fetch from a file:// page).
bool readDygraphs(std::string& lib, std::string& libcss, std::string& error) {
  const std::string dir = dygraphsDir();
  std::ifstream js(dir + "/dygraph.min.js"), css(dir + "/dygraph.min.css");
  if (!js || !css) {
    error = "report.html not written: " + dir + "/dygraph.min.js not found (install libjs-dygraphs)";
    return false;
  }
  std::stringstream jsb, cssb;
  jsb << js.rdbuf();
  cssb << css.rdbuf();
  lib = jsb.str();
  libcss = cssb.str();
  for (std::string* t : {&lib, &libcss}) {  // no source-map fetch from a file:// page
    const size_t p = t->find("\n//# sourceMappingURL=");
    if (p != std::string::npos) t->erase(p);
    const size_t q = t->find("/*# sourceMappingURL=");
    if (q != std::string::npos) t->erase(q);
  }
  if (lib.find("</script") != std::string::npos) {
    error = "report.html not written: " + dir + "/dygraph.min.js holds '</script'";
    return false;
  }
  return true;
}

PageEstimators pageEstimators(const PlotSeries& ps) {
  PageEstimators pe;
  if (ps.estimate_rows >= 1)
    for (const auto& e : ps.estimators) pe.est.push_back(&e);
  const char* kDash[] = {"[]", "[10,5]", "[10,4,3,4]", "[4,4]", "[10,3,3,3,3,3]"};
  int family_pos[3] = {0, 0, 0};
  for (const auto* e : pe.est) pe.dash.push_back(kDash[family_pos[estimatorFamily(e->name)]++ % 5]);
  return pe;
}

// The angles (each estimator's and the truth), the tilt error and the heading error.
void angleCharts(Lang L, const PlotSeries& ps, const PageEstimators& pe, std::vector<Chart>& charts) {
  const auto& est = pe.est;
  const auto& est_dash = pe.dash;
  const std::string truth = tr(L, "truth", "vérité");
  const char* angle_name[3] = {tr(L, "roll", "ROULIS"), tr(L, "pitch", "TANGAGE"), tr(L, "yaw", "LACET")};
  for (int a = 0; a < 3; ++a) {
    Chart c{angle_name[a], std::string(angle_name[a]) + (a == 2 && !ps.own_view ? tr(L, ", unwrapped [°]", ", déroulé [°]") : " [°]"), false, {}, {}};
    for (size_t k = 0; k < est.size(); ++k)
      if (a != 2 || est[k]->has_heading)
        c.series.push_back({est[k]->name, estimatorColour(est[k]->name), est_dash[k], 1.4, static_cast<int>(k),
                            &est[k]->angle[static_cast<size_t>(a)].series()});
    c.series.push_back({truth, "#000000", "[6,4]", 2.2, -1, &ps.truth_angle[static_cast<size_t>(a)].series()});
    if (a > 0 && !ps.own_view && !ps.undefined_spans.empty()) {  // pitch and yaw at ROULIS ±90°
      c.shade = ps.undefined_spans;
      c.title += tr(L, " (grey: undefined, ROULIS within 5° of ±90°)", " (gris : indéfini, ROULIS à moins de 5° de ±90°)");
    }
    charts.push_back(c);
  }
  if (!est.empty()) {
    Chart tilt{tr(L, "tilt error", "erreur d'inclinaison"), tr(L, "tilt error [°]", "erreur d'inclinaison [°]"), true, {}, {}};
    Chart head{tr(L, "heading error (estimators with a heading)", "erreur de cap (estimateurs qui ont un cap)"),
               tr(L, "heading error [°]", "erreur de cap [°]"), false, {}, {}};
    for (size_t k = 0; k < est.size(); ++k) {
      tilt.series.push_back({est[k]->name, estimatorColour(est[k]->name), est_dash[k], 1.4, static_cast<int>(k), &est[k]->tilt_err});
      if (est[k]->has_heading)
        head.series.push_back({est[k]->name, estimatorColour(est[k]->name), est_dash[k], 1.4, static_cast<int>(k),
                               &est[k]->heading_err.series()});
    }
    charts.push_back(tilt);
    if (!head.series.empty()) charts.push_back(head);
  }
}

// The gyroscope and the accelerometer as converted, and their raw registers.
void sensorCharts(Lang L, const PlotSeries& ps, std::vector<Chart>& charts) {
  const std::string truth = tr(L, "truth", "vérité");
  const char* axis_colour[3] = {"#d62728", "#2ca02c", "#1f77b4"};
  if (ps.imu_rows >= 1) {
    Chart rate{tr(L, "gyroscope as converted by the driver (uncalibrated), and the true rate",
                  "gyromètre converti par le pilote (non étalonné), et la vitesse vraie"),
               tr(L, "rate [°/s]", "vitesse [°/s]"), false, {}, {}};
    for (int k = 0; k < 3; ++k) rate.series.push_back({std::string("g") + "xyz"[k], axis_colour[k], "[]", 1.2, -1, &ps.conv[static_cast<size_t>(k)]});
    for (int k = 0; k < 3; ++k)
      rate.series.push_back({truth + " " + "xyz"[k], axis_colour[k], "[6,4]", 2.0, -1, &ps.truth_rate[static_cast<size_t>(k)]});
    charts.push_back(rate);
    Chart acc{tr(L, "accelerometer as converted by the driver", "accéléromètre converti par le pilote"),
              tr(L, "specific force [g]", "force spécifique [g]"), false, {}, {}};
    for (int k = 0; k < 3; ++k) acc.series.push_back({std::string("a") + "xyz"[k], axis_colour[k], "[]", 1.2, -1, &ps.conv[static_cast<size_t>(3 + k)]});
    charts.push_back(acc);
    for (int sensor = 0; sensor < 2; ++sensor) {
      Chart raw{sensor ? tr(L, "accelerometer: raw registers (int16)", "accéléromètre : registres bruts (int16)")
                       : tr(L, "gyroscope: raw registers (int16)", "gyromètre : registres bruts (int16)"),
                "LSB", false, {}, {}};
      for (int k = 0; k < 3; ++k)  // "raw gx", "gx brut"
        raw.series.push_back({tr(L, "raw ", "") + std::string(sensor ? "a" : "g") + "xyz"[k] + tr(L, "", " brut"),
                              axis_colour[k], "[]", 1.2, -1, &ps.raw[static_cast<size_t>(3 * sensor + k)]});
      charts.push_back(raw);
    }
  }
}

// The quaternion's four components, each estimator's and the truth.
void quaternionCharts(Lang L, const PlotSeries& ps, const PageEstimators& pe, std::vector<Chart>& charts) {
  const auto& est = pe.est;
  const auto& est_dash = pe.dash;
  const std::string truth = tr(L, "truth", "vérité");
  for (int k = 0; k < 4; ++k) {
    Chart q{std::string(tr(L, "quaternion ", "quaternion ")) + "q_" + "wxyz"[k], std::string("q_") + "wxyz"[k], false, {}, {}};
    for (size_t e = 0; e < est.size(); ++e)
      q.series.push_back({est[e]->name, estimatorColour(est[e]->name), est_dash[e], 1.4, static_cast<int>(e),
                          &est[e]->q[static_cast<size_t>(k)]});
    q.series.push_back({truth, "#000000", "[6,4]", 2.2, -1, &ps.truth_q[static_cast<size_t>(k)]});
    charts.push_back(q);
  }
}

// A student's sketch: each mapped angle as printed against the truth in the mapping's convention, at the instants of
// its lines, on the page's time grid (`store` owns the series).
void sketchCharts(Lang L, const Scenario& s, const PlotSeries& ps, const SketchScore& sc,
                  std::deque<DecimatedSeries>& store, std::vector<Chart>& charts) {
  const int cols = ps.truth_angle[0].series().columns();
  for (const auto& a : sc.angles) {
    const char* name = a.axis == "roll" ? tr(L, "roll", "roulis") : a.axis == "pitch" ? tr(L, "pitch", "tangage")
                                                                                      : tr(L, "yaw", "lacet");
    DecimatedSeries& printed = store.emplace_back(s.duration_s, cols);
    DecimatedSeries& truth = store.emplace_back(s.duration_s, cols);
    for (size_t k = 0; k < a.t.size(); ++k) {
      printed.add(a.t[k], a.printed[k]);
      truth.add(a.t[k], a.truth[k]);
    }
    Chart c{std::string(tr(L, "your sketch: ", "votre programme : ")) + name + " (" + a.label + ", " + sc.convention + ")",
            tr(L, "angle [deg]", "angle [°]"), false, {}, {}};
    c.series.push_back({tr(L, "printed: ", "affiché : ") + a.label, "#d62728", "[]", 1.6, -1, &printed});
    c.series.push_back({std::string(tr(L, "truth (", "vérité (")) + sc.convention + ")", "#000000", "[6,4]", 2.2, -1, &truth});
    charts.push_back(c);
  }
}

// RUN.serial and RUN.lcd: the lines the sketch printed (the first kPaneLines) and the LCD's states, with their times.
constexpr size_t kPaneLines = 20000;
std::string pilData(const SimStats& st) {
  std::ostringstream d;
  d << "RUN.serial=[";
  const size_t n = std::min(st.serial_lines.size(), kPaneLines);
  for (size_t k = 0; k < n; ++k) {
    char b[32];
    std::snprintf(b, sizeof(b), "%s[%.6f,", k ? "," : "", st.serial_lines[k].t);
    d << b << jsString(st.serial_lines[k].text) << "]";
  }
  d << "];\nRUN.serialMore=" << (st.serial_lines.size() - n) << ";\nRUN.lcd=[";
  for (size_t k = 0; k < st.lcd_states.size(); ++k) {
    const auto& l = st.lcd_states[k];
    char b[32];
    std::snprintf(b, sizeof(b), "%s[%.6f,", k ? "," : "", l.t);
    d << b << jsString(l.line0) << "," << jsString(l.line1) << "," << l.r << "," << l.g << "," << l.b << "]";
  }
  d << "];\n";
  return d.str();
}

// RUN: the data (the time grid, the estimators, every chart's series).
std::string runData(const Scenario& s, const PlotSeries& ps, bool has_video, const PageEstimators& pe,
                    const std::vector<Chart>& charts) {
  const Lang L = s.lang;
  const auto& est = pe.est;
  std::ostringstream d;
  d << "var RUN={duration:" << s.duration_s << ",fps:" << s.video.fps << ",video:" << (has_video ? "true" : "false")
    << ",xlabel:" << jsString(tr(L, "time [s]", "temps [s]")) << ",comma:" << (L == Lang::fr ? "true" : "false")
    << ",t:[";
  const DecimatedSeries& grid = ps.truth_angle[0].series();
  for (int c = 0; c < grid.columns(); ++c) {
    char b[48];
    std::snprintf(b, sizeof(b), "%s%.7g,%.7g", c ? "," : "", grid.columnTime(c, 0), grid.columnTime(c, 1));
    d << b;
  }
  d << "],est:[";
  for (size_t k = 0; k < est.size(); ++k)
    d << (k ? "," : "") << "{name:" << jsString(est[k]->name) << ",heading:" << (est[k]->has_heading ? "true" : "false") << "}";
  d << "],charts:[";
  for (size_t c = 0; c < charts.size(); ++c) {
    d << (c ? ",\n" : "\n") << "{title:" << jsString(charts[c].title) << ",ylabel:" << jsString(charts[c].ylabel)
      << ",log:" << (charts[c].log ? "true" : "false") << ",shade:[";
    for (size_t k = 0; k < charts[c].shade.size(); ++k)
      d << (k ? "," : "") << "[" << charts[c].shade[k].first << "," << charts[c].shade[k].second << "]";
    d << "],series:[";
    for (size_t j = 0; j < charts[c].series.size(); ++j) {
      const JsSeries& sr = charts[c].series[j];
      d << (j ? ",\n" : "\n") << "{label:" << jsString(sr.label) << ",colour:'" << sr.colour << "',dash:" << sr.dash
        << ",width:" << sr.width << ",est:" << sr.est << ",v:" << values(*sr.s) << "}";
    }
    d << "]}";
  }
  d << "]};\n";
  return d.str();
}

// Above the plots: the video, a checkbox per estimator, the help.
void pageTop(Lang L, bool has_video, const PageEstimators& pe, std::ostringstream& h) {
  const auto& est = pe.est;
  h << "<div id=\"top\">\n";
  if (has_video)
    h << "<video id=\"video\" src=\"video.mp4\" controls preload=\"metadata\" muted></video>\n";
  h << "<div><h2 style=\"margin-top:0\">" << tr(L, "Estimators shown", "Estimateurs affichés") << "</h2><div id=\"toggles\">\n";
  for (size_t k = 0; k < est.size(); ++k)
    h << "<label><input type=\"checkbox\" id=\"e" << k << "\" checked><span class=\"sw\" style=\"border-color:"
      << estimatorColour(est[k]->name) << "\"></span>" << htmlEscape(est[k]->name) << "</label>\n";
  if (est.empty())
    h << "<p>" << tr(L, "No estimator of the bench's in this run (a student's sketch prints its own: below).",
                     "Aucun estimateur du banc dans cette exécution (le programme d'un élève affiche les siens : ci-dessous).")
      << "</p>\n";
  h << "</div><p class=\"help\">"
    << tr(L, "Drag to zoom (every plot follows), shift-drag to pan, double-click to reset. The values under the cursor "
             "are listed beside each plot. Click a plot to move the video there; the red line follows the video.",
          "Glisser pour zoomer (toutes les courbes suivent), Maj+glisser pour déplacer, double-clic pour revenir. Les "
          "valeurs sous le curseur s'affichent à côté de chaque courbe. Un clic sur une courbe y place la vidéo ; la "
          "ligne rouge suit la vidéo.")
    << "</p></div>\n</div>\n";
}

// Beside the video: the serial monitor and the LCD as the sketch left them at the cursor's time.
void pilPanes(Lang L, const SimStats& st, std::ostringstream& h) {
  h << "<div id=\"pil\"><div><h2>" << tr(L, "Serial monitor", "Moniteur série") << "</h2><pre id=\"serial\"></pre><p class=\"help\">"
    << tr(L, "The lines the sketch had printed at the video's time (or where you clicked a plot); all of them in "
             "serial.txt, their values in serial.csv.",
          "Les lignes que le programme avait affichées à l'instant de la vidéo (ou là où vous avez cliqué une courbe) ; "
          "toutes dans serial.txt, leurs valeurs dans serial.csv.")
    << "</p></div>\n";
  if (!st.lcd_states.empty())
    h << "<div><h2>" << tr(L, "LCD", "Écran LCD") << "</h2><pre id=\"lcd\"></pre></div>\n";
  h << "</div>\n";
}

}  // namespace

bool reportHtml(const Scenario& s, const PlotSeries& ps, const ReportHtmlInputs& in, std::string& html,
                std::string& error) {
  std::string lib, libcss;
  if (!readDygraphs(lib, libcss, error)) return false;
  const Lang L = s.lang;
  const PageEstimators pe = pageEstimators(ps);
  std::vector<Chart> charts;
  angleCharts(L, ps, pe, charts);
  sensorCharts(L, ps, charts);
  quaternionCharts(L, ps, pe, charts);
  std::deque<DecimatedSeries> sketch_series;
  if (in.sketch && in.sketch->mapped) {  // first: they are what a student's run is about
    std::vector<Chart> own;
    sketchCharts(L, s, ps, *in.sketch, sketch_series, own);
    charts.insert(charts.begin(), own.begin(), own.end());
  }
  // The page: report.md's summary, the video and the plots, report.md's sections, the scenario, the scripts.
  std::string head_md = in.report_md, rest_md;
  const size_t sec = in.report_md.find("\n## ");
  if (sec != std::string::npos) {
    head_md = in.report_md.substr(0, sec + 1);
    rest_md = in.report_md.substr(sec + 1);
  }
  std::ostringstream h;
  // Content-Security-Policy: only the page's own three scripts run (their nonce; the same bytes for the same run), so an
  // inline event handler or a javascript: URL that text could smuggle in does nothing; no network, no forms.
  uint64_t fnv = 1469598103934665603ull;
  for (unsigned char c : in.scenario_yaml + in.report_md) fnv = (fnv ^ c) * 1099511628211ull;
  char nonce[17];
  std::snprintf(nonce, sizeof(nonce), "%016llx", static_cast<unsigned long long>(fnv));
  h << "<!DOCTYPE html>\n<html lang=\"" << langName(L) << "\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'nonce-" << nonce
    << "'; style-src 'unsafe-inline'; img-src 'self' data:; media-src 'self'; base-uri 'none'; form-action 'none'\">\n"
    << "<title>" << htmlEscape(s.name) << " — imubench</title>\n<style>" << libcss << "</style>\n<style>"
    << report_page::kStyle << "</style>\n</head>\n<body>\n";
  h << markdownToHtml(head_md);
  pageTop(L, in.has_video, pe, h);
  if (in.pil) pilPanes(L, *in.pil, h);
  h << "<h2>" << tr(L, "Plots", "Courbes") << "</h2>\n";
  for (size_t c = 0; c < charts.size(); ++c)
    h << "<div class=\"chart\"><div class=\"plot\" id=\"c" << c << "\"></div><div class=\"legend\" id=\"l" << c
      << "\"></div></div>\n";
  h << markdownToHtml(rest_md);
  for (const auto& md : in.extra_sections_md) h << markdownToHtml(md);
  h << "<h2>" << tr(L, "Scenario (as resolved)", "Scénario (tel que résolu)") << "</h2>\n<details><summary>scenario.yaml</summary><pre>"
    << htmlEscape(in.scenario_yaml) << "</pre></details>\n<pre id=\"selftest\"></pre>\n";
  const std::string open = std::string("<script nonce=\"") + nonce + "\">";
  h << open << lib << "</script>\n" << open << "\n" << runData(s, ps, in.has_video, pe, charts)
    << (in.pil ? pilData(*in.pil) : std::string("RUN.serial=null;RUN.lcd=null;\n")) << "</script>\n" << open
    << report_page::kScript << "</script>\n</body>\n</html>\n";
  html = h.str();
  return true;
}

std::string indexHtml(Lang lang, const std::string& title, const std::string& intro_md, const std::string& table_md,
                      const std::vector<std::pair<std::string, std::string>>& links) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"" << langName(lang) << "\">\n<head>\n<meta charset=\"utf-8\">\n"
    << report_page::kNoScriptCsp << "<title>" << htmlEscape(title)
    << "</title>\n<style>" << report_page::kStyle << "</style>\n</head>\n<body>\n<h1>" << htmlEscape(title) << "</h1>\n"
    << markdownToHtml(intro_md) << markdownToHtml(table_md);
  if (!links.empty()) {
    h << "<h2>" << tr(lang, "Runs", "Liens") << "</h2>\n<ul>\n";
    for (const auto& l : links) h << "<li><a href=\"" << htmlEscape(l.second) << "\">" << htmlEscape(l.first) << "</a></li>\n";
    h << "</ul>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace imubench
