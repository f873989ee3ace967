#include "app/outputs/course_tables.h"

#include <xlsxwriter.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>

#include "estimators/accel_tilt.h"
#include "estimators/lsm6ds3_driver.h"
#include "estimators/rig_pots.h"
#include "sim/attitude.h"

namespace imubench {

TableCell TableCell::txt(const std::string& t) {
  TableCell c;
  c.kind = Kind::Text;
  c.text = t;
  return c;
}

TableCell TableCell::num(double v, int decimals) {
  if (!std::isfinite(v)) return none();
  TableCell c;
  c.kind = Kind::Number;
  c.value = v;
  c.decimals = decimals;
  return c;
}

TableCell TableCell::none(const std::string& why) {
  TableCell c;
  c.kind = Kind::None;
  c.text = why;
  return c;
}

const std::vector<CourseTableRow>& courseVerificationRows() {
  // §8.5.1, "Vérification des valeurs calculées par l'accéléromètre", top to bottom.
  static const std::vector<CourseTableRow> rows = {{'Y', 90}, {'Y', 45},  {'X', 90},  {'X', 60},  {'X', 45}, {'0', 0},
                                                   {'X', -45}, {'X', -60}, {'X', -90}, {'Y', -45}, {'Y', -90}};
  return rows;
}

void expectedAccel(double roll_deg, double pitch_deg, double out[3]) {
  const double r = roll_deg * kDeg, p = pitch_deg * kDeg;
  out[0] = -std::cos(r) * std::sin(p);
  out[1] = std::sin(r);
  out[2] = std::cos(r) * std::cos(p);
}

namespace {

double wrap180(double d) { return std::remainder(d, 360.0); }

// The true roll and pitch of a sample: the rig's joints when it has them (exactly the convention, defined at roll +-90
// where the quaternion's pitch is not), else the course convention of the true attitude.
void trueAngles(const TruthSample& t, double& roll, double& pitch) {
  if (t.has_joint[1] && t.has_joint[2]) {
    roll = t.joints[1] / kDeg;
    pitch = t.joints[2] / kDeg;
    return;
  }
  const Euler e = eulerFromQuat(t.q);
  roll = e.roll / kDeg;
  pitch = e.pitch / kDeg;
}

// Which of a choice's two angles is undefined at an accelerometer reading: the formula evaluated on the reading moved
// by 1e-3 g in every direction; an angle that spreads over more than 1 deg is noise there (§8.4).
void undefinedAngles(int choice, const double a[3], bool& roll_undef, bool& pitch_undef) {
  float rmin = 1e9f, rmax = -1e9f, pmin = 1e9f, pmax = -1e9f;
  for (int k = 0; k < 8; ++k) {
    const float e = 1e-3f;
    const ImuVector v = {static_cast<float>(a[0]) + (k & 1 ? e : -e), static_cast<float>(a[1]) + (k & 2 ? e : -e),
                         static_cast<float>(a[2]) + (k & 4 ? e : -e)};
    float r, p;
    accelTiltAngles(static_cast<uint8_t>(choice), v, &r, &p);
    rmin = std::min(rmin, r), rmax = std::max(rmax, r), pmin = std::min(pmin, p), pmax = std::max(pmax, p);
  }
  roll_undef = rmax - rmin > 1.0f;
  pitch_undef = pmax - pmin > 1.0f;
}

std::string f1(Lang l, double v) { return number(l, v, 1); }

std::string choiceName(Lang l, int choice) {
  switch (choice) {
  case 2: return tr(l, "choice 2: TANGAGE then ROULIS (§8.2)", "choix n°2 : TANGAGE puis ROULIS (§8.2)");
  case 3: return tr(l, "choice 3: independent (§8.3)", "choix n°3 : TANGAGE et ROULIS indépendants (§8.3)");
  default: return tr(l, "choice 1: ROULIS then TANGAGE (§8.1)", "choix n°1 : ROULIS puis TANGAGE (§8.1)");
  }
}

// The sensitivities the driver converts with (the written CTRL2_G / CTRL1_XL, or firmware.gyro_sensitivity_mdps_lsb).
void driverSensitivities(const Scenario& s, float& gyro_sens, float& accel_sens, uint8_t& ctrl2, uint8_t& ctrl1) {
  const Lsm6ds3Settings& d = lsm6ds3DefaultSettings;
  ctrl2 = d.ctrl2_g;
  ctrl1 = d.ctrl1_xl;
  for (const auto& kv : s.registers) {
    if (kv.first == "CTRL2_G") ctrl2 = static_cast<uint8_t>(kv.second);
    if (kv.first == "CTRL1_XL") ctrl1 = static_cast<uint8_t>(kv.second);
  }
  gyro_sens = s.gyro_sensitivity_mdps_lsb > 0 ? static_cast<float>(s.gyro_sensitivity_mdps_lsb * 1e-3)
                                              : lsm6ds3GyroSensitivity(ctrl2);
  accel_sens = lsm6ds3AccelSensitivity(ctrl1);
}

// How an estimator's own angles are parameterised (the own-angles table).
std::string ownParameterisation(Lang l, const EstimatorSpec& e) {
  const std::string& n = e.name;
  if (n == "accel_tilt") return choiceName(l, static_cast<int>(e.param("choice")));
  if (n == "madgwick")
    return tr(l, "Arduino MadgwickAHRS getRoll/getPitch/getYaw: ZYX, yaw + 180° (§11.4)",
              "getRoll/getPitch/getYaw de MadgwickAHRS : ZYX, lacet + 180° (§11.4)");
  if (n == "gyro_naive" || n == "gyro_euler") {
    const bool wrap = e.param("wrap") != 0;
    const std::string base = n == "gyro_naive" ? tr(l, "per-axis sums (§9.3)", "sommes par axe (§9.3)")
                                               : tr(l, "Euler-rate sums (§9.5.3)", "sommes des vitesses d'Euler (§9.5.3)");
    return base + ", " + (wrap ? tr(l, "wrapped to ±180° (§10.4)", "modulées à ±180° (§10.4)")
                               : tr(l, "not wrapped (§10.4)", "non modulées (§10.4)"));
  }
  if (n == "complementary" || n == "kalman")
    return tr(l, "its Euler state (course convention)", "son état en angles d'Euler (convention du cours)");
  if (n == "rig_blend") return tr(l, "the rig sketch's blend, as its LCD shows", "le mélange du programme du banc, comme son LCD");
  return tr(l, "its quaternion in the course convention (no conversion of its own)",
            "son quaternion dans la convention du cours (pas de conversion propre)");
}

}  // namespace

CourseTables::CourseTables(const Scenario& s) : s_(s) {
  double t = 0;
  const double h = s.blend_s / 2;
  for (size_t i = 0; i < s.motion.size(); ++i) {
    const MotionSpec& seg = s.motion[i];
    const double t0 = t, t1 = t + seg.duration_s;
    t = t1;
    if (seg.kind == MotionKind::hold && seg.duration_s >= 2 && t1 <= s.duration_s + 1e-9) windows_.push_back({t1 - 1.0, t1});
    if (t0 >= s.duration_s) continue;
    // The motion's blend edges (sim/motion.h): centred on each boundary, half-width min(blend_s / 2, each neighbour's
    // duration / 2), none at t = 0 or next to a free piece.
    auto edge = [&](size_t a, size_t b) {
      if (s.motion[a].kind == MotionKind::free || s.motion[b].kind == MotionKind::free) return 0.0;
      return std::min({h, s.motion[a].duration_s / 2, s.motion[b].duration_s / 2});
    };
    const double h0 = i > 0 ? edge(i - 1, i) : 0.0, h1 = i + 1 < s.motion.size() ? edge(i, i + 1) : 0.0;
    Segment g;
    g.kind = motionKindName(seg.kind);
    g.t0 = t0;
    g.t1 = std::min(t1, s.duration_s);
    g.m0 = t0 + h0;
    g.m1 = g.t1 - h1;
    // a turn at a rate starts and ends inside the blend edges; every other motion starts and ends at rest in its segment
    g.a0 = seg.kind == MotionKind::rate ? t0 - h0 : t0;
    g.a1 = seg.kind == MotionKind::rate ? g.t1 + h1 : g.t1;
    segments_.push_back(g);
  }
  for (size_t k = 0; k < s.estimators.size(); ++k)
    if (s.estimators[k].name == "accel_tilt") {
      accel_tilt_ = k;
      choice_ = static_cast<int>(s.estimators[k].param("choice"));
      break;
    }
  singular_.assign(s.estimators.size(), 0);
}

void CourseTables::addTruth(const TruthSample& t) {
  const double dt = prev_truth_t_ < 0 ? 0 : t.t - prev_truth_t_;
  prev_truth_t_ = t.t;
  truth_ = t;
  have_truth_ = true;
  for (auto& g : segments_) {
    if (!(t.t > g.a0 && t.t <= g.a1)) continue;
    for (int k = 0; k < 3; ++k) g.turned_true[k] += t.omega_body[k] / kDeg * dt;
  }
}

void CourseTables::addImu(const ImuRow& r) {
  for (auto& w : windows_) {
    if (!(r.t >= w.t0 && r.t < w.t1)) continue;
    for (int k = 0; k < 3; ++k) w.acc[k] += r.a_g[k];
    ++w.n_imu;
    if (r.calibrated) {
      for (int k = 0; k < 3; ++k) w.cal_acc[k] += r.cal_a_g[k];
      ++w.n_cal;
    }
  }
  for (auto& g : segments_) {
    if (r.t >= g.m0 && r.t < g.m1) {
      if (r.calibrated) {
        for (int k = 0; k < 3; ++k) {
          g.gyro[k] += r.cal_g_dps[k];
          g.cal_acc[k] += r.cal_a_g[k];
          if (have_truth_) g.true_rate[k] += truth_.omega_body[k] / kDeg;
        }
        ++g.n_mean;
      } else {
        ++g.n_uncal;
      }
    }
    if (r.t > g.a0 && r.t <= g.a1) {
      if (!r.calibrated) {
        g.turned_complete = false;
      } else if (g.last_gyro_t >= 0) {
        for (int k = 0; k < 3; ++k) g.turned_gyro[k] += r.cal_g_dps[k] * (r.t - g.last_gyro_t);
      }
      g.last_gyro_t = r.t;
    }
  }
  if (r.has_pots && have_truth_ && truth_.has_joint[1] && truth_.has_joint[2]) {
    const double e[2] = {rigPotRollDeg(r.pot_roll) - truth_.joints[1] / kDeg,
                         rigPotPitchDeg(r.pot_pitch) - truth_.joints[2] / kDeg};
    for (int k = 0; k < 2; ++k) {
      pot_sum_[k] += e[k];
      pot_sum2_[k] += e[k] * e[k];
      pot_max_[k] = std::max(pot_max_[k], std::fabs(e[k]));
    }
    ++pot_n_;
  }
}

void CourseTables::addEstimate(const EstimateRow& r) {
  if (n_est_ > 0) {
    const double p = r.t - last_est_t_;
    min_period_ = std::min(min_period_, p);
    max_period_ = std::max(max_period_, p);
  } else {
    first_est_t_ = r.t;
  }
  last_est_t_ = r.t;
  ++n_est_;
  for (size_t k = 0; k < r.own.size() && k < singular_.size(); ++k) singular_[k] += r.own[k].singular;
  last_ = r;
  for (auto& w : windows_) {
    if (!(r.t >= w.t0 && r.t < w.t1)) continue;
    double tr_roll, tr_pitch;
    trueAngles(r.truth, tr_roll, tr_pitch);
    w.angles[2] += tr_roll;
    w.angles[3] += tr_pitch;
    if (accel_tilt_ < r.q.size()) {
      if (s_.own_angles && accel_tilt_ < r.own.size()) {
        w.angles[0] += r.own[accel_tilt_].roll;
        w.angles[1] += r.own[accel_tilt_].pitch;
      } else {
        const ImuQuaternion& q = r.q[accel_tilt_];
        const Euler e = eulerFromQuat(Eigen::Quaterniond(q.w, q.x, q.y, q.z));
        w.angles[0] += e.roll / kDeg;
        w.angles[1] += e.pitch / kDeg;
      }
      if (accel_tilt_ < r.own.size()) w.n_singular += r.own[accel_tilt_].singular;
    }
    ++w.n_est;
  }
}

// the verification table (§8.5.1)
void CourseTables::verificationTable(const SimStats& st, std::vector<CourseTableData>& out) const {
  (void)st;
  [[maybe_unused]] const auto [l, own, calibrated, view] = viewOf();
  {
    struct Hold {
      double acc[3], roll, pitch, true_roll, true_pitch, singular_share;
      bool from_cal;
    };
    std::vector<Hold> holds;
    int skipped = 0;
    for (const auto& w : windows_) {
      if (w.n_imu == 0 || w.n_est == 0) {
        ++skipped;
        continue;
      }
      Hold h;
      h.from_cal = w.n_cal > 0;
      for (int k = 0; k < 3; ++k) h.acc[k] = h.from_cal ? w.cal_acc[k] / w.n_cal : w.acc[k] / w.n_imu;
      h.true_roll = w.angles[2] / w.n_est;
      h.true_pitch = w.angles[3] / w.n_est;
      if (accel_tilt_ != SIZE_MAX) {
        h.roll = w.angles[0] / w.n_est;
        h.pitch = w.angles[1] / w.n_est;
      } else {  // no accel_tilt in the run: the firmware's choice-1 formula on the mean accelerometer
        float r, p;
        accelTiltAngles(1, ImuVector{static_cast<float>(h.acc[0]), static_cast<float>(h.acc[1]),
                                     static_cast<float>(h.acc[2])}, &r, &p);
        h.roll = r, h.pitch = p;
      }
      h.singular_share = static_cast<double>(w.n_singular) / w.n_est;
      holds.push_back(h);
    }
    if (!holds.empty() || skipped > 0) {
      CourseTableData t;
      t.id = "verification";
      t.title = std::string(tr(l, "The course's verification table (§5.1, §8.5.1)",
                               "Tableau de vérification du cours (§5.1, §8.5.1)"));
      t.header = {tr(l, "position", "position"),
                  tr(l, "Ax expected [g]", "Ax attendu [g]"), tr(l, "Ax [g]", "Ax [g]"),
                  tr(l, "Ay expected [g]", "Ay attendu [g]"), tr(l, "Ay [g]", "Ay [g]"),
                  tr(l, "Az expected [g]", "Az attendu [g]"), tr(l, "Az [g]", "Az [g]"),
                  tr(l, "ROULIS expected [°]", "ROULIS attendu [°]"), tr(l, "ROULIS acc [°]", "ROULIS acc [°]"),
                  tr(l, "ROULIS error [°]", "erreur ROULIS [°]"),
                  tr(l, "TANGAGE expected [°]", "TANGAGE attendu [°]"), tr(l, "TANGAGE acc [°]", "TANGAGE acc [°]"),
                  tr(l, "TANGAGE error [°]", "erreur TANGAGE [°]")};
      const std::string undefined = tr(l, "undefined", "indéfini");
      double sum2[2] = {}, n2[2] = {};
      auto addRow = [&](const std::string& label, double roll, double pitch, const Hold* h) {
        double ea[3];
        expectedAccel(roll, pitch, ea);
        bool roll_undef = false, pitch_undef = false;
        if (own && accel_tilt_ != SIZE_MAX) {
          undefinedAngles(choice_, ea, roll_undef, pitch_undef);
        } else {
          pitch_undef = std::fabs(std::cos(roll * kDeg)) < std::sin(5 * kDeg);  // Rz Rx Ry: gimbal lock at roll +-90
        }
        // The expected angles in the view: the course's (roll, pitch), or the choice's formula on the expected reading.
        double er = roll, ep = pitch;
        if (own && accel_tilt_ != SIZE_MAX) {
          float r, p;
          accelTiltAngles(static_cast<uint8_t>(choice_),
                          ImuVector{static_cast<float>(ea[0]), static_cast<float>(ea[1]), static_cast<float>(ea[2])},
                          &r, &p);
          er = r, ep = p;
        }
        std::vector<TableCell> row = {TableCell::txt(label)};
        for (int k = 0; k < 3; ++k) {
          row.push_back(TableCell::num(std::fabs(ea[k]) < 5e-7 ? 0.0 : ea[k], 3));
          row.push_back(h ? TableCell::num(h->acc[k], 3) : TableCell::none(tr(l, "not visited", "non visitée")));
        }
        const double meas[2] = {h ? h->roll : NAN, h ? h->pitch : NAN}, exp[2] = {er, ep};
        const bool undef[2] = {roll_undef, pitch_undef};
        for (int a = 0; a < 2; ++a) {
          row.push_back(undef[a] ? TableCell::none(undefined) : TableCell::num(exp[a], 1));
          row.push_back(h ? TableCell::num(meas[a], 2) : TableCell::none(tr(l, "not visited", "non visitée")));
          if (!h) {
            row.push_back(TableCell::none());
          } else if (undef[a]) {
            row.push_back(TableCell::none(undefined));
          } else {
            const double e = wrap180(meas[a] - exp[a]);
            row.push_back(TableCell::num(e, 2));
            sum2[a] += e * e;
            ++n2[a];
          }
        }
        t.rows.push_back(row);
      };
      std::vector<bool> used(holds.size(), false);
      int visited = 0;
      for (const auto& cr : courseVerificationRows()) {
        const double roll = cr.axis == 'X' ? cr.angle_deg : 0.0, pitch = cr.axis == 'Y' ? cr.angle_deg : 0.0;
        const Hold* found = nullptr;
        for (size_t i = 0; i < holds.size() && !found; ++i) {
          if (used[i] || std::fabs(holds[i].true_roll - roll) > 3) continue;
          if (std::fabs(holds[i].true_pitch - pitch) > 3) continue;
          found = &holds[i];
          used[i] = true;
        }
        visited += found != nullptr;
        std::string label;
        if (cr.axis == '0')
          label = tr(l, "initial position 0°", "POSITION INITIALE 0°");
        else
          label = std::string(tr(l, "about ", "rotation autour de ")) + cr.axis + (cr.angle_deg > 0 ? " +" : " ") +
                  std::to_string(cr.angle_deg) + "°";
        addRow(label, roll, pitch, found);
      }
      // The course's rows only when the run visited some of them besides the initial position (a table turn or a
      // wedge visits one or none); every other hold after, in time order.
      if (visited < 2) {
        for (size_t i = 0; i < used.size(); ++i) used[i] = false;
        t.rows.clear();
        sum2[0] = sum2[1] = n2[0] = n2[1] = 0;
      }
      for (size_t i = 0; i < holds.size(); ++i)
        if (!used[i]) {
          const std::string label = std::string(tr(l, "roll ", "roulis ")) + f1(l, holds[i].true_roll) + "°, " +
                                    tr(l, "pitch ", "tangage ") + f1(l, holds[i].true_pitch) + "°";
          addRow(label, holds[i].true_roll, holds[i].true_pitch, &holds[i]);
        }
      std::vector<TableCell> rms = {TableCell::txt(tr(l, "RMS (defined cells)", "RMS (cases définies)"))};
      for (int k = 0; k < 8; ++k) rms.push_back(TableCell::none(" "));
      rms.push_back(TableCell::num(n2[0] ? std::sqrt(sum2[0] / n2[0]) : NAN, 2));
      rms.push_back(TableCell::none(" "));
      rms.push_back(TableCell::none(" "));
      rms.push_back(TableCell::num(n2[1] ? std::sqrt(sum2[1] / n2[1]) : NAN, 2));
      if (!holds.empty()) t.rows.push_back(rms);
      std::string note = tr(l, "One row per hold of at least 2 s, means over its last second, in the course's order (its "
                               "positions not visited by this run are marked). Ax, Ay, Az ",
                            "Une ligne par arrêt d'au moins 2 s, moyennes sur sa dernière seconde, dans l'ordre du cours "
                            "(ses positions que ce calcul ne visite pas sont marquées). Ax, Ay, Az ");
      note += calibrated && (holds.empty() || holds[0].from_cal)
                  ? tr(l, "after the firmware's offsets (calibrated)", "après les offsets du firmware (étalonnés)")
                  : tr(l, "as the driver converted them (no calibration)", "tels que le pilote les convertit (sans étalonnage)");
      note += ". ";
      note += std::string(tr(l, "ROULIS/TANGAGE acc: ", "ROULIS/TANGAGE acc : ")) +
              (accel_tilt_ != SIZE_MAX ? "`accel_tilt`, " + choiceName(l, choice_)
                                       : std::string(tr(l, "the choice-1 formula on the mean reading",
                                                        "la formule du choix n°1 sur la mesure moyenne"))) +
              ", " + tr(l, "view: ", "vue : ") + view + " (`outputs.angles`). ";
      note += tr(l, "Expected: g·(−cos φ sin θ, sin φ, cos φ cos θ). \"undefined\": the angle is not defined at that "
                    "position in this view (its atan2 divides two zeros: at ROULIS ±90° the TANGAGE of choice 1 and of "
                    "the course convention, §8.4, §13); it is printed but not scored, here nor in the pitch RMS of the "
                    "metrics.",
                 "Attendu : g·(−cos φ sin θ, sin φ, cos φ cos θ). « indéfini » : l'angle n'est pas défini dans cette "
                 "position pour cette vue (son atan2 divise deux zéros : à ROULIS ±90° le TANGAGE du choix n°1 et de la "
                 "convention du cours, §8.4, §13) ; il est affiché mais n'est pas noté, ici comme dans le RMS de "
                 "tangage des métriques.");
      if (skipped > 0)
        note += std::string(" ") + std::to_string(skipped) +
                tr(l, " hold(s) left out: no estimate in their last second (the firmware was still booting or calibrating).",
                   " arrêt(s) écarté(s) : pas d'estimation dans leur dernière seconde (le firmware démarrait ou s'étalonnait).");
      t.note = note;
      out.push_back(t);
    }
  }
}

// per motion segment (§5.2, §6.4, §8)
void CourseTables::segmentsTable(const SimStats& st, std::vector<CourseTableData>& out) const {
  (void)st;
  [[maybe_unused]] const auto [l, own, calibrated, view] = viewOf();
  if (!segments_.empty()) {
    CourseTableData t;
    t.id = "segments";
    t.title = tr(l, "Motion segments: calibrated gyro means, angle turned, accelerometer angles (§5, §6.4, §8)",
                 "Segments du mouvement : moyennes du gyromètre étalonné, angle parcouru, angles de l'accéléromètre "
                 "(§5, §6.4, §8)");
    t.header = {"#", tr(l, "motion", "mouvement"), tr(l, "from [s]", "de [s]"), tr(l, "to [s]", "à [s]"),
                tr(l, "mean Gx [°/s]", "Gx moyen [°/s]"), tr(l, "mean Gy [°/s]", "Gy moyen [°/s]"),
                tr(l, "mean Gz [°/s]", "Gz moyen [°/s]"), tr(l, "true rate Z [°/s]", "vitesse vraie Z [°/s]"),
                tr(l, "axis", "axe"), tr(l, "turned (gyro) [°]", "parcouru (gyromètre) [°]"),
                tr(l, "turned (true) [°]", "parcouru (vrai) [°]"), tr(l, "ROULIS acc [°]", "ROULIS acc [°]"),
                tr(l, "TANGAGE acc [°]", "TANGAGE acc [°]")};
    const std::string before = tr(l, "before calibration", "avant l'étalonnage");
    for (size_t i = 0; i < segments_.size(); ++i) {
      const Segment& g = segments_[i];
      std::vector<TableCell> row = {TableCell::num(static_cast<double>(i), 0), TableCell::txt(g.kind),
                                    TableCell::num(g.t0, 2), TableCell::num(g.t1, 2)};
      if (g.n_mean > 0) {
        for (int k = 0; k < 3; ++k) row.push_back(TableCell::num(g.gyro[k] / g.n_mean, 2));
        row.push_back(TableCell::num(g.true_rate[2] / g.n_mean, 2));
      } else {
        for (int k = 0; k < 4; ++k) row.push_back(TableCell::none(g.n_uncal ? before : ""));
      }
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (std::fabs(g.turned_true[k]) > std::fabs(g.turned_true[axis])) axis = k;
      row.push_back(TableCell::txt(std::string(1, static_cast<char>('X' + axis))));
      row.push_back(g.turned_complete && g.last_gyro_t >= 0 ? TableCell::num(g.turned_gyro[axis], 2)
                                                            : TableCell::none(before));
      row.push_back(TableCell::num(g.turned_true[axis], 2));
      if (g.n_mean > 0) {
        float r, p;
        accelTiltAngles(static_cast<uint8_t>(choice_),
                        ImuVector{static_cast<float>(g.cal_acc[0] / g.n_mean), static_cast<float>(g.cal_acc[1] / g.n_mean),
                                  static_cast<float>(g.cal_acc[2] / g.n_mean)},
                        &r, &p);
        row.push_back(TableCell::num(r, 2));
        row.push_back(TableCell::num(p, 2));
      } else {
        row.push_back(TableCell::none(before));
        row.push_back(TableCell::none(before));
      }
      t.rows.push_back(row);
    }
    t.note = std::string(tr(l, "Means over each segment's steady part (without the motion's blend edges, ",
                            "Moyennes sur la partie établie de chaque segment (sans les raccords du mouvement, ")) +
             number(l, s_.blend_s / 2, 3) +
             tr(l, " s at most at each boundary) of the gyro after the firmware's offsets, (raw − offset) × sensitivity, "
                   "as imu.csv's cal_* columns; the course's check of §5.2 is Gz = 180° / 5 s = 36 °/s. Angle turned: "
                   "the calibrated gyro integrated over the whole movement, blend edges included, about the body axis "
                   "that turned most, against the truth. ROULIS/TANGAGE acc: ",
                " s au plus à chaque raccord) du gyromètre après les offsets du firmware, (brut − offset) × sensibilité, "
                "comme les colonnes cal_* d'imu.csv ; la vérification du §5.2 est Gz = 180° / 5 s = 36 °/s. Angle "
                "parcouru : le gyromètre étalonné intégré sur tout le mouvement, raccords compris, autour de l'axe du "
                "capteur qui a le plus tourné, comparé au vrai. ROULIS/TANGAGE acc : ") +
             choiceName(l, choice_) + tr(l, " on the segment's mean calibrated accelerometer (static only).",
                                         " sur l'accéléromètre étalonné moyen du segment (statique seulement).");
    out.push_back(t);
  }
}

// calibration (§6.4)
void CourseTables::calibrationTable(const SimStats& st, std::vector<CourseTableData>& out) const {
  (void)st;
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
    }
    t.note = std::to_string(s_.calibration_samples) +
             tr(l, " samples averaged at rest at the start (the course's etalonnage(); 1000 in the course, 500 on the rig), "
                   "done at t = ",
                " échantillons moyennés au repos au démarrage (la fonction etalonnage() du cours ; 1000 dans le cours, 500 "
                "sur le banc), terminé à t = ") +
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
                                          "mesuré : angle du gyromètre / angle vrai (plus grande rotation)")),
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
  (void)st;
  [[maybe_unused]] const auto [l, own, calibrated, view] = viewOf();
  const double mean_period = n_est_ > 1 ? (last_est_t_ - first_est_t_) / static_cast<double>(n_est_ - 1) : NAN;
  {
    CourseTableData t;
    t.id = "loop_rate";
    t.title = tr(l, "Loop rate (fréquence d'échantillonnage f_ech, §9.4.1, §10.3)",
                 "Fréquence d'échantillonnage f_ech de la boucle (§9.4.1, §10.3)");
    t.header = {tr(l, "f_ech set [Hz]", "f_ech réglée [Hz]"), tr(l, "clock", "horloge"), tr(l, "passes", "passages"),
                tr(l, "mean period [ms]", "période moyenne [ms]"), tr(l, "shortest [ms]", "plus courte [ms]"),
                tr(l, "longest [ms]", "plus longue [ms]"), tr(l, "f_ech measured [Hz]", "f_ech mesurée [Hz]")};
    t.rows.push_back({TableCell::num(s_.loop_hz, 1), TableCell::txt(loopClockName(s_.clock)), TableCell::num(static_cast<double>(n_est_), 0),
                      TableCell::num(mean_period * 1e3, 4), TableCell::num(n_est_ > 1 ? min_period_ * 1e3 : NAN, 3),
                      TableCell::num(n_est_ > 1 ? max_period_ * 1e3 : NAN, 3), TableCell::num(1.0 / mean_period, 3)});
    t.note = std::string(calibrated ? tr(l, "From the instants of the firmware's estimator passes once calibrated: ",
                                         "D'après les instants des passages des estimateurs une fois étalonnés : ")
                                    : tr(l, "From the instants of the firmware's estimator passes: ",
                                         "D'après les instants des passages des estimateurs : ")) +
             tr(l, "the sketch's `if (millis() - t0 >= 1000 / f_ech)` (integer ms) cannot keep every f_ech.",
                "le test `if (millis() - t0 >= 1000 / f_ech)` du programme (ms entières) ne tient pas toutes les f_ech.");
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
        t.rows.push_back({TableCell::txt(tr(l, "this run: fixed alpha", "ce calcul : α fixé")), TableCell::num(s_.loop_hz, 2),
                          TableCell::none(), TableCell::none(), TableCell::num(1 / s_.loop_hz, 5), TableCell::num(fixed, 4)});
        continue;
      }
      alphaRow(tr(l, "this run: f_ech set", "ce calcul : f_ech réglée"), s_.loop_hz, fc);
      if (std::isfinite(mean_period)) alphaRow(tr(l, "this run: f_ech measured", "ce calcul : f_ech mesurée"), 1 / mean_period, fc);
    }
    t.note = tr(l, "α = τ / (τ + Δt): the firmware computes it at every pass from the measured Δt "
                   "(`complementaryAlpha`). The course rounds its examples to 0.94 and 0.987.",
                "α = τ / (τ + Δt) : le firmware le calcule à chaque passage avec le Δt mesuré (`complementaryAlpha`). "
                "Le cours arrondit ses exemples à 0,94 et 0,987.");
    out.push_back(t);
  }
}

// the potentiometers: the rig's "real angle" (§10.2)
void CourseTables::potentiometerTable(const SimStats& st, std::vector<CourseTableData>& out) const {
  (void)st;
  [[maybe_unused]] const auto [l, own, calibrated, view] = viewOf();
  if (pot_n_ > 0) {
    CourseTableData t;
    t.id = "potentiometers";
    t.title = tr(l, "The potentiometers as the rig's \"real angle\" (§10.2)",
                 "Les potentiomètres, angle « réel » du banc (§10.2)");
    t.header = {tr(l, "angle", "angle"), tr(l, "conversion (counts at −90°, +90°)", "conversion (points à −90°, +90°)"),
                tr(l, "mean error [°]", "erreur moyenne [°]"), tr(l, "RMS error [°]", "erreur RMS [°]"),
                tr(l, "max abs. error [°]", "erreur max en valeur absolue [°]")};
    const char* names[2] = {"ROULIS (A0)", "TANGAGE (A1)"};
    const char* points[2] = {"876 / 158", "161 / 885"};
    for (int k = 0; k < 2; ++k)
      t.rows.push_back({TableCell::txt(names[k]), TableCell::txt(points[k]), TableCell::num(pot_sum_[k] / pot_n_, 2),
                        TableCell::num(std::sqrt(pot_sum2_[k] / pot_n_), 2), TableCell::num(pot_max_[k], 2)});
    t.note = tr(l, "imu.csv's pot_roll_deg, pot_pitch_deg: the rig sketch's conversion (one straight line through "
                   "its two calibration points, estimators/rig_pots.h) of every ADC reading, against the gimbals' true joint "
                   "angles at the same instant. The pots are offset and non-linear: the \"real angle\" has its own error.",
                "Colonnes pot_roll_deg, pot_pitch_deg d'imu.csv : la conversion du programme du banc (une droite "
                "passant par ses deux points d'étalonnage, estimators/rig_pots.h) de chaque lecture du CAN, comparée aux "
                "angles vrais des cardans au même instant. Les potentiomètres sont décalés et non linéaires : l'angle "
                "« réel » a sa propre erreur.");
    out.push_back(t);
  }
}

// every estimator's own angles at the end of the run
void CourseTables::ownAnglesTable(const SimStats& st, std::vector<CourseTableData>& out) const {
  (void)st;
  [[maybe_unused]] const auto [l, own, calibrated, view] = viewOf();
  if (n_est_ > 0 && !last_.own.empty()) {
    CourseTableData t;
    t.id = "own_angles";
    t.title = tr(l, "Each estimator's own angles at the end of the run (§8, §10.4, §11.4)",
                 "Les angles propres de chaque estimateur à la fin du calcul (§8, §10.4, §11.4)");
    t.header = {tr(l, "estimator", "estimateur"), tr(l, "its parameterisation", "son paramétrage"),
                tr(l, "ROULIS own [°]", "ROULIS propre [°]"), tr(l, "TANGAGE own [°]", "TANGAGE propre [°]"),
                tr(l, "LACET own [°]", "LACET propre [°]"), tr(l, "ROULIS course [°]", "ROULIS cours [°]"),
                tr(l, "TANGAGE course [°]", "TANGAGE cours [°]"), tr(l, "LACET course [°]", "LACET cours [°]"),
                tr(l, "singular passes [%]", "passages singuliers [%]")};
    for (size_t k = 0; k < s_.estimators.size() && k < last_.own.size(); ++k) {
      const ImuOwnAngles& o = last_.own[k];
      const ImuQuaternion& q = last_.q[k];
      const Euler e = eulerFromQuat(Eigen::Quaterniond(q.w, q.x, q.y, q.z));
      const EstimatorInfo* info = findEstimator(s_.estimators[k].name);
      const bool heading = !info || info->has_heading;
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
                "Singulier : à moins de 5° de là où son propre paramétrage n'est pas défini (NAME_own_singular_bit). — : "
                "pas de cap (accéléromètre seul).");
    out.push_back(t);
  }
}

CourseTables::View CourseTables::viewOf() const {
  const Lang l = s_.lang;
  return {l, s_.own_angles, s_.calibration_samples > 0,
          s_.own_angles ? tr(l, "own angles", "angles propres") : tr(l, "course convention", "convention du cours")};
}

std::vector<CourseTableData> CourseTables::tables(const SimStats& st, const std::vector<EstimatorMetrics>&) const {
  std::vector<CourseTableData> out;
  verificationTable(st, out);
  segmentsTable(st, out);
  calibrationTable(st, out);
  sensitivityTable(st, out);
  loopRateTables(st, out);
  potentiometerTable(st, out);
  ownAnglesTable(st, out);
  return out;
}

std::string tableMarkdown(const CourseTableData& t, Lang lang) {
  std::string r = "### " + t.title + "\n\n|";
  for (const auto& h : t.header) r += " " + h + " |";
  r += "\n|";
  for (size_t i = 0; i < t.header.size(); ++i) r += "---|";
  r += "\n";
  for (const auto& row : t.rows) {
    r += "|";
    for (const auto& c : row) {
      switch (c.kind) {
      case TableCell::Kind::Text: r += " " + c.text + " |"; break;
      case TableCell::Kind::Number: r += " " + number(lang, c.value, c.decimals) + " |"; break;
      case TableCell::Kind::None:
        r += c.text == " " ? std::string(" |") : " " + (c.text.empty() ? std::string("—") : "*" + c.text + "*") + " |";
        break;
      }
    }
    r += "\n";
  }
  if (!t.note.empty()) r += "\n" + t.note + "\n";
  return r + "\n";
}

void writeTablesXlsx(const std::string& path, const std::vector<CourseTableData>& tables) {
  lxw_workbook* wb = workbook_new(path.c_str());
  if (!wb) throw std::runtime_error(path + ": cannot create the workbook");
  lxw_doc_properties props{};
  props.title = const_cast<char*>("imubench course tables");
  props.created = 946684800;  // 2000-01-01: a fixed date, so the same run gives the same bytes
  workbook_set_properties(wb, &props);
  lxw_format* bold = workbook_add_format(wb);
  format_set_bold(bold);
  std::map<int, lxw_format*> formats;
  auto numberFormat = [&](int d) {
    auto it = formats.find(d);
    if (it != formats.end()) return it->second;
    lxw_format* f = workbook_add_format(wb);
    format_set_num_format(f, d <= 0 ? "0" : ("0." + std::string(static_cast<size_t>(d), '0')).c_str());
    formats[d] = f;
    return f;
  };
  auto plain = [](std::string s) {  // the Markdown backquotes are the report's, not the spreadsheet's
    s.erase(std::remove(s.begin(), s.end(), '`'), s.end());
    return s;
  };
  for (const auto& t : tables) {
    lxw_worksheet* ws = workbook_add_worksheet(wb, t.id.substr(0, 31).c_str());
    if (!ws) {
      workbook_close(wb);
      throw std::runtime_error(path + ": cannot add the sheet " + t.id);
    }
    worksheet_write_string(ws, 0, 0, plain(t.title).c_str(), bold);
    for (size_t c = 0; c < t.header.size(); ++c)
      worksheet_write_string(ws, 1, static_cast<lxw_col_t>(c), plain(t.header[c]).c_str(), bold);
    for (size_t r = 0; r < t.rows.size(); ++r)
      for (size_t c = 0; c < t.rows[r].size(); ++c) {
        const TableCell& cell = t.rows[r][c];
        const auto row = static_cast<lxw_row_t>(r + 2);
        const auto col = static_cast<lxw_col_t>(c);
        if (cell.kind == TableCell::Kind::Number)
          worksheet_write_number(ws, row, col, cell.value, numberFormat(cell.decimals));
        else if (cell.kind == TableCell::Kind::Text)
          worksheet_write_string(ws, row, col, plain(cell.text).c_str(), nullptr);
        else if (!cell.text.empty() && cell.text != " ")
          worksheet_write_string(ws, row, col, cell.text.c_str(), nullptr);
      }
    worksheet_write_string(ws, static_cast<lxw_row_t>(t.rows.size() + 3), 0, plain(t.note).c_str(), nullptr);
    worksheet_set_column(ws, 0, 0, 34, nullptr);
    worksheet_set_column(ws, 1, static_cast<lxw_col_t>(std::max<size_t>(1, t.header.size())), 16, nullptr);
  }
  const lxw_error e = workbook_close(wb);
  if (e != LXW_NO_ERROR) throw std::runtime_error(path + ": write error (" + lxw_strerror(e) + ")");
}

}  // namespace imubench
