// The course's tables of what the motion did: the verification table of its holds (§5.1, §8.5.1) and the motion
// segments' calibrated gyro means, angles turned and accelerometer angles (§5, §6.4, §8).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "app/outputs/course_tables.h"
#include "estimators/accel_tilt.h"

namespace imubench {

// A window's means as the verification table shows them.
struct CourseTables::Hold {
  double acc[3], roll, pitch, true_roll, true_pitch, singular_share;
  bool from_cal;
};

// The sums behind the verification table's RMS row: squared errors and counts of the defined cells (ROULIS, TANGAGE).
struct CourseTables::ErrorSums {
  double sum2[2] = {}, n2[2] = {};
};

namespace {

double wrap180(double d) { return std::remainder(d, 360.0); }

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

// A segment's motion in the "Motion segments" table: the scenario file's word in English (motionKindName), French under fr.
const char* motionName(Lang l, MotionKind k) {
  switch (k) {
    case MotionKind::hold: return tr(l, "hold", "palier");
    case MotionKind::move: return tr(l, "move", "déplacement");
    case MotionKind::rate: return tr(l, "rate", "vitesse imposée");
    case MotionKind::sine: return tr(l, "sine", "sinusoïde");
    case MotionKind::free: return tr(l, "free", "libre");
    case MotionKind::trajectory: return tr(l, "trajectory", "trajectoire");
    case MotionKind::hand: return tr(l, "hand", "à la main");
  }
  return motionKindName(k);
}

}  // namespace

// Every hold's means over its last second; `skipped`: the holds without an estimate there.
std::vector<CourseTables::Hold> CourseTables::holds(int& skipped) const {
  std::vector<Hold> holds;
  skipped = 0;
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
    if (accel_tilt_ != SIZE_MAX || !sketch_angles_.empty()) {  // accel_tilt's, or the sketch's printed angles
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
  return holds;
}

// One row: the expected reading and angles at (roll, pitch) in the view, and hold h's means (nullptr: not visited).
std::vector<TableCell> CourseTables::verificationRow(const std::string& label, double roll, double pitch, const Hold* h,
                                                     ErrorSums& sums) const {
  [[maybe_unused]] const auto [l, own, calibrated, view] = viewOf();
  const std::string undefined = tr(l, "undefined", "indéfini");
  double ea[3];
  expectedAccel(roll, pitch, ea);
  bool roll_undef = false, pitch_undef = false;
  // Angles in a choice's own formula: accel_tilt's in the own view, or a sketch whose printed angles are a choice's.
  const bool choice_view = (own && accel_tilt_ != SIZE_MAX) || sketch_angles_.find("(choice") != std::string::npos;
  if (choice_view) {
    undefinedAngles(choice_, ea, roll_undef, pitch_undef);
  } else {
    pitch_undef = std::fabs(std::cos(roll * kDeg)) < std::sin(5 * kDeg);  // Rz Rx Ry: gimbal lock at roll +-90
  }
  // The expected angles in the view: the course's (roll, pitch), or the choice's formula on the expected reading.
  double er = roll, ep = pitch;
  if (choice_view) {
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
      sums.sum2[a] += e * e;
      ++sums.n2[a];
    }
  }
  return row;
}

// the verification table (§8.5.1)
void CourseTables::verificationTable(const SimStats&, std::vector<CourseTableData>& out) const {
  const Lang l = s_.lang;
  int skipped = 0;
  const std::vector<Hold> hs = holds(skipped);
  if (hs.empty() && skipped == 0) return;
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
  t.col_ids = {"position", "Ax_expected", "Ax", "Ay_expected", "Ay", "Az_expected", "Az", "roll_expected", "roll",
               "roll_error", "pitch_expected", "pitch", "pitch_error"};
  // A row's language-free name: the course's rotation (pitch_p45, roll_m60, flat), another hold's rounded true angles.
  auto signedName = [](long v) { return (v < 0 ? "m" : "p") + std::to_string(v < 0 ? -v : v); };
  auto uniqueId = [&t](std::string id) {
    std::string u = id;
    for (int n = 2; std::find(t.row_ids.begin(), t.row_ids.end(), u) != t.row_ids.end(); ++n) u = id + "_" + std::to_string(n);
    t.row_ids.push_back(u);
  };
  ErrorSums sums;
  std::vector<bool> used(hs.size(), false);
  int visited = 0;
  for (const auto& cr : courseVerificationRows()) {
    const double roll = cr.axis == 'X' ? cr.angle_deg : 0.0, pitch = cr.axis == 'Y' ? cr.angle_deg : 0.0;
    const Hold* found = nullptr;
    for (size_t i = 0; i < hs.size() && !found; ++i) {
      if (used[i] || std::fabs(hs[i].true_roll - roll) > 3) continue;
      if (std::fabs(hs[i].true_pitch - pitch) > 3) continue;
      found = &hs[i];
      used[i] = true;
    }
    visited += found != nullptr;
    std::string label;
    if (cr.axis == '0')
      label = tr(l, "initial position 0°", "POSITION INITIALE 0°");
    else
      label = std::string(tr(l, "about ", "rotation autour de ")) + cr.axis + (cr.angle_deg > 0 ? " +" : " ") +
              std::to_string(cr.angle_deg) + "°";
    t.rows.push_back(verificationRow(label, roll, pitch, found, sums));
    uniqueId(cr.axis == '0' ? std::string("flat") : std::string(cr.axis == 'X' ? "roll_" : "pitch_") + signedName(cr.angle_deg));
  }
  // The course's rows only when the run visited some of them besides the initial position (a table turn or a
  // wedge visits one or none); every other hold after, in time order.
  if (visited < 2) {
    for (size_t i = 0; i < used.size(); ++i) used[i] = false;
    t.rows.clear();
    t.row_ids.clear();
    sums = ErrorSums();
  }
  for (size_t i = 0; i < hs.size(); ++i)
    if (!used[i]) {
      const std::string label = std::string(tr(l, "roll ", "ROULIS ")) + f1(l, hs[i].true_roll) + "°, " +
                                tr(l, "pitch ", "TANGAGE ") + f1(l, hs[i].true_pitch) + "°";
      t.rows.push_back(verificationRow(label, hs[i].true_roll, hs[i].true_pitch, &hs[i], sums));
      auto angle = [](double d) {
        const long v = std::lround(d);
        return (v < 0 ? "m" : "") + std::to_string(v < 0 ? -v : v);
      };
      uniqueId("hold_r" + angle(hs[i].true_roll) + "_p" + angle(hs[i].true_pitch));  // hold_r0_p60, hold_rm30_p0
    }
  std::vector<TableCell> rms = {TableCell::txt(tr(l, "RMS (defined cells)", "RMS (cases définies)"))};
  for (int k = 0; k < 8; ++k) rms.push_back(TableCell::none(" "));
  rms.push_back(TableCell::num(sums.n2[0] ? std::sqrt(sums.sum2[0] / sums.n2[0]) : NAN, 2));
  rms.push_back(TableCell::none(" "));
  rms.push_back(TableCell::none(" "));
  rms.push_back(TableCell::num(sums.n2[1] ? std::sqrt(sums.sum2[1] / sums.n2[1]) : NAN, 2));
  if (!hs.empty()) {
    t.rows.push_back(rms);
    t.row_ids.push_back("rms");
  }
  t.note = verificationNote(hs, skipped);
  out.push_back(t);
}

// The verification table's note: what its rows are, in this run's view.
std::string CourseTables::verificationNote(const std::vector<Hold>& holds, int skipped) const {
  [[maybe_unused]] const auto [l, own, calibrated, view] = viewOf();
  std::string note = tr(l, "One row per hold of at least 2 s, means over its last second, in the course's order (its "
                           "positions not visited by this run are marked). Ax, Ay, Az ",
                        "Une ligne par position tenue au moins 2 s, moyennes sur sa dernière seconde, dans l'ordre du "
                        "tableau du cours (les positions du cours que cette simulation ne parcourt pas sont signalées). "
                        "Ax, Ay, Az ");
  if (!calibrated || (!holds.empty() && !holds[0].from_cal))
    note += tr(l, "as the driver converted them (no calibration)", "tels que le pilote du LSM6DS3 les convertit (sans étalonnage)");
  else if (!s_.calibrate_accel)
    note += tr(l, "as the driver converted them: the accelerometer is not calibrated (firmware.calibrate_accel: false; "
                  "the gyro is)",
               "tels que le pilote les convertit : l'accéléromètre n'est pas étalonné (firmware.calibrate_accel: false ; "
               "le gyromètre l'est)");
  else
    note += tr(l, "after the firmware's offsets (calibrated)", "après les offsets du firmware (étalonnés)");
  note += ". ";
  note += std::string(tr(l, "ROULIS/TANGAGE acc: ", "ROULIS/TANGAGE acc : ")) +
          (!sketch_angles_.empty() ? tr(l, "what your sketch printed, ", "ce que votre programme a affiché, ") +
                                         sketch_angles_
           : accel_tilt_ != SIZE_MAX ? "`accel_tilt`, " + accelTiltChoiceName(l, choice_)
                                   : std::string(tr(l, "the choice-1 formula on the mean reading",
                                                    "la formule du choix n°1 sur la mesure moyenne"))) +
          ", " + tr(l, "view: ", "vue : ") + view + " (`outputs.angles`). ";
  // Which angle is undefined where, for the angles this table shows: a choice's own formula, or the course convention.
  const bool choice_view = (own && accel_tilt_ != SIZE_MAX) || sketch_angles_.find("(choice") != std::string::npos;
  std::string where;
  if (!choice_view)
    where = tr(l, "at ROULIS ±90° the TANGAGE of the course convention, R = Rz Rx Ry (§13)",
               "à ROULIS ±90° le TANGAGE de la convention du cours, R = Rz Rx Ry (§13)");
  else if (choice_ == 2)
    where = tr(l, "at TANGAGE ±90° the ROULIS of choice 2, atan2(ay, az) (§8.2, §8.4)",
               "à TANGAGE ±90° le ROULIS du choix n°2, atan2(ay, az) (§8.2, §8.4)");
  else if (choice_ == 3)
    where = tr(l, "with the board on its edge (Az ≈ 0: ROULIS or TANGAGE ±90°) both angles of choice 3, whose roots' "
                  "sign is az's (§8.3, §8.4)",
               "carte sur la tranche (Az ≈ 0 : ROULIS ou TANGAGE ±90°) les deux angles du choix n°3, dont le signe des "
               "racines est celui de az (§8.3, §8.4)");
  else
    where = tr(l, "at ROULIS ±90° the TANGAGE of choice 1, atan2(−ax, az) (§8.1, §8.4)",
               "à ROULIS ±90° le TANGAGE du choix n°1, atan2(−ax, az) (§8.1, §8.4)");
  note += tr(l, "Expected: g·(−cos φ sin θ, sin φ, cos φ cos θ). \"undefined\": the angle is not defined at that "
                "position in this view (its atan2 divides two zeros: ",
             "Attendu : g·(−cos φ sin θ ; sin φ ; cos φ cos θ). « indéfini » : l'angle n'est pas défini dans cette "
             "position pour cette vue (les deux arguments de son atan2 sont nuls, atan2(0, 0) : ") +
          where +
          (choice_view ? tr(l, "); it is printed but not scored.", ") ; il est affiché mais n'est pas noté.")
                       : tr(l, "); it is printed but not scored, here nor in the pitch RMS of the metrics.",
                            ") ; il est affiché mais n'est pas noté, ici comme dans le RMS de TANGAGE des métriques."));
  if (!unheld_moves_.empty()) {
    std::string list;
    for (size_t i : unheld_moves_) list += (list.empty() ? "" : ", ") + std::to_string(i);
    const bool one = unheld_moves_.size() == 1;
    note += one ? tr(l, " The position reached by the move of segment ", " La position atteinte par le déplacement du segment ")
                : tr(l, " The positions reached by the moves of segments ",
                     " Les positions atteintes par les déplacements des segments ");
    note += list;
    note += one ? tr(l, " is not in this table: no hold of 2 s follows it in the run (add `- { hold_s: 2 }` after it).",
                     " ne figure pas dans ce tableau : aucun palier de 2 s ne la suit dans la simulation (ajouter "
                     "`- { hold_s: 2 }` après).")
                : tr(l, " are not in this table: no hold of 2 s follows them in the run (add `- { hold_s: 2 }` after each).",
                     " ne figurent pas dans ce tableau : aucun palier de 2 s ne les suit dans la simulation (ajouter "
                     "`- { hold_s: 2 }` après chacun).");
  }
  if (short_holds_ > 0)
    note += std::string(" ") + std::to_string(short_holds_) +
            (short_holds_ == 1 ? tr(l, " hold shorter than 2 s left out.", " palier de moins de 2 s écarté.")
                               : tr(l, " holds shorter than 2 s left out.", " paliers de moins de 2 s écartés."));
  if (skipped > 0)
    note += std::string(" ") + std::to_string(skipped) +
            (skipped == 1
                 ? tr(l, " hold left out: no estimate in its last second (the firmware was still booting or calibrating).",
                      " palier écarté : pas d'estimation dans sa dernière seconde (le firmware démarrait ou s'étalonnait).")
                 : tr(l, " holds left out: no estimate in their last second (the firmware was still booting or calibrating).",
                      " paliers écartés : pas d'estimation dans leur dernière seconde (le firmware démarrait ou "
                      "s'étalonnait)."));
  return note;
}

// per motion segment (§5.2, §6.4, §8)
void CourseTables::segmentsTable(const SimStats&, std::vector<CourseTableData>& out) const {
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
    // A student's sketch: each printed angle at the segment's end and how much it changed over it (what the student
    // reads on the serial monitor), beside the truth's. The bench's own calibration does not run then.
    for (const auto& a : sketch_) {
      t.header.push_back("`" + a.label + "` " + tr(l, "at the end [°]", "à la fin [°]"));
      t.header.push_back("`" + a.label + "` " + tr(l, "change [°]", "variation [°]"));
      t.header.push_back(tr(l, "true change [°]", "variation vraie [°]"));
    }
    t.header.push_back(tr(l, "means over", "moyennes sur"));
    t.col_ids = {"index", "motion", "from", "to", "Gx_mean", "Gy_mean", "Gz_mean", "true_rate_z", "axis", "turned_gyro",
                 "turned_true", "roll", "pitch"};
    for (size_t k = 0; k < sketch_.size(); ++k)
      for (const char* c : {"_end", "_change", "_true_change"}) t.col_ids.push_back("sketch" + std::to_string(k) + c);
    t.col_ids.push_back("over");
    const std::string before = sketch_.empty() ? tr(l, "before calibration", "avant l'étalonnage") : "";
    const std::string moving = tr(l, "moving", "en mouvement");
    for (size_t i = 0; i < segments_.size(); ++i) {
      const Segment& g = segments_[i];
      std::vector<TableCell> row = {TableCell::num(static_cast<double>(i), 0), TableCell::txt(motionName(l, g.kind)),
                                    TableCell::num(g.t0, 2), TableCell::num(g.t1, 2)};
      // The means over the steady part; a segment without one (no longer than its blends) over its whole span.
      const bool steady = g.m1 > g.m0;
      std::string over;
      if (steady && g.n_mean > 0) {
        for (int k = 0; k < 3; ++k) row.push_back(TableCell::num(g.gyro[k] / g.n_mean, 2));
        row.push_back(TableCell::num(g.true_rate[2] / g.n_mean, 2));
        over = tr(l, "steady part ", "partie établie ") + number(l, g.m0, 2) + "–" + number(l, g.m1, 2) + " s";
      } else if (!steady && g.n_all > 0 && g.n_uncal_all == 0) {
        for (int k = 0; k < 3; ++k) row.push_back(TableCell::num(g.gyro_all[k] / g.n_all, 2));
        row.push_back(TableCell::num(g.true_rate_all[2] / g.n_all, 2));
        over = tr(l, "whole segment, blends included (no steady part)", "tout le segment, raccords compris (pas de partie établie)");
      } else {
        const bool uncal = steady ? g.n_uncal > 0 : g.n_uncal_all > 0;
        for (int k = 0; k < 4; ++k) row.push_back(TableCell::none(uncal ? before : ""));
      }
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (std::fabs(g.turned_true[k]) > std::fabs(g.turned_true[axis])) axis = k;
      row.push_back(TableCell::txt(std::string(1, static_cast<char>('X' + axis))));
      row.push_back(g.turned_complete && g.last_gyro_t >= 0 ? TableCell::num(g.turned_gyro[axis], 2)
                                                            : TableCell::none(before));
      row.push_back(TableCell::num(g.turned_true[axis], 2));
      if (g.kind != MotionKind::hold) {  // the accelerometer's angles are the attitude only at rest (§8, §10.6)
        row.push_back(TableCell::none(moving));
        row.push_back(TableCell::none(moving));
      } else if (g.n_mean > 0) {
        float r, p;
        accelTiltAngles(static_cast<uint8_t>(choice_),
                        ImuVector{static_cast<float>(g.cal_acc[0] / g.n_mean), static_cast<float>(g.cal_acc[1] / g.n_mean),
                                  static_cast<float>(g.cal_acc[2] / g.n_mean)},
                        &r, &p);
        row.push_back(TableCell::num(r, 2));
        row.push_back(TableCell::num(p, 2));
      } else {
        row.push_back(TableCell::none(g.n_uncal ? before : ""));
        row.push_back(TableCell::none(g.n_uncal ? before : ""));
      }
      for (const auto& a : sketch_) {  // the last line printed before the segment's start and before its end
        long first = -1, last = -1;
        for (size_t k = 0; k < a.t.size(); ++k) {
          if (a.t[k] <= g.t0) first = static_cast<long>(k);
          if (a.t[k] <= g.t1) last = static_cast<long>(k);
        }
        const std::string none = tr(l, "no line yet", "aucune ligne encore");
        if (last < 0) {
          for (int c = 0; c < 3; ++c) row.push_back(TableCell::none(none));
          continue;
        }
        row.push_back(TableCell::num(a.printed[static_cast<size_t>(last)], 2));
        if (first < 0) {
          row.push_back(TableCell::none(none));
          row.push_back(TableCell::none(none));
        } else {
          auto wrap = [](double d) { return d - 360 * std::round(d / 360); };
          row.push_back(TableCell::num(wrap(a.printed[static_cast<size_t>(last)] - a.printed[static_cast<size_t>(first)]), 2));
          row.push_back(TableCell::num(wrap(a.truth[static_cast<size_t>(last)] - a.truth[static_cast<size_t>(first)]), 2));
        }
      }
      row.push_back(over.empty() ? TableCell::none() : TableCell::txt(over));
      t.rows.push_back(row);
      t.row_ids.push_back("seg" + std::to_string(i) + "_" + motionKindName(g.kind));  // seg1_rate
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
                "capteur qui a le plus tourné, comparé à l'angle vrai. ROULIS/TANGAGE acc : ") +
             accelTiltChoiceName(l, choice_) +
             tr(l, " on the segment's mean calibrated accelerometer, for holds only (in motion it also reads the "
                   "acceleration: \"moving\"). A segment no longer than its blends has no steady part: its means are "
                   "over the whole segment, blends included (column \"means over\"). A hold's angle turned is over its "
                   "steady part (the blends are its neighbours' turning).",
                " sur l'accéléromètre étalonné moyen du segment, pour les paliers seulement (en mouvement il mesure aussi "
                "l'accélération : « en mouvement »). Un segment pas plus long que ses raccords n'a pas de partie "
                "établie : ses moyennes portent sur tout le segment, raccords compris (colonne « moyennes sur »). "
                "L'angle parcouru d'un palier porte sur sa partie établie (les raccords sont la rotation de ses voisins).") +
             (sketch_.empty() ? std::string()
                              : std::string(tr(l, " A student's sketch calibrates itself (the bench's firmware does not run): "
                                                  "the calibrated gyro and accelerometer columns are empty (—).",
                                               " Un programme d'élève s'étalonne lui-même (le firmware du banc ne tourne "
                                               "pas) : les colonnes du gyromètre et de l'accéléromètre étalonnés sont "
                                               "vides (—).")) +
                                std::string(tr(l, " Your sketch: the value of each mapped label in the last line it "
                                                  "printed before the segment's end, its change since the last line "
                                                  "before the segment's start (wrapped to ±180°), and the true angle's "
                                                  "change between the same two lines, in the mapping's convention.",
                                               " Votre programme : la valeur de chaque étiquette associée dans la "
                                               "dernière ligne affichée avant la fin du segment, sa variation depuis "
                                               "la dernière ligne avant son début (ramenée à ±180°), et la variation de "
                                               "l'angle vrai entre ces deux mêmes lignes, dans la convention choisie.")));
    out.push_back(t);
  }
}

}  // namespace imubench
