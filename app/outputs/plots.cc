#include "app/outputs/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "app/util/lang.h"
#include "app/util/parallel.h"
#include "app/util/process.h"
#include "app/util/run_dir.h"

namespace imubench {

bool writeAllanCsv(const PlotSeries& series, double odr_hz, const std::string& out_csv) {
  if (!series.allan || odr_hz <= 0 || series.allan->samples() / odr_hz < 20) return false;
  const auto points = series.allan->result(odr_hz);
  if (points.empty()) return false;
  std::ostringstream out;
  out << "tau_s,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g,acc_z_g\n";
  for (const auto& p : points) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.6g", static_cast<double>(p.m) / odr_hz);
    out << buf;
    for (double v : p.adev) {
      std::snprintf(buf, sizeof(buf), ",%.6g", v);
      out << buf;
    }
    out << "\n";
  }
  writeFile(out_csv, out.str());
  return true;
}

int estimatorFamily(const std::string& name) {
  const EstimatorInfo* e = findEstimator(name);
  return e ? static_cast<int>(e->family) : static_cast<int>(EstimatorFamily::fusion);
}

std::string estimatorColour(const std::string& name) {
  const EstimatorInfo* e = findEstimator(name);
  return e ? e->colour : "#7f7f7f";
}

namespace {

const char* kTruthStyle = "lc rgb 'black' dt (6,4) lw 2.2";

struct Plot {
  std::string png, script;      // its script after the preamble
  std::shared_ptr<Script> data;  // its curves' files (none: allan.png reads allan.csv)
};

// What every PNG of a run shares: the plotted estimators by family (each with its dash within its family), the names.
struct PlotContext {
  PlotContext(const Scenario& s_, const PlotSeries& ps_, const SimStats& st_, bool allan_)
      : s(s_), ps(ps_), st(st_), L(s_.lang), allan(allan_), has_estimates(ps_.estimate_rows >= 2), has_imu(ps_.imu_rows >= 2),
        families(3) {
    family_name[0] = tr(L, "accelerometer only", "accéléromètre seul");
    family_name[1] = tr(L, "gyroscope only", "gyromètre seul");
    family_name[2] = tr(L, "fusion", "fusion");
    angle_name[0] = tr(L, "roll", "ROULIS");
    angle_name[1] = tr(L, "pitch", "TANGAGE");
    angle_name[2] = tr(L, "yaw", "LACET");
    if (has_estimates)
      for (const auto& e : ps.estimators) families[static_cast<size_t>(estimatorFamily(e.name))].push_back(&e);
    for (int f = 0; f < 3; ++f)
      if (!families[static_cast<size_t>(f)].empty()) shown.push_back(f);
    ncol = std::max<int>(1, static_cast<int>(shown.size()));
  }
  std::string estStyle(const PlotSeries::Estimator* e) const {
    const auto& fam = families[static_cast<size_t>(estimatorFamily(e->name))];
    const int dash = static_cast<int>(std::find(fam.begin(), fam.end(), e) - fam.begin());
    return style(estimatorColour(e->name), dash);
  }
  // One PNG each (appended to `plots` when it has something to show).
  void anglesPlot(std::vector<Plot>& plots) const;
  void errorsPlot(std::vector<Plot>& plots) const;
  void rawPlot(std::vector<Plot>& plots) const;
  void ratesPlot(std::vector<Plot>& plots) const;
  void quaternionPlot(std::vector<Plot>& plots) const;
  void potsPlot(std::vector<Plot>& plots) const;
  void allanPlot(std::vector<Plot>& plots) const;
  const Scenario& s;
  const PlotSeries& ps;
  const SimStats& st;
  const Lang L;
  const bool allan, has_estimates, has_imu;
  std::vector<std::vector<const PlotSeries::Estimator*>> families;
  std::vector<int> shown;  // the families with an estimator
  int ncol = 1;
  const char* family_name[3];
  const char* angle_name[3];
  // A plot's title, "wedge_60: what it shows" ("wedge_60 : ..." in French typography).
  std::string title(const std::string& what) const { return s.name + tr(L, ": ", " : ") + what; }
};

std::string terminal(int w, int h, const std::string& file) {
  return "set terminal pngcairo size " + std::to_string(w) + "," + std::to_string(h) +
         " font 'DejaVu Sans,10' noenhanced\nset output '" + file + "'\n";
}

void PlotContext::anglesPlot(std::vector<Plot>& plots) const {
  // angles.png: a row per angle, a column per family.
  {
    auto scp = std::make_shared<Script>(".plot-angles-", ncol);
    Script& sc = *scp;
    std::ostringstream g;
    g << terminal(std::min(700 + 500 * ncol, 2000), 1100, "angles.png") << "set multiplot layout 3," << ncol
      << " title "
      << gnuplotQuoted(title(
                       (s.own_angles ? tr(L, "each estimator's own angles, as its firmware prints them (outputs.angles: own)",
                                          "les angles propres de chaque estimateur, tels que son firmware les affiche")
                                     : tr(L, "angles, course convention (R = Rz(yaw) Rx(roll) Ry(pitch))",
                                          "angles, convention du cours (R = Rz(lacet) Rx(roulis) Ry(tangage))"))))
      << "\n";
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < ncol; ++c) {
        std::vector<Curve> curves;
        std::string title = angle_name[a];
        bool any = shown.empty();
        if (!shown.empty()) {
          for (const auto* e : families[static_cast<size_t>(shown[static_cast<size_t>(c)])])
            if (a != 2 || e->has_heading) {  // gravity alone gives no yaw: not drawn as if it were one
              curves.push_back({&e->angle[static_cast<size_t>(a)].series(), e->name, estStyle(e)});
              any = true;
            }
          if (shown.size() > 1) title += std::string(" — ") + family_name[shown[static_cast<size_t>(c)]];
          if (!any)
            title += tr(L, " (no heading: gravity alone says nothing about yaw)",
                        " (pas de cap : la gravité seule ne dit rien du lacet)");
        }
        curves.push_back({&ps.truth_angle[static_cast<size_t>(a)].series(), tr(L, "truth", "vérité"), kTruthStyle});
        std::string yl = std::string(angle_name[a]) + (a == 2 && !s.own_angles ? tr(L, ", unwrapped [°]", ", déroulé [°]") : " [°]");
        PanelOptions po{false, 2.0, {}, {}, {}};
        if (a > 0 && any && !s.own_angles && !ps.undefined_spans.empty()) {  // pitch and yaw at ROULIS ±90°
          po.shade = ps.undefined_spans;
          title += tr(L, " (grey: undefined, ROULIS within 5° of ±90°)", " (gris : indéfini, ROULIS à moins de 5° de ±90°)");
        }
        panel(g, sc, curves, title, yl, po);
      }
    g << "unset multiplot\n";
    plots.push_back({"angles.png", g.str(), scp});
  }
}

void PlotContext::errorsPlot(std::vector<Plot>& plots) const {
  // errors.png: tilt per family (log); heading (wrapped) per family with a heading.
  if (has_estimates) {
    auto scp = std::make_shared<Script>(".plot-errors-", ncol);
    Script& sc = *scp;
    std::ostringstream g;
    g << terminal(std::min(700 + 500 * ncol, 2000), 900, "errors.png") << "set multiplot layout 2," << ncol << " title "
      << gnuplotQuoted(title(tr(L, "errors against the truth", "erreurs par rapport à la vérité"))) << "\n";
    for (int c = 0; c < ncol; ++c) {
      const int f = shown[static_cast<size_t>(c)];
      std::vector<Curve> curves;
      for (const auto* e : families[static_cast<size_t>(f)]) curves.push_back({&e->tilt_err, e->name, estStyle(e)});
      panel(g, sc, curves, std::string(tr(L, "tilt error", "erreur d'inclinaison")) + (ncol > 1 ? std::string(" — ") + family_name[f] : ""),
            tr(L, "tilt error [°]", "erreur d'inclinaison [°]"), {true, 1, {}, {}, {}});
    }
    for (int c = 0; c < ncol; ++c) {
      const int f = shown[static_cast<size_t>(c)];
      std::vector<Curve> curves;
      for (const auto* e : families[static_cast<size_t>(f)])
        if (e->has_heading) curves.push_back({&e->heading_err.series(), e->name, estStyle(e)});
      if (curves.empty()) {  // gravity alone gives no heading: said, not drawn
        g << "set title " << gnuplotQuoted(tr(L, "heading error", "erreur de cap")) << "\nunset logscale y\nset yrange [-1:1]\n"
          << "set ylabel " << gnuplotQuoted(tr(L, "heading error [°]", "erreur de cap [°]")) << "\n"
          << "set label 1 " << gnuplotQuoted(tr(L, "no heading: gravity alone says nothing about it",
                                                "pas de cap : la gravité seule n'en dit rien"))
          << " at graph 0.5, 0.5 center\nplot NaN notitle\nunset label 1\n";
        continue;
      }
      panel(g, sc, curves, std::string(tr(L, "heading error", "erreur de cap")) + (ncol > 1 ? std::string(" — ") + family_name[f] : ""),
            tr(L, "heading error [°]", "erreur de cap [°]"), {false, 2.0, {}, {}, {}});
    }
    g << "unset multiplot\n";
    plots.push_back({"errors.png", g.str(), scp});
  }
}

const char* const kAxisColour[3] = {"#d62728", "#2ca02c", "#1f77b4"};  // x, y, z

void PlotContext::rawPlot(std::vector<Plot>& plots) const {
  if (has_imu) {
    // raw.png: scaled to the data; the int16 limits only when a value comes within a quarter of them.
    auto scp = std::make_shared<Script>(".plot-raw-", 1);
    Script& sc = *scp;
    std::ostringstream g;
    g << terminal(1400, 900, "raw.png") << "set multiplot layout 2,1 title "
      << gnuplotQuoted(title(tr(L, "raw register values (int16) as the firmware read them",
                                         "valeurs brutes des registres (int16) lues par le firmware")))
      << "\n";
    for (int sensor = 0; sensor < 2; ++sensor) {
      std::vector<Curve> curves;
      int peak = 0;
      for (int k = 0; k < 3; ++k) {
        const size_t i = static_cast<size_t>(3 * sensor + k);
        const std::string name = tr(L, "raw ", "") + std::string(sensor ? "a" : "g") + "xyz"[k] + tr(L, "", " brut");
        curves.push_back({&ps.raw[i], name, style(kAxisColour[k], 0, 1.2)});
        peak = std::max({peak, std::abs(static_cast<int>(ps.raw_min[i])), std::abs(static_cast<int>(ps.raw_max[i]))});
      }
      PanelOptions o{false, 20, {}, {}, {}};
      if (peak > 24576) {
        o.hlines.push_back({32767, std::string("dt 2 lc rgb 'red' title ") + tr(L, "'int16 limits'", "'limites int16'")});
        o.hlines.push_back({-32768, "dt 2 lc rgb 'red' notitle"});
      }
      char yl[128];
      if (sensor == 0)
        std::snprintf(yl, sizeof(yl), "%s [LSB]  (±%g °/s)", tr(L, "gyroscope", "gyromètre"), st.gyro_fs_dps);
      else
        std::snprintf(yl, sizeof(yl), "%s [LSB]  (±%g g)", tr(L, "accelerometer", "accéléromètre"), st.accel_fs_g);
      panel(g, sc, curves, sensor ? tr(L, "accelerometer", "accéléromètre") : tr(L, "gyroscope", "gyromètre"), yl, o);
    }
    g << "unset multiplot\n";
    plots.push_back({"raw.png", g.str(), scp});
  }
}

void PlotContext::ratesPlot(std::vector<Plot>& plots) const {
  if (has_imu) {
    // rates.png: the gyro in °/s per axis, the true rate, the segment means after calibration.
    auto rsp = std::make_shared<Script>(".plot-rates-", 1);
    Script& rs = *rsp;
    std::ostringstream r;
    r << terminal(1400, 1100, "rates.png") << "set rmargin " << (L == Lang::fr ? 38 : 33) << "\nset multiplot layout 3,1 title "
      << gnuplotQuoted(title(tr(L, "angular rate: the gyroscope as the driver converted it, and the truth",
                                         "vitesse angulaire : le gyromètre converti par le pilote, et la vitesse vraie")))
      << "\n";
    const bool calibrated = s.calibration_samples > 0 && st.calibration_end_s >= 0;
    for (int k = 0; k < 3; ++k) {
      std::vector<Curve> curves = {
          {&ps.conv[static_cast<size_t>(k)], tr(L, "gyroscope (uncalibrated)", "gyromètre (non étalonné)"),
           style(kAxisColour[k], 0, 1.2)},
          {&ps.truth_rate[static_cast<size_t>(k)], tr(L, "truth", "vérité"), kTruthStyle}};
      // The segment means: a short horizontal line over each segment of at least 1 s, after the firmware's offset.
      std::ostringstream means;
      const double off = calibrated ? st.offsets_lsb[k] * ps.gyro_dps_per_lsb : 0.0;
      for (const auto& sg : ps.segments)
        if (sg.n > 0 && sg.t1 - sg.t0 >= 1) {
          char b[128];
          const double mean = sg.sum[k] / static_cast<double>(sg.n) - off;
          std::snprintf(b, sizeof(b), "%.6g %.6g\n%.6g %.6g\n\n", sg.t0, mean, sg.t1, mean);
          means << b;
        }
      char yl[64];
      std::snprintf(yl, sizeof(yl), "%s%c [°/s]", tr(L, "rate ", "vitesse "), "xyz"[k]);
      PanelOptions o{false, 2.0, {}, {}, {}};
      if (!means.str().empty()) {
        r << "$M" << k << " << EOD\n" << means.str() << "EOD\n";
        o.extra.push_back("$M" + std::to_string(k) + " using 1:2 with lines lc rgb '#555555' lw 3.5 title " +
                          gnuplotQuoted(calibrated ? tr(L, "segment mean (calibrated)", "moyenne du segment (étalonnée)")
                                                   : tr(L, "segment mean", "moyenne du segment")));
      }
      panel(r, rs, curves, std::string(tr(L, "gyroscope ", "gyromètre ")) + "xyz"[k], yl, o);
    }
    r << "unset multiplot\n";
    plots.push_back({"rates.png", r.str(), rsp});
  }
}

void PlotContext::quaternionPlot(std::vector<Plot>& plots) const {
  // quaternion.png
  {
    auto scp = std::make_shared<Script>(".plot-quaternion-", ncol);
    Script& sc = *scp;
    std::ostringstream g;
    g << terminal(std::min(700 + 500 * ncol, 2000), 1300, "quaternion.png") << "set multiplot layout 4," << ncol << " title "
      << gnuplotQuoted(title(tr(L, "attitude quaternion (body to world, w >= 0)",
                                         "quaternion d'attitude (corps vers monde, w >= 0)")))
      << "\n";
    const char* comp[4] = {"w", "x", "y", "z"};
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < ncol; ++c) {
        std::vector<Curve> curves;
        std::string title = std::string("q_") + comp[k];
        if (!shown.empty()) {
          for (const auto* e : families[static_cast<size_t>(shown[static_cast<size_t>(c)])])
            curves.push_back({&e->q[static_cast<size_t>(k)], e->name, estStyle(e)});
          if (shown.size() > 1) title += std::string(" — ") + family_name[shown[static_cast<size_t>(c)]];
        }
        curves.push_back({&ps.truth_q[static_cast<size_t>(k)], tr(L, "truth", "vérité"), kTruthStyle});
        panel(g, sc, curves, title, std::string("q_") + comp[k], {false, 0.05, {}, {}, {}});
      }
    g << "unset multiplot\n";
    plots.push_back({"quaternion.png", g.str(), scp});
  }
}

void PlotContext::potsPlot(std::vector<Plot>& plots) const {
  // pots.png (the rig): the potentiometers' "real angle" (the sketch's conversion) against the gimbals' true joints.
  if (ps.has_pots) {
    auto pp = std::make_shared<Script>(".plot-pots-", 1);
    Script& sc = *pp;
    std::ostringstream g;
    g << terminal(1400, 1100, "pots.png") << "set multiplot layout 3,1 title "
      << gnuplotQuoted(title(tr(L, "the potentiometers (the sketch's two-point conversion) against the true joints",
                                         "les potentiomètres (conversion à deux points du programme) et les angles vrais")))
      << "\n";
    for (int k = 0; k < 2; ++k) {
      std::vector<Curve> curves = {
          {&ps.pot_angle[static_cast<size_t>(k)], tr(L, "potentiometer", "potentiomètre"), "lc rgb '#d62728' dt 1 lw 1.5"},
          {&ps.joint_angle[static_cast<size_t>(k)], tr(L, "true joint", "angle vrai de l'articulation"), kTruthStyle}};
      panel(g, sc, curves, angle_name[k], std::string(angle_name[k]) + " [°]", {false, 2.0, {}, {}, {}});
    }
    std::vector<Curve> err = {
        {&ps.pot_error[0], angle_name[0], "lc rgb '#d62728' dt 1 lw 1.5"},
        {&ps.pot_error[1], angle_name[1], "lc rgb '#1f77b4' dt (12,6) lw 1.5"}};
    panel(g, sc, err, tr(L, "potentiometer - true joint", "potentiomètre − angle vrai"),
          tr(L, "error [°]", "erreur [°]"), {false, 0.5, {}, {}, {}});
    g << "unset multiplot\n";
    plots.push_back({"pots.png", g.str(), pp});
  }
}

void PlotContext::allanPlot(std::vector<Plot>& plots) const {
  if (allan) {
    std::ostringstream g;
    const double ng = s.chipError("gyro_noise_dps_rthz"), na = s.chipError("accel_noise_g_rthz");
    g << terminal(1400, 700, "allan.png") << "set datafile separator ','\nset multiplot layout 1,2 title "
      << gnuplotQuoted(title(tr(L, "Allan deviation (overlapping) with the datasheet noise density N / √τ",
                                         "écart-type d'Allan (recouvrant) et densité de bruit de la fiche technique N / √τ")))
      << "\nset logscale xy\nset xrange [*:*]\nset autoscale fix\nset offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08\n"
      << "set key inside bottom left\nset rmargin 4\nset xlabel 'τ [s]'\nset format y '%g'\n"
      << "set ylabel " << gnuplotQuoted(tr(L, "gyroscope [°/s]", "gyromètre [°/s]"))
      << "\nplot 'allan.csv' using 1:2 with linespoints title 'x', '' using 1:3 with linespoints title 'y', '' using 1:4 "
      << "with linespoints title 'z', " << ng << "/sqrt(x) with lines dt 2 lw 2 lc rgb 'black' title "
      << gnuplotQuoted(tr(L, "datasheet ", "fiche technique ") + number(L, ng * 1000, 2) + " mdps/√Hz")
      << "\nset ylabel " << gnuplotQuoted(tr(L, "accelerometer [g]", "accéléromètre [g]"))
      << "\nplot 'allan.csv' using 1:5 with linespoints title 'x', '' using 1:6 with linespoints title 'y', '' using 1:7 "
      << "with linespoints title 'z', " << na << "/sqrt(x) with lines dt 2 lw 2 lc rgb 'black' title "
      << gnuplotQuoted(tr(L, "datasheet ", "fiche technique ") + number(L, na * 1e6, 1) + " µg/√Hz")
      << "\nunset multiplot\n";
    plots.push_back({"allan.png", g.str(), nullptr});
  }
}

}  // namespace

PlotResult drawPlots(const std::string& dir, const Scenario& s, const PlotSeries& ps, const SimStats& st, bool allan) {
  PlotResult res;
  if (ps.truth_rows < 2) {
    res.warnings.push_back(tr(s.lang, "no plots: the run has ", "pas de courbes : la simulation a ") +
                           std::to_string(ps.truth_rows) +
                           tr(s.lang, " truth row(s) and a plot needs two (duration_s shorter than two physics steps)",
                              " ligne(s) de vérité et une courbe en demande deux (duration_s plus courte que deux pas "
                              "de la physique)"));
    return res;
  }
  const PlotContext c(s, ps, st, allan);
  const Lang L = s.lang;
  std::ostringstream pre;
  // French: the decimal comma on the axes too, and the empty panel's word (gnuplot.cc's panel reads NODATA).
  if (L == Lang::fr) pre << "set decimalsign ','\nNODATA = " << gnuplotQuoted("pas de données") << "\n";
  pre << "set encoding utf8\nset grid\nset key outside right top\nset xlabel " << gnuplotQuoted(tr(L, "time [s]", "temps [s]"))
      << "\nset xrange [0:" << s.duration_s << "]\nset lmargin 11\nset rmargin 22\n";
  const std::string preamble = pre.str();
  std::vector<Plot> plots;
  for (auto add : {&PlotContext::anglesPlot, &PlotContext::errorsPlot, &PlotContext::rawPlot, &PlotContext::ratesPlot,
                   &PlotContext::quaternionPlot, &PlotContext::potsPlot, &PlotContext::allanPlot})
    (c.*add)(plots);
  // One gnuplot per PNG, its script on stdin: a plot gnuplot cannot draw is a warning; the other plots and the run stay.
  // Two at a time (the run's threads are done: both cores are free), each its own files; the results in plot order.
  std::vector<std::string> errors(plots.size());
  std::vector<char> drawn(plots.size(), 0);
  parallelFor(plots.size(), 2, [&](size_t i) {
    const Plot& p = plots[i];
    if (p.data && !p.data->write(dir))
      errors[i] = "cannot write its data into " + dir;
    else
      drawn[i] = runGnuplot(dir, preamble + p.script, errors[i]);
    if (p.data) p.data->remove(dir);
    if (!drawn[i]) std::remove((dir + "/" + p.png).c_str());  // half drawn
  });
  for (size_t i = 0; i < plots.size(); ++i) {
    if (drawn[i]) {
      res.files.push_back(plots[i].png);
      continue;
    }
    if (errors[i].find("not found in PATH") != std::string::npos) {
      res.files.clear();
      res.warnings.assign(1, tr(L, "no plots: ", "pas de courbes : ") + errors[i]);
      break;
    }
    res.warnings.push_back(plots[i].png + tr(L, " not drawn: ", " non tracé : ") + errors[i]);
  }
  return res;
}

}  // namespace imubench
