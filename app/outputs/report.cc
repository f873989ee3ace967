#include "app/outputs/report.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/pipeline/chip_reader.h"

namespace imubench {

namespace {

// The title, the run's summary line, the angles' view, the links to the video and the spreadsheet.
void summarySection(std::ostringstream& r, const Scenario& s, const SimStats& st, const ReportExtras& x) {
  const Lang l = s.lang;
  auto n = [&](double v, int d) { return number(l, v, d); };
  r << "# " << s.name << "\n\n" << scenarioDescription(s, l) << "\n\n";
  r << tr(l, "Setup `", "Montage `") << setupName(s.setup) << "`"
    << (s.setup == SetupKind::wedge ? " (" + std::to_string(s.wedge_deg) + "°)" : std::string()) << ", " << n(s.duration_s, 1)
    << " s, " << tr(l, "seed ", "graine ") << s.seed << tr(l, ", physics step ", ", pas de la physique ")
    << n(s.timestep_s, 4) << " s, ";
  if (!s.sketch.empty())  // a student's sketch times its own loop
    r << tr(l, "firmware: your sketch `", "firmware : votre programme `") << st.sketch_name
      << tr(l, "` on the emulated Arduino Uno", "` sur l'Arduino Uno émulé") << ".\n\n";
  else
    r << tr(l, "firmware loop ", "boucle du firmware ") << n(s.loop_hz, 0)
      << tr(l, " Hz (f_ech) on ", " Hz (fréquence d'échantillonnage f_ech) sur ") << loopClockName(s.clock) << ".\n\n";
  // The view and the parameterisations the angles are shown in.
  r << tr(l, "Angles shown: ", "Angles affichés : ")
    << (s.own_angles ? tr(l, "each estimator's own (as its firmware prints them)",
                          "ceux de chaque estimateur (tels que son firmware les affiche)")
                     : tr(l, "the course convention R = Rz(LACET) Rx(ROULIS) Ry(TANGAGE) of each quaternion",
                          "la convention du cours R = Rz(LACET) Rx(ROULIS) Ry(TANGAGE) de chaque quaternion"))
    << " (`outputs.angles: " << (s.own_angles ? "own" : "course") << "`)";
  for (const auto& e : s.estimators)
    if (e.name == "accel_tilt") {
      const int c = static_cast<int>(e.param("choice"));
      r << tr(l, "; `accel_tilt` uses choice ", " ; `accel_tilt` utilise le choix n°") << c << " ("
        << (c == 2   ? tr(l, "TANGAGE then ROULIS, §8.2: ROULIS undefined at TANGAGE ±90°",
                          "TANGAGE puis ROULIS, §8.2 : ROULIS indéfini à TANGAGE ±90°")
            : c == 3 ? tr(l, "independent, §8.3: the sign of Az decides, undefined with the board vertical",
                          "indépendants, §8.3 : le signe de Az décide, indéfini carte verticale")
                     : tr(l, "ROULIS then TANGAGE, §8.1: TANGAGE undefined at ROULIS ±90°",
                          "ROULIS puis TANGAGE, §8.1 : TANGAGE indéfini à ROULIS ±90°"))
        << ")";
    }
  r << ".\n\n";
  if (x.has_video && s.video.ghost == "none")
    r << tr(l, "Video: [video.mp4](video.mp4).\n\n", "Vidéo : [video.mp4](video.mp4).\n\n");
  else if (x.has_video)
    r << tr(l, "Video: [video.mp4](video.mp4) (the translucent board is `", "Vidéo : [video.mp4](video.mp4) (la carte orange translucide montre l'attitude estimée par `")
      << s.video.ghost << tr(l, "`'s attitude).\n\n", "`).\n\n");
  r << tr(l, "Spreadsheet: [tables.xlsx](tables.xlsx) (the course tables below).\n\n",
          "Tableur : [tables.xlsx](tables.xlsx) (les tableaux du cours ci-dessous).\n\n");
  if (st.bursts_without_increment > 0) r << "**" << st.warnings.front() << ".**\n\n";
}

// The chip's configuration and this device's error draw.
void chipSections(std::ostringstream& r, const Scenario& s, const SimStats& st) {
  const Lang l = s.lang;
  r << tr(l, "## Chip configuration (decoded from the registers the firmware wrote)\n\n",
          "## Configuration de la puce (décodée des registres écrits par le firmware)\n\n")
    << "```\n" << describeConfig(st.chip, l) << "```\n\n";
  r << tr(l, "## This device's error draw\n\n", "## Les défauts de cet exemplaire de la puce (tirés avec la graine)\n\n") << "```\n" << describeDraw(st.chip, l) << "```\n\n";
}

void calibrationSection(std::ostringstream& r, const Scenario& s, const SimStats& st) {
  const Lang l = s.lang;
  auto n = [&](double v, int d) { return number(l, v, d); };
  const char* sep = tr(l, "; ", " ; ");  // French puts a space before the semicolon
  r << tr(l, "## Calibration\n\n", "## Étalonnage\n\n");
  const bool calibrated = s.calibration_samples > 0;
  const std::string what = s.calibrate_accel ? tr(l, "gyrometer and accelerometer", "gyromètre et accéléromètre")
                                             : tr(l, "gyrometer only (`firmware.calibrate_accel: false`)",
                                                  "gyromètre seul (`firmware.calibrate_accel: false`)");
  if (!calibrated) {
    r << tr(l, "None (`firmware.calibration_samples: 0`): the estimators take the values as the driver converted them, "
               "zero-rate and zero-g offsets included, from the first firmware pass.\n\n",
            "Aucun (`firmware.calibration_samples: 0`) : les estimateurs prennent les valeurs telles que le pilote les "
            "convertit, offsets de vitesse nulle et de zéro g compris, dès le premier passage du firmware.\n\n");
  } else if (st.calibration_end_s < 0) {
    if (l == Lang::fr)
      r << "Étalonnage " << (s.calibrate_accel ? "du gyromètre et de l'accéléromètre" : "du gyromètre seul (`firmware.calibrate_accel: false`)")
        << " sur " << s.calibration_samples << " échantillons au repos : non terminé quand la simulation s'est arrêtée à "
        << n(s.duration_s, 3) << " s, donc aucune estimation.\n\n";
    else
      r << s.calibration_samples << " samples at rest, " << what << ": not finished when the run ended at "
        << n(s.duration_s, 3) << " s, so there is no estimate.\n\n";
  } else {
    if (l == Lang::fr)
      r << "Étalonnage " << (s.calibrate_accel ? "du gyromètre et de l'accéléromètre" : "du gyromètre seul (`firmware.calibrate_accel: false`)")
        << " sur " << s.calibration_samples << " échantillons au repos, terminé à t = " << n(st.calibration_end_s, 3) << " s. ";
    else
      r << s.calibration_samples << " samples at rest, " << what << ", done at t = " << n(st.calibration_end_s, 3) << " s. ";
    r
      << tr(l, "Gyro offsets (LSB): ", "Offsets du gyromètre (LSB) : ") << n(st.offsets_lsb[0], 2) << sep
      << n(st.offsets_lsb[1], 2) << sep << n(st.offsets_lsb[2], 2) << tr(l, "; ", ". ");
    if (s.calibrate_accel)
      r << tr(l, "accelerometer (LSB): ", "Offsets de l'accéléromètre (LSB) : ") << n(st.offsets_lsb[3], 2) << sep
        << n(st.offsets_lsb[4], 2) << sep << n(st.offsets_lsb[5], 2) << tr(l, " (Z rectified to +1 g).", " (Z rectifié à +1 g).");
    else
      r << tr(l, "the accelerometer is not calibrated: its values are the driver's, offsets and all.",
              "L'accéléromètre n'est pas étalonné : ses valeurs sont celles du pilote, offsets compris.");
    r << tr(l, " In physical units: the calibration table below.\n\n", " En unités physiques : le tableau d'étalonnage ci-dessous.\n\n");
  }
}

// The metrics table and what its columns mean.
void metricsSection(std::ostringstream& r, const Scenario& s, const std::vector<EstimatorMetrics>& m) {
  const Lang l = s.lang;
  auto n = [&](double v, int d) { return number(l, v, d); };
  const bool calibrated = s.calibration_samples > 0;
  r << (calibrated ? tr(l, "## Metrics (after calibration, against the truth)\n\n",
                        "## Métriques (après l'étalonnage, écarts à l'attitude vraie)\n\n")
                   : tr(l, "## Metrics (no calibration: every firmware pass, against the truth)\n\n",
                        "## Métriques (sans étalonnage : chaque passage du firmware, écarts à l'attitude vraie)\n\n"));
  for (const auto& e : m)
    if (!e.scored()) {
      r << tr(l, "Not scored: ", "Non noté : ") << e.unscoredIn(l)
        << tr(l, " (every figure below is —, null in metrics.json).\n\n", " (chaque valeur ci-dessous est —, null dans metrics.json).\n\n");
      break;
    }
  r << tr(l, "| estimator | tilt RMS [°] | tilt max [°] | heading RMS [°] | total RMS [°] | ROULIS RMS [°] | TANGAGE RMS [°] | "
             "LACET RMS [°] | final tilt [°] | converged [s] | NaN |\n",
          "| estimateur | inclinaison RMS [°] | inclinaison max [°] | cap RMS [°] | total RMS [°] | ROULIS RMS [°] | "
          "TANGAGE RMS [°] | LACET RMS [°] | inclinaison finale [°] | convergé [s] | NaN |\n")
    << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  long long undefined_pitch = 0;
  for (const auto& e : m) {
    undefined_pitch = std::max(undefined_pitch, e.euler_singular_samples);
    const std::string conv = !e.scored() ? "—" : e.converge_s < 0 ? tr(l, "never", "jamais") : n(e.converge_s, 2);
    r << "| `" << e.name << "` | " << n(e.tilt_rms_deg, 3) << " | " << n(e.tilt_max_deg, 3) << " | "
      << n(e.heading_rms_deg, 3) << " | " << n(e.total_rms_deg, 3) << " | " << n(e.roll_rms_deg, 3) << " | "
      << n(e.pitch_rms_deg, 3) << " | " << n(e.yaw_rms_deg, 3) << " | " << n(e.final_tilt_deg, 3) << " | " << conv
      << " | " << e.nan_count << " |\n";
  }
  r << tr(l, "\nConverged: time from the first estimate until the tilt error stays below 1°. Tilt: angle between the true "
             "and estimated gravity directions; heading: rotation about the vertical, only for estimators that have one "
             "(— for `accel_tilt` and `quat_acc`, accelerometer only); total: the whole attitude error. ROULIS, TANGAGE, "
             "LACET: course convention R = Rz(LACET) Rx(ROULIS) Ry(TANGAGE).",
          "\nConvergé : temps entre la première estimation et le moment où l'erreur d'inclinaison reste sous 1°. "
          "Inclinaison : angle entre les directions vraie et estimée de la gravité ; cap : rotation autour de la "
          "verticale, seulement pour les estimateurs qui en ont un (— pour `accel_tilt` et `quat_acc`, accéléromètre "
          "seul) ; total : toute l'erreur d'attitude. ROULIS, TANGAGE, LACET : convention du cours R = Rz(LACET) "
          "Rx(ROULIS) Ry(TANGAGE).");
  if (undefined_pitch > 0)
    r << " " << undefined_pitch
      << tr(l, " estimate(s) with the true ROULIS within 5° of ±90° (gimbal lock, §13): TANGAGE and LACET are undefined "
               "there and left out of their RMS.",
            " estimation(s) avec le ROULIS vrai à moins de 5° de ±90° (blocage de cardan, §13) : TANGAGE et LACET n'y "
            "sont pas définis et sont exclus de leur RMS.");
  r << "\n\n";
}

// Where the bench's computation is not the course's text, for the student comparing the two (issue 26, item 5): the
// accelerometer's ROULIS kept in ±90° against §8.4's sign-of-az rule (the rig sketch's, on the LCD), the −ax of §8.2 and
// §8.3, the CTRL3_C of §16.2, and what "undefined" means at ROULIS ±90°.
void courseDifferencesSection(std::ostringstream& r, const Scenario& s, const SimStats& st,
                              const std::vector<EstimatorMetrics>& m) {
  const Lang l = s.lang;
  bool accel = false;
  for (const auto& e : s.estimators) accel |= e.name == "accel_tilt";
  const bool lcd = s.video.enabled && s.setup == SetupKind::rig;  // the video's LCD runs the rig sketch's rule
  long long undefined = 0;
  for (const auto& e : m) undefined = std::max(undefined, e.euler_singular_samples);
  const bool at_90 = undefined > 0 || s.setup == SetupKind::rig;
  r << tr(l, "## Where the bench differs from the course\n\n", "## Où le banc diffère du cours\n\n");
  if (accel || lcd || !s.sketch.empty()) {
    r << tr(l,
            "- **ROULIS kept within ±90°.** The bench computes the accelerometer's ROULIS with the positive root, "
            "ROULIS = atan2(ay, +√(ax² + az²)), always between −90° and +90°, and TANGAGE = atan2(−ax, az), between "
            "−180° and +180°: the pair is then exactly the attitude in the convention R = Rz·Rx·Ry. §8.4 takes the "
            "root's sign from az (`if (az > 0) … else …`): with the board upside down (az < 0) its ROULIS goes beyond "
            "±90° while its TANGAGE, through atan2, has already turned over, and the two angles together no longer "
            "describe where the board is. ",
            "- **ROULIS gardé entre −90° et +90°.** Le banc calcule le ROULIS de l'accéléromètre avec la racine "
            "positive, ROULIS = atan2(ay, +√(ax² + az²)), toujours compris entre −90° et +90°, et le TANGAGE avec "
            "atan2(−ax, az), entre −180° et +180° : le couple des deux angles décrit alors exactement l'attitude dans "
            "la convention R = Rz·Rx·Ry. Le §8.4 prend le signe de la racine d'après celui de az "
            "(`if (az > 0) … else …`) : carte retournée (az < 0), son ROULIS dépasse ±90° alors que son TANGAGE, "
            "calculé par atan2, a déjà basculé, et les deux angles ensemble ne décrivent plus la position de la "
            "carte. ");
    r << tr(l,
            "The rig's sketch, whose lines R: and T: the LCD shows, follows §8.4: as soon as az < 0 its accelerometer "
            "ROULIS can differ from the video panel's and this report's (for ROULIS 110°, TANGAGE 0°: 110° on the LCD, "
            "70° here, TANGAGE 180° in both). Both read the same measurement; only the rule differs.\n",
            "Le programme du support, dont l'écran LCD affiche les lignes R: et T:, suit le §8.4 : dès que az < 0, "
            "son ROULIS acc peut différer de celui du panneau de la vidéo et de ce rapport (pour ROULIS 110° et "
            "TANGAGE 0° : 110° sur le LCD, 70° ici, TANGAGE 180° des deux côtés). Les deux lisent la même mesure ; "
            "seule la règle de calcul diffère.\n");
    r << tr(l,
            "- **The sign of ax in §8.2 and §8.3.** The course writes TANGAGE = ArcTAN(ax / ±√(ay² + az²)) for choices "
            "2 and 3, whereas §8.1 and the annex's derivation (§18.2) have −ax: a positive TANGAGE about Y tips X_IMU "
            "down, and the accelerometer then reads ax = −g·sin θ. The bench writes −ax in every choice; a sketch "
            "written with +ax prints TANGAGE with the opposite sign to the rig's.\n",
            "- **Le signe de ax aux §8.2 et §8.3.** Le cours écrit TANGAGE = ArcTAN(ax / ±√(ay² + az²)) pour les "
            "choix n°2 et n°3, alors que le §8.1 et la démonstration de l'annexe (§18.2) donnent −ax : un TANGAGE "
            "positif autour de Y fait plonger X_IMU, et l'accéléromètre lit alors ax = −g·sin θ. Le banc écrit −ax "
            "dans tous les choix ; un programme écrit avec +ax affiche un TANGAGE de signe opposé à celui du "
            "support.\n");
  }
  r << tr(l,
          "- **CTRL3_C = 0x02 in §16.2.** The listing of §16.2 writes CTRL3_C = 0b00000010: BLE = 1 but IF_INC = 0 "
          "(the annex writes 0b00000110). Without IF_INC a read of several bytes does not move on through the "
          "registers: the 6 bytes read from OUTX_L_G are all the same register, every int16 is that byte twice and "
          "the three axes show the same value. CTRL3_C's power-on value is 0x04 (IF_INC = 1); 0x06 keeps IF_INC and "
          "adds BLE (most significant byte at the lower address, hence byte0 << 8 | byte1).",
          "- **CTRL3_C = 0x02 au §16.2.** Le programme du §16.2 écrit CTRL3_C = 0b00000010 : BLE = 1 mais "
          "IF_INC = 0 (l'annexe écrit 0b00000110). Sans IF_INC, une lecture de plusieurs octets n'avance pas dans les "
          "registres : les 6 octets lus à partir de OUTX_L_G sont tous le même registre, chaque int16 est cet octet "
          "répété deux fois et les trois axes affichent la même valeur. À la mise sous tension, CTRL3_C vaut 0x04 "
          "(IF_INC = 1) ; 0x06 garde IF_INC et ajoute BLE (octet de poids fort à l'adresse basse, d'où "
          "byte0 << 8 | byte1).");
  if (st.bursts_without_increment > 0)
    r << tr(l, " **This run did just that: see the warning at the top.**", " **C'est ce qui s'est produit dans cette "
                                                                          "simulation : voir l'avertissement en tête.**");
  r << "\n";
  if (at_90)
    r << tr(l,
            "- **\"undefined\" at ROULIS ±90°.** At ROULIS = ±90°, Y_IMU is vertical: gravity lies along Y_IMU and "
            "ax = az = 0. Turning the board about its pitch axis then changes nothing the accelerometer measures: no "
            "measurement can give TANGAGE, and atan2(−ax, az) = atan2(0, 0) returns only the noise of two components "
            "that are zero. For the whole attitude (gyro, quaternions) it is the gimbal lock of §13: the axes of "
            "TANGAGE and LACET line up, and only their sum (or difference) is defined. The bench prints these values "
            "but does not score them (the \"undefined\" cells of the verification table) and leaves the estimates "
            "within 5° of ±90° out of the TANGAGE and LACET RMS.\n",
            "- **« indéfini » à ROULIS ±90°.** À ROULIS = ±90°, Y_IMU est vertical : la pesanteur est portée par "
            "Y_IMU et ax = az = 0. Tourner alors la carte autour de son axe de TANGAGE ne change rien à ce que mesure "
            "l'accéléromètre : aucune mesure ne peut donner le TANGAGE, et atan2(−ax, az) = atan2(0, 0) ne rend que "
            "le bruit de deux composantes nulles. Pour l'attitude complète (gyromètre, quaternions), c'est le blocage "
            "de cardan du §13 : les axes du TANGAGE et du LACET sont alors confondus, et seule leur somme (ou leur "
            "différence) est définie. Le banc affiche ces valeurs sans les noter (les cases « indéfini » du tableau de "
            "vérification) et exclut du RMS de TANGAGE et de LACET les estimations à moins de 5° de ±90°.\n");
  r << "\n";
}

// The course's tables, the plots, the warnings.
void closingSections(std::ostringstream& r, const Scenario& s, const SimStats& st, const ReportExtras& x) {
  const Lang l = s.lang;
  if (!x.tables.empty()) {
    r << tr(l, "## The course's tables\n\n", "## Les tableaux du cours\n\n");
    for (const auto& t : x.tables) r << tableMarkdown(t, l);
  }
  if (!x.plots.empty()) {
    r << tr(l, "## Plots\n\n", "## Courbes\n\n");
    for (const auto& p : x.plots) r << "![" << p.substr(0, p.size() - 4) << "](" << p << ")\n\n";
  }
  r << tr(l, "## Warnings\n\n", "## Avertissements\n\n");
  if (st.warnings.empty()) r << tr(l, "None.\n", "Aucun.\n");
  for (const auto& w : st.warnings) r << "- " << w << "\n";
}

}  // namespace

std::string metricsJson(const Scenario& s, const std::vector<EstimatorMetrics>& m,
                        const std::vector<std::string>& warnings, const nlohmann::ordered_json& sketch) {
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["seed"] = s.seed;
  j["duration_s"] = s.duration_s;
  j["estimators"] = nlohmann::ordered_json::object();
  // A figure of nothing (no estimate, or a bus that returned garbage) is null, never a number.
  auto r = [](double v) -> nlohmann::ordered_json {
    if (!std::isfinite(v)) return nullptr;
    return std::round(v * 1e6) / 1e6;
  };
  for (const auto& e : m) {
    nlohmann::ordered_json o;
    o["tilt_rms_deg"] = r(e.tilt_rms_deg);
    o["tilt_max_deg"] = r(e.tilt_max_deg);
    o["total_rms_deg"] = r(e.total_rms_deg);
    o["heading_rms_deg"] = r(e.heading_rms_deg);
    o["roll_rms_deg"] = r(e.roll_rms_deg);
    o["pitch_rms_deg"] = r(e.pitch_rms_deg);
    o["yaw_rms_deg"] = r(e.yaw_rms_deg);
    o["final_tilt_deg"] = r(e.final_tilt_deg);
    o["nan_count"] = e.nan_count;
    o["converge_s"] = r(e.converge_s);
    o["samples"] = e.samples;
    o["pitch_yaw_undefined_samples"] = e.euler_singular_samples;  // true roll within 5 deg of +-90: not in pitch/yaw RMS
    if (!e.scored()) o["not_scored"] = e.unscored;
    j["estimators"][e.name] = o;
  }
  if (!sketch.is_null()) j["sketch"] = sketch;
  j["warnings"] = warnings;
  return j.dump(2) + "\n";
}

std::string reportMarkdown(const Scenario& s, const SimStats& st, const std::vector<EstimatorMetrics>& m,
                           const ReportExtras& x) {
  std::ostringstream r;
  summarySection(r, s, st, x);
  chipSections(r, s, st);
  if (s.sketch.empty()) {  // the bench's firmware: its calibration and its estimators (a sketch's: its own section)
    calibrationSection(r, s, st);
    metricsSection(r, s, m);
  }
  courseDifferencesSection(r, s, st, m);
  closingSections(r, s, st, x);
  return r.str();
}

}  // namespace imubench
