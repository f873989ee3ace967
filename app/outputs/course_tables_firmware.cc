// The course's tables of what the firmware and the rig measured: the calibration (§6.4), the gyro sensitivity (§6.2.2),
// the loop rate (§9.4.1, §10.3) and the complementary filter's alpha (§11.3.1), the potentiometers (§10.2), and every
// estimator's own angles (§8, §10.4, §11.4).
#include <cmath>
#include <cstdint>
#include <string>

#include "app/outputs/course_tables.h"
#include "app/pipeline/firmware_loop.h"
#include "estimators/lsm6ds3_driver.h"
#include "estimators/rig_pots.h"
#include "sim/attitude.h"

namespace imubench {

namespace {

// The sensitivities the driver converts with (the written CTRL2_G / CTRL1_XL, or firmware.gyro_sensitivity_mdps_lsb).
void driverSensitivities(const Scenario& s, float& gyro_sens, float& accel_sens, uint8_t& ctrl2, uint8_t& ctrl1) {
  const Lsm6ds3Settings d = firmwareSettings(s);
  ctrl2 = d.ctrl2_g;
  ctrl1 = d.ctrl1_xl;
  gyro_sens = s.gyro_sensitivity_mdps_lsb > 0 ? static_cast<float>(s.gyro_sensitivity_mdps_lsb * 1e-3)
                                              : lsm6ds3GyroSensitivity(ctrl2);
  accel_sens = lsm6ds3AccelSensitivity(ctrl1);
}

// How an estimator's own angles are parameterised (the own-angles table).
std::string ownParameterisation(Lang l, const EstimatorSpec& e) {
  const std::string& n = e.name;
  if (n == "accel_tilt") return accelTiltChoiceName(l, static_cast<int>(e.param("choice")));
  if (n == "gyro_naive" || n == "gyro_euler") {
    const bool wrap = e.param("wrap") != 0;
    const std::string base = n == "gyro_naive" ? tr(l, "per-axis sums (§9.3)", "sommes par axe (§9.3)")
                                               : tr(l, "Euler-rate sums (§9.5.3)", "sommes des vitesses d'Euler (§9.5.3)");
    return base + ", " + (wrap ? tr(l, "wrapped to ±180° (§10.4)", "modulées à ±180° (§10.4)")
                               : tr(l, "not wrapped (§10.4)", "non modulées (§10.4)"));
  }
  const EstimatorInfo* info = findEstimator(n);
  if (info && info->own_angles_en) return tr(l, info->own_angles_en, info->own_angles_fr);
  return tr(l, "its quaternion in the course convention (no conversion of its own)",
            "son quaternion dans la convention du cours (pas de conversion propre)");
}

}  // namespace

// calibration (§6.4)
void CourseTables::calibrationTable(const SimStats& st, std::vector<CourseTableData>& out) const {
  [[maybe_unused]] const auto [l, own, calibrated, view] = viewOf();
  float gyro_sens = 0, accel_sens = 0;
  uint8_t ctrl2 = 0, ctrl1 = 0;
  driverSensitivities(s_, gyro_sens, accel_sens, ctrl2, ctrl1);
  if (calibrated && s_.firmware_mode != FirmwareMode::pil) {
    CourseTableData t;
    t.id = "calibration";
    t.title = tr(l, "Calibration (étalonnage, §6.4)", "Étalonnage (§6.4)");
    t.header = {tr(l, "axis", "axe"), tr(l, "offset [LSB]", "offset [LSB]"), tr(l, "offset", "offset"),
                tr(l, "unit", "unité"), tr(l, "status", "état")};
    t.col_ids = {"axis", "offset_lsb", "offset", "unit", "status"};
    const char* names[6] = {"Gx", "Gy", "Gz", "Ax", "Ay", "Az"};
    const bool done = st.calibration_end_s >= 0;
    for (int k = 0; k < 6; ++k) {
      const bool acc = k >= 3;
      std::vector<TableCell> row = {TableCell::txt(names[k])};
      if (!done) {
        row.push_back(TableCell::none());
        row.push_back(TableCell::none());
        row.push_back(TableCell::txt(acc ? "mg" : "°/s"));
        row.push_back(TableCell::txt(tr(l, "not finished", "non terminé")));
      } else if (acc && !s_.calibrate_accel) {
        row.push_back(TableCell::none(tr(l, "none", "aucun")));
        row.push_back(TableCell::none(tr(l, "none", "aucun")));
        row.push_back(TableCell::txt("mg"));
        row.push_back(TableCell::txt(tr(l, "not calibrated (firmware.calibrate_accel: false)",
                                        "non étalonné (firmware.calibrate_accel: false)")));
      } else {
        const double lsb = st.offsets_lsb[k];
        row.push_back(TableCell::num(lsb, 2));
        row.push_back(TableCell::num(acc ? lsb * accel_sens * 1e3 : lsb * gyro_sens, acc ? 2 : 4));
        row.push_back(TableCell::txt(acc ? "mg" : "°/s"));
        row.push_back(TableCell::txt(k == 5 ? tr(l, "mean − 1 g (Z rectified to +1 g)", "moyenne − 1 g (Z rectifié à +1 g)")
                                            : tr(l, "mean at rest", "moyenne au repos")));
      }
      t.rows.push_back(row);
      t.row_ids.push_back(names[k]);
    }
    t.note = std::to_string(s_.calibration_samples) +
             tr(l, " samples averaged at rest at the start (the course's etalonnage(), which takes 1000; "
                   "firmware.calibration_samples sets it here), done at t = ",
                " échantillons moyennés au repos au démarrage (la fonction etalonnage() du cours, qui en prend 1000 ; "
                "firmware.calibration_samples le règle ici), terminé à t = ") +
             (done ? number(l, st.calibration_end_s, 3) + " s" : std::string("—")) +
             tr(l, ". Physical units: offset × the driver's sensitivity. Real value = (raw − offset) × sensitivity.",
                ". Unités physiques : offset × la sensibilité du pilote. Valeur réelle = (brute − offset) × sensibilité.");
    out.push_back(t);
  }
}

// the sensitivity lesson (§6.2.2)
void CourseTables::sensitivityTable(const SimStats& st, std::vector<CourseTableData>& out) const {
  float gyro_sens = 0, accel_sens = 0;
  uint8_t ctrl2 = 0, ctrl1 = 0;
  driverSensitivities(s_, gyro_sens, accel_sens, ctrl2, ctrl1);
  [[maybe_unused]] const auto [l, own, calibrated, view] = viewOf();
  {
    CourseTableData t;
    t.id = "sensitivity";
    t.title = tr(l, "Gyro sensitivity (§6.2.2)", "Sensibilité du gyromètre (§6.2.2)");
    const double fs = st.gyro_fs_dps > 0 ? st.gyro_fs_dps : 2000;
    const double datasheet = lsm6ds3GyroSensitivity(ctrl2) * 1e3, computed = 2 * fs / 65536.0 * 1e3,
                 used = gyro_sens * 1e3;
    t.header = {tr(l, "sensitivity", "sensibilité"), "[mdps/LSB]", tr(l, "× datasheet", "× fiche technique")};
    t.rows.push_back({TableCell::txt(tr(l, "datasheet (table 3, full scale written)", "fiche technique (table 3, pleine échelle écrite)")),
                      TableCell::num(datasheet, 3), TableCell::num(1.0, 4)});
    t.rows.push_back({TableCell::txt(tr(l, "\"computed\" 2 × FS / 2^16", "« calculée » 2 × PE / 2^16")),
                      TableCell::num(computed, 3), TableCell::num(computed / datasheet, 4)});
    t.rows.push_back({TableCell::txt(tr(l, "used by the driver (firmware.gyro_sensitivity_mdps_lsb)",
                                        "utilisée par le pilote (firmware.gyro_sensitivity_mdps_lsb)")),
                      TableCell::num(used, 3), TableCell::num(used / datasheet, 4)});
    // What it did: the largest turn of the run, gyro against truth.
    double best = 0, ratio = NAN;
    for (const auto& g : segments_)
      for (int k = 0; k < 3; ++k)
        if (std::fabs(g.turned_true[k]) > std::max(best, 10.0) && g.turned_complete && g.last_gyro_t >= 0) {
          best = std::fabs(g.turned_true[k]);
          ratio = g.turned_gyro[k] / g.turned_true[k];
        }
    if (std::isfinite(ratio))
      t.rows.push_back({TableCell::txt(tr(l, "measured: gyro angle / true angle (largest turn)",
                                          "mesurée : angle du gyromètre / angle vrai (plus grande rotation)")),
                        TableCell::none(), TableCell::num(ratio, 4)});
    t.note = std::string(tr(l, "The chip's full scale: ±", "Pleine échelle de la puce : ±")) + number(l, fs, 0) +
             tr(l, " °/s. Every gyro rate and every integrated angle scales with the sensitivity used: with the "
                   "\"computed\" one a turn reads ",
                " °/s. Chaque vitesse et chaque angle intégré du gyromètre suit la sensibilité utilisée : avec la "
                "« calculée », un tour se lit ") +
             number(l, computed / datasheet, 4) +
             tr(l, " × its true angle (set `firmware.gyro_sensitivity_mdps_lsb` to try it).",
                " × son angle vrai (essayer avec `firmware.gyro_sensitivity_mdps_lsb`).");
    out.push_back(t);
  }
}

// the complementary filter's alpha (§11.3.1) and the loop rate (§9.4.1, §10.3)
void CourseTables::loopRateTables(const SimStats& st, std::vector<CourseTableData>& out) const {
  [[maybe_unused]] const auto [l, own, calibrated, view] = viewOf();
  // The loop's passes: the bench's firmware loop gives a row each; a sketch on the emulated AVR prints only some of its
  // passes, so there the passes are the chip's reads (SimStats' pil_*), as its "PIL" section measures them.
  const bool pil = st.pil && st.pil_passes > 1;
  const double passes = pil ? static_cast<double>(st.pil_passes) : static_cast<double>(n_est_);
  const double mean_period =
      pil ? st.pil_period_s : n_est_ > 1 ? (last_est_t_ - first_est_t_) / static_cast<double>(n_est_ - 1) : NAN;
  const double shortest = pil ? st.pil_period_min_s : n_est_ > 1 ? min_period_ : NAN;
  const double longest = pil ? st.pil_period_max_s : n_est_ > 1 ? max_period_ : NAN;
  {
    CourseTableData t;
    t.id = "loop_rate";
    t.title = tr(l, "Loop rate (fréquence d'échantillonnage f_ech, §9.4.1, §10.3)",
                 "Fréquence d'échantillonnage f_ech de la boucle (§9.4.1, §10.3)");
    t.header = {tr(l, "f_ech set [Hz]", "f_ech réglée [Hz]"), tr(l, "clock", "horloge"), tr(l, "passes", "passages"),
                tr(l, "mean period [ms]", "période moyenne [ms]"), tr(l, "shortest [ms]", "plus courte [ms]"),
                tr(l, "longest [ms]", "plus longue [ms]"), tr(l, "f_ech measured [Hz]", "f_ech mesurée [Hz]")};
    t.rows.push_back({TableCell::num(s_.loop_hz, 1), TableCell::txt(loopClockName(s_.clock)), TableCell::num(passes, 0),
                      TableCell::num(mean_period * 1e3, 4), TableCell::num(shortest * 1e3, 3),
                      TableCell::num(longest * 1e3, 3), TableCell::num(1.0 / mean_period, 3)});
    t.note = std::string(pil ? tr(l, "From the instants the sketch on the emulated ATmega328p read the chip (every pass, "
                                     "not only the printed ones): ",
                                  "D'après les instants où le programme sur l'ATmega328p émulé a lu la puce (chaque "
                                  "passage, pas seulement ceux affichés) : ")
                         : calibrated ? tr(l, "From the instants of the firmware's estimator passes once calibrated: ",
                                           "D'après les instants des passages des estimateurs une fois étalonnés : ")
                                      : tr(l, "From the instants of the firmware's estimator passes: ",
                                           "D'après les instants des passages des estimateurs : ")) +
             tr(l, "the sketch's `if (millis() - t0 >= 1000 / f_ech)` (integer ms) cannot keep every f_ech.",
                "le test `if (millis() - t0 >= 1000 / f_ech)` du programme compte en millisecondes entières : il ne peut pas "
                "respecter exactement n'importe quelle f_ech (la période est un nombre entier de ms).");
    out.push_back(t);
  }
  {
    CourseTableData t;
    t.id = "alpha";
    t.title = tr(l, "The complementary filter's α (§11.3.1)", "Le coefficient α du filtre complémentaire (§11.3.1)");
    t.header = {tr(l, "case", "cas"), "f_ech [Hz]", "f_c [Hz]", "τ = 1/(2π f_c) [s]", "Δt = 1/f_ech [s]",
                "α = f_ech/(f_ech + 2π f_c)"};
    auto alphaRow = [&](const std::string& label, double fech, double fc) {
      const double tau = 1 / (2 * kPi * fc), dt = 1 / fech;
      t.rows.push_back({TableCell::txt(label), TableCell::num(fech, 2), TableCell::num(fc, 3), TableCell::num(tau, 4),
                        TableCell::num(dt, 5), TableCell::num(fech / (fech + 2 * kPi * fc), 4)});
    };
    alphaRow(tr(l, "course example 1", "exemple 1 du cours"), 50, 0.5);
    alphaRow(tr(l, "course example 2", "exemple 2 du cours"), 250, 0.5);
    for (const auto& e : s_.estimators) {
      if (e.name != "complementary") continue;
      const double fc = e.param("cutoff_hz"), fixed = e.param("alpha");
      if (fixed > 0) {
        t.rows.push_back({TableCell::txt(tr(l, "this run: fixed alpha", "cette simulation : α fixé")), TableCell::num(s_.loop_hz, 2),
                          TableCell::none(), TableCell::none(), TableCell::num(1 / s_.loop_hz, 5), TableCell::num(fixed, 4)});
        continue;
      }
      alphaRow(tr(l, "this run: f_ech set", "cette simulation : f_ech réglée"), s_.loop_hz, fc);
      if (std::isfinite(mean_period)) alphaRow(tr(l, "this run: f_ech measured", "cette simulation : f_ech mesurée"), 1 / mean_period, fc);
    }
    t.note = tr(l, "α = τ / (τ + Δt): the firmware computes it at every pass from the measured Δt "
                   "(`complementaryAlpha`). The course rounds its examples to 0.94 and 0.987.",
                "α = τ / (τ + Δt) : le firmware le calcule à chaque passage avec le Δt mesuré (`complementaryAlpha`). "
                "Le cours arrondit ses exemples à 0,94 et 0,987.");
    out.push_back(t);
  }
}

// the potentiometers: the rig's "real angle" (§10.2)
void CourseTables::potentiometerTable(const SimStats&, std::vector<CourseTableData>& out) const {
  [[maybe_unused]] const auto [l, own, calibrated, view] = viewOf();
  if (pot_n_ > 0) {
    CourseTableData t;
    t.id = "potentiometers";
    t.title = tr(l, "The potentiometers as the rig's \"real angle\" (§10.2)",
                 "Les potentiomètres, angle « réel » du support (§10.2)");
    t.header = {tr(l, "angle", "angle"), tr(l, "conversion (counts at −90°, +90°)", "conversion (points à −90°, +90°)"),
                tr(l, "mean error [°]", "erreur moyenne [°]"), tr(l, "RMS error [°]", "erreur RMS [°]"),
                tr(l, "max abs. error [°]", "erreur max en valeur absolue [°]")};
    const char* names[2] = {"ROULIS (A0)", "TANGAGE (A1)"};
    const std::string points[2] = {
        std::to_string(RIG_POT_ROLL_AT_MINUS_90) + " / " + std::to_string(RIG_POT_ROLL_AT_PLUS_90),
        std::to_string(RIG_POT_PITCH_AT_MINUS_90) + " / " + std::to_string(RIG_POT_PITCH_AT_PLUS_90)};
    for (int k = 0; k < 2; ++k)
      t.rows.push_back({TableCell::txt(names[k]), TableCell::txt(points[k]), TableCell::num(pot_sum_[k] / pot_n_, 2),
                        TableCell::num(std::sqrt(pot_sum2_[k] / pot_n_), 2), TableCell::num(pot_max_[k], 2)});
    t.note = tr(l, "imu.csv's pot_roll_deg, pot_pitch_deg: the rig sketch's conversion (one straight line through "
                   "its two calibration points, estimators/rig_pots.h) of every ADC reading, against the gimbals' true joint "
                   "angles at the same instant. The pots are offset and non-linear: the \"real angle\" has its own error.",
                "Colonnes pot_roll_deg, pot_pitch_deg d'imu.csv : la conversion du programme du support (une droite "
                "passant par ses deux points d'étalonnage, estimators/rig_pots.h) de chaque lecture du CAN, comparée aux "
                "angles vrais des cardans au même instant. Les potentiomètres sont décalés et non linéaires : l'angle "
                "« réel » a sa propre erreur.");
    out.push_back(t);
  }
}

// every estimator's own angles at the end of the run
void CourseTables::ownAnglesTable(const SimStats&, std::vector<CourseTableData>& out) const {
  [[maybe_unused]] const auto [l, own, calibrated, view] = viewOf();
  if (n_est_ > 0 && !last_.own.empty()) {
    CourseTableData t;
    t.id = "own_angles";
    t.title = tr(l, "Each estimator's own angles at the end of the run (§8, §10.4, §11.4)",
                 "Les angles propres de chaque estimateur à la fin de la simulation (§8, §10.4, §11.4)");
    t.header = {tr(l, "estimator", "estimateur"), tr(l, "its parameterisation", "son paramétrage"),
                tr(l, "ROULIS own [°]", "ROULIS propre [°]"), tr(l, "TANGAGE own [°]", "TANGAGE propre [°]"),
                tr(l, "LACET own [°]", "LACET propre [°]"), tr(l, "ROULIS course [°]", "ROULIS cours [°]"),
                tr(l, "TANGAGE course [°]", "TANGAGE cours [°]"), tr(l, "LACET course [°]", "LACET cours [°]"),
                tr(l, "singular passes [%]", "passages près d'une singularité [%]")};
    for (size_t k = 0; k < s_.estimators.size() && k < last_.own.size(); ++k) {
      const ImuOwnAngles& o = last_.own[k];
      const ImuQuaternion& q = last_.q[k];
      const Euler e = eulerFromQuat(Eigen::Quaterniond(q.w, q.x, q.y, q.z));
      const bool heading = estimatorHasHeading(s_.estimators[k].name);
      t.rows.push_back({TableCell::txt("`" + s_.estimators[k].name + "`"), TableCell::txt(ownParameterisation(l, s_.estimators[k])),
                        TableCell::num(o.roll, 2), TableCell::num(o.pitch, 2),
                        o.hasYaw ? TableCell::num(o.yaw, 2) : TableCell::none(), TableCell::num(e.roll / kDeg, 2),
                        TableCell::num(e.pitch / kDeg, 2), heading ? TableCell::num(e.yaw / kDeg, 2) : TableCell::none(),
                        TableCell::num(100.0 * static_cast<double>(singular_[k]) / static_cast<double>(n_est_), 1)});
    }
    t.note = std::string(tr(l, "Own: as the firmware computes and prints them (estimates.csv's NAME_own_* columns); course: "
                               "its quaternion in R = Rz(LACET) Rx(ROULIS) Ry(TANGAGE). The report's and plots' view: ",
                            "Propres : tels que le firmware les calcule et les affiche (colonnes NAME_own_* d'estimates.csv) ; "
                            "cours : son quaternion dans R = Rz(LACET) Rx(ROULIS) Ry(TANGAGE). Vue du rapport et des "
                            "courbes : ")) +
             view + " (`outputs.angles`). " +
             tr(l, "Singular: within 5° of where its own parameterisation is undefined (NAME_own_singular_bit). — : no "
                   "heading (accelerometer only).",
                "Près d'une singularité : à moins de 5° d'une position où son propre paramétrage n'est pas défini (NAME_own_singular_bit). — : "
                "pas de cap (accéléromètre seul).");
    out.push_back(t);
  }
}

}  // namespace imubench
