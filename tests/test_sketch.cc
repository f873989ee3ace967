// Your own sketch (docs/your-sketch.en.md): built as the Arduino IDE builds it (prototypes, #line, libraries, the
// Uno's memory), run on the emulated Uno against the virtual chip, its printed values scored against physics.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/config/scenario.h"
#include "app/verbs/run.h"
#include "app/outputs/sketch_score.h"
#include "app/pipeline/serial_table.h"
#include "app/pipeline/simulate.h"
#include "app/pipeline/sketch_build.h"
#include "sim/attitude.h"

using namespace imubench;
namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("imubench_sketch_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// NAME/NAME.ino under `root`, holding `text`.
std::string writeSketch(const fs::path& root, const std::string& name, const std::string& text) {
  fs::create_directories(root / name);
  std::ofstream(root / name / (name + ".ino")) << text;
  return (root / name).string();
}

std::string buildError(const std::string& path) {
  try {
    buildSketch(path, {});
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

std::string home() { return imubenchHome(); }

// A run of `scenario` with the sketch; its serial table (serial.csv's), and the run's result.
struct SketchRun {
  RunResult res;
  SerialTable table;
};
SketchRun runSketch(const std::string& scenario, const std::string& sketch, std::vector<std::string> sets,
                    const std::string& tag) {
  sets.push_back(sketchSet(sketch));
  sets.push_back("outputs.video=false");
  sets.push_back("outputs.plots=false");
  const Scenario s = loadScenario(home() + "/scenarios/" + scenario, sets);
  RunOptions o;
  o.out = (tempDir(tag) / "run").string();
  o.video = false;
  SketchRun r;
  r.res = runScenario(s, o);
  std::ifstream in(r.res.dir + "/serial.txt");
  std::string line;
  for (const auto& l : r.res.stats.serial_lines) r.table.addLine(l.t, l.text);
  return r;
}

// The values of `label` printed after t0.
std::vector<double> after(const SerialTable& t, const std::string& label, double t0) {
  std::vector<double> v;
  for (const auto& p : t.series(label))
    if (p.first > t0) v.push_back(p.second);
  return v;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

const char* kTilt = R"(#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 myIMU(I2C_MODE, 0x6A);

void setup() {
  Serial.begin(115200);
  if (myIMU.begin() != 0) Serial.println("Probleme de connexion");
}

void loop() {
  afficher(roulis(), tangage());
  delay(50);
}

// helpers after loop(): the IDE's generated prototypes make this compile
float roulis() { return atan2(myIMU.readFloatAccelY(), sqrt(sq(myIMU.readFloatAccelX()) + sq(myIMU.readFloatAccelZ()))) * 57.2958; }
float tangage() { return atan2(-myIMU.readFloatAccelX(), myIMU.readFloatAccelZ()) * 57.2958; }
void afficher(float r, float t) {
  Serial.print(" | ROULIS Acc = "); Serial.print(r, 2); Serial.print("° | TANGAGE Acc = "); Serial.print(t, 2);
  Serial.println("°");
}
)";

}  // namespace

TEST(SketchBuild, GeneratesPrototypesAndCachesByContent) {
  const fs::path d = tempDir("proto");
  const std::string p = writeSketch(d, "tilt", kTilt);
  const SketchBuild a = buildSketch(p, {});
  EXPECT_TRUE(fs::exists(a.elf));
  EXPECT_EQ(a.name, "tilt");
  EXPECT_NE(std::find(a.libraries.begin(), a.libraries.end(), "LSM6DS3"), a.libraries.end());
  EXPECT_NE(std::find(a.libraries.begin(), a.libraries.end(), "Wire"), a.libraries.end());
  EXPECT_GT(a.flash_bytes, 2000);
  EXPECT_LT(a.flash_bytes, 32256);
  const SketchBuild b = buildSketch(p, {});
  EXPECT_TRUE(b.cached);
  EXPECT_EQ(a.elf, b.elf);
  std::ofstream(fs::path(p) / "tilt.ino", std::ios::app) << "// a changed byte\n";
  EXPECT_FALSE(buildSketch(p, {}).cached);
}

TEST(SketchBuild, ACompileErrorNamesTheStudentsFileLineAndColumn) {
  const fs::path d = tempDir("err");
  // line 4, column 3: the undeclared identifier (the generated #include and prototypes must not shift it)
  const std::string p = writeSketch(d, "faute", "void setup() {\n  Serial.begin(9600);\n}\nvoid loop() {\n  x_inconnu = 3;\n}\n");
  const std::string e = buildError(p);
  EXPECT_NE(e.find("faute.ino:5:3: error:"), std::string::npos) << e;
  EXPECT_NE(e.find("x_inconnu"), std::string::npos) << e;
  EXPECT_EQ(e.find(".ino.cpp"), std::string::npos) << e;  // never the generated file
}

TEST(SketchBuild, ASecondTabsErrorNamesThatTab) {
  const fs::path d = tempDir("tabs");
  const std::string p = writeSketch(d, "principal", "void setup() { aide(); }\nvoid loop() {}\n");
  std::ofstream(fs::path(p) / "b_onglet.ino") << "// tab\n\nvoid aide() {\n  pas_declare++;\n}\n";
  const std::string e = buildError(p);
  EXPECT_NE(e.find("b_onglet.ino:4:3: error:"), std::string::npos) << e;
}

TEST(SketchBuild, TooBigForTheUnoIsRefusedWithItsFigures) {
  const fs::path d = tempDir("big");
  const std::string flash = writeSketch(
      d, "flash", "const char a[17000] PROGMEM = {1};\nconst char b[17000] PROGMEM = {2};\n"
                  "void setup() { Serial.begin(9600); }\n"
                  "void loop() { Serial.print(pgm_read_byte(&a[millis() % 17000]) + pgm_read_byte(&b[micros() % 17000])); }\n");
  const std::string ef = buildError(flash);
  EXPECT_NE(ef.find("32,256 bytes of flash"), std::string::npos) << ef;
  const std::string ram = writeSketch(
      d, "ram", "volatile char buf[2100];\nvoid setup() { Serial.begin(9600); }\n"
                "void loop() { buf[millis() % 2100]++; Serial.print((int)buf[5]); }\n");
  const std::string er = buildError(ram);
  EXPECT_NE(er.find("2,048 bytes of RAM"), std::string::npos) << er;
}

TEST(SketchBuild, AFolderSketchWithTabsHeadersAndCppAndAnOddPath) {
  const fs::path d = tempDir("folder");
  const std::string name = "nom d'élève \"test\"";
  const std::string p = writeSketch(d, name, "#include \"outil.h\"\nvoid setup() { Serial.begin(9600); }\n"
                                             "void loop() { Serial.println(double_de(onglet())); delay(100); }\n");
  std::ofstream(fs::path(p) / "onglet.ino") << "int onglet() { return 21; }\n";
  std::ofstream(fs::path(p) / "outil.h") << "int double_de(int x);\n";
  std::ofstream(fs::path(p) / "outil.cpp") << "#include \"outil.h\"\nint double_de(int x) { return 2 * x; }\n";
  const SketchBuild b = buildSketch(p, {});
  EXPECT_EQ(b.name, name);
  // and it runs: the unlabelled value is "value 1" = 42
  const SketchRun r = runSketch("static_flat.yaml", p, {"duration_s=2"}, "folder_run");
  const auto v = after(r.table, "value 1", 0);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.front(), 42);
}

TEST(SketchBuild, NotASketchIsOneClearError) {
  const fs::path d = tempDir("notsketch");
  EXPECT_NE(buildError((d / "absent.ino").string()).find("no such sketch"), std::string::npos);
  fs::create_directories(d / "dossier");
  EXPECT_NE(buildError((d / "dossier").string()).find("dossier.ino"), std::string::npos);
}

// The 45 deg wedge reads f = g (-sin 45, 0, cos 45): with an ideal chip, choice 1's roll is 0 and its pitch
// atan2(sin 45, cos 45) = 45 deg; the printed angles, scored in that convention, are within the 2-decimal print and the
// 0.488 mg LSB (+-16 g, the library's default) of the truth.
TEST(SketchRun, AccelerometerAnglesOnTheWedgeMatchPhysics) {
  const fs::path d = tempDir("wedge");
  const std::string p = writeSketch(d, "tilt", kTilt);
  const SketchRun r = runSketch(
      "wedge_45.yaml", p,
      {"chip.errors={ideal: true}", "outputs.serial={angles: {roll: ROULIS Acc, pitch: TANGAGE Acc, convention: choice1}}"},
      "wedge_run");
  const auto roll = after(r.table, "ROULIS Acc", 3), pitch = after(r.table, "TANGAGE Acc", 3);
  ASSERT_GT(roll.size(), 50u);
  EXPECT_NEAR(mean(roll), 0.0, 0.05);
  EXPECT_NEAR(mean(pitch), 45.0, 0.05);
  ASSERT_EQ(r.res.sketch.angles.size(), 2u);
  EXPECT_EQ(r.res.sketch.angles[1].axis, "pitch");
  const SketchAngleScore& a = r.res.sketch.angles[1];
  double worst = 0;  // after the chip's first samples (its output registers read 0 before: the first line is 0)
  for (size_t k = 0; k < a.t.size(); ++k)
    if (a.t[k] > 1.5) worst = std::max(worst, std::fabs(a.printed[k] - a.truth[k]));
  EXPECT_LT(worst, 0.06);
  EXPECT_NEAR(a.truth.back(), 45.0, 0.05);
  // loop(): 50 ms of delay plus the reads and prints; a line every 55-70 ms at 115200 baud
  ASSERT_GT(r.res.stats.pil_period_s, 0);
}

// --- the corpus (sketches/): the course's own programs and students' ---------------------------------------------

namespace {

std::string corpus(const std::string& rel) { return home() + "/sketches/" + rel; }

// The value of `label` in the lines that follow the header line `section` (the course prints X_raw twice: under
// " -- Accéléromètre : --" and under " -- Gyromètre : --").
std::vector<double> inSection(const SimStats& st, const std::string& section, const std::string& label, double t0) {
  std::vector<double> out;
  bool in = false;
  for (const auto& l : st.serial_lines) {
    if (l.text.find(" -- ") == 0) in = l.text.find(section) != std::string::npos;
    if (!in || l.t < t0) continue;
    for (const auto& v : parseSerialLine(l.text))
      if (v.label == label) out.push_back(v.value);
  }
  return out;
}

}  // namespace

// Every sketch of the corpus compiles unchanged (the course's, with their A FAIRE filled, and the students').
TEST(SketchCorpus, EveryCourseAndStudentSketchBuildsForTheUno) {
  for (const char* group : {"course", "students"}) {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(corpus(group))) {
      if (!e.is_directory()) continue;
      ++n;
      SketchBuild b;
      EXPECT_NO_THROW(b = buildSketch(e.path().string(), {})) << e.path();
      EXPECT_LE(b.flash_bytes, 32256) << e.path();
      EXPECT_LE(b.ram_bytes, 2048) << e.path();
    }
    EXPECT_GE(n, 10u) << group;
  }
}

// §6.3's second program on the 45 deg wedge with an ideal chip: f = g (-sin 45, 0, cos 45) -> X_raw = -0.7071 g /
// 0.488 mg per LSB (the library's +-16 g) = -1449, X_réel (the library's float) = -0.71 and X_calc (the course's own
// raw * 488 / 10^6) the same to the printed 2 decimals; Z alike with +cos 45; nothing on Y and on the gyro.
TEST(SketchCorpus, Section6_3ProgramOnTheWedgeReadsMinusSin45) {
  const SketchRun r = runSketch("wedge_45.yaml", corpus("course/s06_3_programme2_calcul"),
                                {"chip.errors={ideal: true}", "duration_s=6"}, "s63");
  const auto xraw = inSection(r.res.stats, "Acc", "X_raw", 2), xreel = inSection(r.res.stats, "Acc", "X_réel", 2),
             xcalc = inSection(r.res.stats, "Acc", "X_calc", 2), zraw = inSection(r.res.stats, "Acc", "Z_raw", 2),
             graw = inSection(r.res.stats, "Gyr", "X_raw", 2);
  ASSERT_GE(xraw.size(), 5u);
  ASSERT_EQ(xraw.size(), xcalc.size());
  const double lsb = 0.061e-3 * 16 / 2;  // g per LSB at +-16 g (datasheet 0.488 mg)
  for (size_t k = 0; k < xraw.size(); ++k) {
    EXPECT_NEAR(xraw[k] * lsb, -std::sin(45 * kDeg), lsb) << k;
    EXPECT_NEAR(xreel[k], -0.71, 0.005 + 1e-9) << k;
    EXPECT_NEAR(xcalc[k], xreel[k], 0.01 + 1e-9) << k;
    EXPECT_NEAR(zraw[k] * lsb, std::cos(45 * kDeg), lsb) << k;
    EXPECT_EQ(graw[k], 0) << k;
  }
}

// §9.4.1's integration on the 36 deg/s turn (the course's calibration needs the 4 s at rest first): on an ideal chip
// LACET Gyr ends at the 180 deg turned (within its integer-millisecond dt and the 0-decimal print); ROULIS and
// TANGAGE stay 0.
TEST(SketchCorpus, Section9_4IntegrationTurnsHalfATurn) {
  const SketchRun r = runSketch(
      "spin_36dps.yaml", corpus("course/s09_4_integration_gyro"),
      {"chip.errors={ideal: true}", "motion.0.hold_s=4", "duration_s=13",
       "outputs.serial={angles: {roll: ROULIS Gyr, pitch: TANGAGE Gyr, yaw: LACET Gyr}}"},
      "s94");
  const auto lacet = after(r.table, "LACET Gyr", 10.5), roulis = after(r.table, "ROULIS Gyr", 4);
  ASSERT_FALSE(lacet.empty());
  EXPECT_NEAR(lacet.back(), 180, 4);
  for (double v : roulis) EXPECT_NEAR(v, 0, 0.5);
  ASSERT_EQ(r.res.sketch.angles.size(), 3u);
  EXPECT_LT(r.res.sketch.angles[2].still_max_deg, 4.0);  // yaw, in the course convention, at rest after the turn
}

// §11.4's Madgwick, begun at f_ech = 100 Hz, is updated only when 10 ms have passed on a loop whose reads and prints
// take longer: it integrates each update as 1/100 s, so its yaw turns less than the 180 deg the gyro sum (which uses the
// measured T_ech) follows — the course's lesson that begin() must match the loop.
TEST(SketchCorpus, Section11_4MadgwickBegunFasterThanItsLoopUnderTurns) {
  const SketchRun r = runSketch("spin_36dps.yaml", corpus("course/s11_4_madgwick"),
                                {"chip.errors={ideal: true}", "motion.0.hold_s=4", "duration_s=13"}, "s114");
  const auto madg = after(r.table, "LACET Madgwick", 0), gyr = after(r.table, "LACET Gyr", 0);
  ASSERT_GE(madg.size(), 8u);
  // both start at rest from their start values: 0 for the sum, getYaw()'s 180 for Madgwick's identity start
  const double turn_madg = madg.back() - 180, turn_gyr = gyr.back();
  EXPECT_NEAR(turn_gyr, 180, 5);
  EXPECT_GT(turn_madg, 0.3 * 180);
  EXPECT_LT(turn_madg, 0.9 * 180);
}

// The bad sketches end in a complete run, exit 0, with a warning that says what happened.
TEST(SketchCorpus, BadSketchesNeverHurtTheBench) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"hang_in_setup", "loop() was never called"},
      {"never_prints", "printed nothing"},
      {"floods_uart", "serial port was full"},
      {"wrong_address", "0x6B were not acknowledged"},
      {"jump_to_zero", "jumped back to address 0"},
      {"stack_overflow", "the AVR stopped"},
      {"cli_while1", "never returned"},
  };
  for (const auto& [name, warning] : cases) {
    const SketchRun r = runSketch("static_flat.yaml", corpus("bad/" + name), {"duration_s=4"}, "bad_" + name);
    EXPECT_TRUE(fs::exists(r.res.dir + "/serial.csv")) << name;
    bool found = false;
    for (const auto& w : r.res.stats.warnings) found |= w.find(warning) != std::string::npos;
    EXPECT_TRUE(found) << name << ": no warning with '" << warning << "'";
  }
}

// A sketch that cannot be built stops the run before anything is written (exit 2 from the CLI: a ScenarioError).
TEST(SketchCorpus, ACompileErrorIsTheStudentsLineAndNothingIsWritten) {
  const fs::path out = tempDir("cerr") / "run";
  const Scenario s = loadScenario(home() + "/scenarios/static_flat.yaml", {sketchSet(corpus("bad/compile_error"))});
  RunOptions o;
  o.out = out.string();
  o.video = false;
  try {
    runScenario(s, o);
    FAIL() << "built";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("compile_error.ino:20:18: error:"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
}

// Students' sketches, each on a scenario that teaches its chapter, with an ideal chip (no device errors: what is left
// is the noise, the 0.488 mg / 70 mdps LSBs, the print's decimals and the sketch's own method). Each bound is the
// largest error that physics allows after `t0` (the sketch's calibration and its filter's convergence done):
struct StudentCase {
  const char* sketch;
  const char* scenario;
  std::vector<std::string> sets;
  const char* mapping;
  double t0, bound_deg;
  const char* why;
};

class StudentSketch : public ::testing::TestWithParam<StudentCase> {};

TEST_P(StudentSketch, PrintsWhatPhysicsSays) {
  const StudentCase& c = GetParam();
  std::vector<std::string> sets = c.sets;
  sets.push_back("chip.errors={ideal: true}");
  sets.push_back(std::string("outputs.serial={angles: ") + c.mapping + "}");
  const SketchRun r = runSketch(c.scenario, corpus(std::string("students/") + c.sketch), sets, c.sketch);
  ASSERT_FALSE(r.res.sketch.angles.empty());
  for (const auto& a : r.res.sketch.angles) {
    size_t n = 0;
    double worst = 0;
    for (size_t k = 0; k < a.t.size(); ++k)
      if (a.t[k] > c.t0) {
        ++n;
        double e = std::fmod(std::fabs(a.printed[k] - a.truth[k]), 360.0);
        worst = std::max(worst, std::min(e, 360 - e));
      }
    EXPECT_GE(n, 5u) << a.label;
    EXPECT_LT(worst, c.bound_deg) << c.sketch << " " << a.label << ": " << c.why;
  }
}

// On the 45 deg wedge f = g(-sin 45, 0, cos 45): roll 0, pitch 45 in choices 1-3 and in every Euler convention. Still,
// an ideal chip's per-sample noise is 1.8 mg (0.1 deg); a 1-decimal print adds 0.05 deg.
INSTANTIATE_TEST_SUITE_P(
    Corpus, StudentSketch,
    ::testing::Values(
        StudentCase{"acc_choix1_atan2", "wedge_45.yaml", {"duration_s=6"}, "{roll: ROULIS Acc, pitch: TANGAGE Acc, convention: choice1}",
                    1.5, 0.5, "choice 1 of gravity alone: noise and print only"},
        StudentCase{"acc_traceur_choix2", "wedge_45.yaml", {"duration_s=6"}, "{roll: roulis, pitch: tangage, convention: choice2}",
                    1.5, 0.5, "choice 2 of gravity alone"},
        StudentCase{"acc_choix3_independants", "wedge_45.yaml", {"duration_s=6"}, "{roll: Roll, pitch: Pitch, convention: choice3}",
                    1.5, 0.5, "choice 3 of gravity alone"},
        StudentCase{"gyro_lacet_millis", "spin_36dps.yaml", {"motion.0.hold_s=3", "duration_s=12"},
                    "{roll: roulis, pitch: tangage, yaw: lacet, convention: course}", 8.5, 2.0,
                    "the sum of rate x measured dt: the millisecond truncation and the print only"},
        StudentCase{"gyro_dt_fixe_micros", "spin_36dps.yaml", {"motion.0.hold_s=3", "duration_s=12"},
                    "{roll: ROULIS Gyr, pitch: TANGAGE Gyr, yaw: LACET Gyr, convention: course}", 8.5, 2.0,
                    "a micros() deadline keeps the fixed dt true"},
        StudentCase{"madgwick_micros", "wedge_45.yaml", {"duration_s=14"}, "{roll: Roll, pitch: Pitch, convention: madgwick}",
                    9.0, 1.0, "Madgwick's beta 0.1 turns 46 deg in about 4 s from identity, then holds gravity"},
        StudentCase{"madgwick_traceur_millis", "spin_36dps.yaml", {"motion.0.hold_s=3", "duration_s=12"},
                    "{roll: roll, pitch: pitch, convention: zyx}", 3.5, 1.0, "flat and turning about Z: no tilt"},
        StudentCase{"kalman_roulis_tangage", "wedge_45.yaml", {"duration_s=6"},
                    "{roll: ROULIS Kalman, pitch: TANGAGE Kalman, convention: choice1}", 2.0, 0.6,
                    "setAngle from the first measurement, then gravity at rest"},
        StudentCase{"kalman_traceur_choix2", "wedge_45.yaml", {"duration_s=6"}, "{roll: kalRoll, pitch: kalPitch, convention: choice2}",
                    2.0, 0.6, "the Kalman filter of a still choice-2 angle"},
        StudentCase{"complementaire_recursif", "wedge_45.yaml", {"duration_s=8"},
                    "{roll: ROULIS Fus, pitch: TANGAGE Fus, convention: course}", 4.0, 0.6,
                    "a recursive filter of time constant 0.32 s has converged after 2 s"},
        StudentCase{"lcd_roulis_tangage", "wedge_45.yaml", {"duration_s=6"}, "{roll: roulis, pitch: tangage, convention: choice1}",
                    1.5, 0.5, "the LCD sketch's serial line: choice 1, mean of 8 readings"},
        StudentCase{"lcd_madgwick_couleur", "wedge_45.yaml", {"duration_s=14"}, "{roll: Roll, pitch: Pitch, convention: madgwick}",
                    9.0, 1.0, "Madgwick at 100 Hz has converged"},
        StudentCase{"potentiometres_vs_acc", "verification_table.yaml", {"duration_s=20"},
                    "{roll: ROULIS réel, pitch: TANGAGE réel, convention: course}", 1.0, 4.0,
                    "the rig's pots through a two-point line: the Grove sensor's offset and non-linearity "
                    "(docs/chip-model.md, -90/0/+90 deg = 875/520/157 counts) leave under 2.5 deg, the 10-bit ADC 0.3"}),
    [](const ::testing::TestParamInfo<StudentCase>& i) { return std::string(i.param.sketch); });

// §10.3's mistake: a fixed dt of 10 ms paced by delay(10) while the pass itself costs more: the sum integrates each
// pass as 10 ms of a longer period, so the half turn reads 180 x 10 ms / period < 180 deg.
TEST(SketchCorpus, AFixedDtPacedByDelayUnderIntegratesTheTurn) {
  const SketchRun r = runSketch("spin_36dps.yaml", corpus("students/gyro_dt_fixe_delay"),
                                {"chip.errors={ideal: true}", "motion.0.hold_s=3", "duration_s=12"}, "dtdelay");
  const auto lacet = after(r.table, "lacet", 9);
  ASSERT_FALSE(lacet.empty());
  ASSERT_GT(r.res.stats.pil_period_s, 0.010);
  EXPECT_NEAR(lacet.back(), 180 * 0.010 / r.res.stats.pil_period_s, 3.0);
  EXPECT_LT(lacet.back(), 176);
}

// The LCD sketch on the 45 deg wedge: the Grove LCD shows its two lines and turns red above 30 deg of tilt (the
// sketch's rule), as the emulated controller decoded them (lcd.csv).
TEST(SketchCorpus, TheLcdShowsTheTiltInRedOnTheWedge) {
  const SketchRun r = runSketch("wedge_45.yaml", corpus("students/lcd_roulis_tangage"),
                                {"chip.errors={ideal: true}", "duration_s=5"}, "lcd");
  ASSERT_FALSE(r.res.stats.lcd_states.empty());
  const auto& last = r.res.stats.lcd_states.back();
  EXPECT_EQ(last.line0.rfind("Roulis", 0), 0u) << last.line0;
  EXPECT_EQ(last.line1.rfind("Tangage", 0), 0u) << last.line1;
  EXPECT_NE(last.line1.find("45.0"), std::string::npos) << last.line1;
  EXPECT_EQ(last.r, 255);
  EXPECT_EQ(last.g, 0);
  EXPECT_EQ(last.b, 0);
  std::ifstream lcd(r.res.dir + "/lcd.csv");
  std::string header;
  std::getline(lcd, header);
  EXPECT_EQ(header, "t_s,line0,line1,r,g,b");
}

// The course's verification table (§8.5.1) of a sketch run is filled from what the student's program printed: on the
// rig at +45 deg about X (the chip at the centre of rotation: gravity alone), the printed ROULIS Acc is 45 within the
// sketch's 0-decimal print and the uncalibrated seed-1 bias it calibrated out.
TEST(SketchCorpus, TheVerificationTableShowsTheStudentsPrintedAngles) {
  const Scenario s = loadScenario(home() + "/scenarios/sketch_8_roulis_tangage.yaml",
                                  {"outputs.video=false", "outputs.plots=false", "outputs.lang=en"});
  RunOptions o;
  o.out = (tempDir("vtable") / "run").string();
  o.video = false;
  const RunResult r = runScenario(s, o);
  std::ifstream md(r.dir + "/report.md");
  std::string line, row;
  bool note = false;
  while (std::getline(md, line)) {
    if (line.rfind("| about X +45°", 0) == 0) row = line;
    note |= line.find("what your sketch printed, `ROULIS Acc` / `TANGAGE Acc` (choice1)") != std::string::npos;
  }
  ASSERT_FALSE(row.empty());
  EXPECT_TRUE(note);
  std::vector<std::string> cells;
  std::stringstream ss(row);
  std::string c;
  while (std::getline(ss, c, '|')) cells.push_back(c);
  // | position | Ax exp | Ax | Ay exp | Ay | Az exp | Az | ROULIS exp | ROULIS acc | err | ...
  ASSERT_GT(cells.size(), 10u);
  EXPECT_NEAR(std::stod(cells[9]), 45.0, 0.6) << row;
  EXPECT_NEAR(std::stod(cells[12]), 0.0, 0.6) << row;
}

// What is not scored. (1) The first line of a sketch that reads at once after begin(): the output registers still
// hold their power-on zeros (on a real board too), so it prints 0 deg; it is counted, not scored, and the rest of the
// lines on the 45 deg wedge read the device's biased 45 (seed 1: within 2 deg). (2) At ROULIS +-90 (the verification
// table) choice 1's TANGAGE is atan2 of two noises: undefined, counted, not scored.
TEST(SketchCorpus, EarlyLinesAndUndefinedAnglesAreCountedNotScored) {
  const std::string m = "outputs.serial={angles: {roll: ROULIS Acc, pitch: TANGAGE Acc, convention: choice1}}";
  const SketchRun w = runSketch("wedge_45.yaml", corpus("students/acc_choix1_atan2"), {"duration_s=4", m}, "early");
  ASSERT_EQ(w.res.sketch.angles.size(), 2u);
  const SketchAngleScore& p = w.res.sketch.angles[1];
  EXPECT_GE(p.early_samples, 1u);
  EXPECT_EQ(p.printed.front(), 0.0);  // what it printed, kept in serial.csv
  EXPECT_LT(p.max_deg, 2.0);
  const SketchRun v = runSketch("verification_table.yaml", corpus("students/lcd_roulis_tangage"),
                                {"duration_s=20", "outputs.serial={angles: {roll: roulis, pitch: tangage, convention: choice1}}"},
                                "undefined");
  ASSERT_EQ(v.res.sketch.angles.size(), 2u);
  EXPECT_GT(v.res.sketch.angles[1].undefined_samples, 5u);  // the holds at roll +-90
  EXPECT_EQ(v.res.sketch.angles[0].undefined_samples, 0u);  // choice 1's roll is defined everywhere
  EXPECT_LT(v.res.sketch.angles[1].still_rms_deg, 4.0);
}

// firmware.libraries: a library of the student's own, in the 1.5 layout (src/) or flat, found by its #include as the
// IDE finds a library in ~/Arduino/libraries — and a folder of such libraries works the same.
TEST(SketchBuild, TheStudentsOwnLibrariesAreFoundByTheirIncludes) {
  const fs::path d = tempDir("userlib");
  fs::create_directories(d / "libs" / "Angles" / "src");
  std::ofstream(d / "libs" / "Angles" / "library.properties") << "name=Angles\nversion=1.0\n";
  std::ofstream(d / "libs" / "Angles" / "src" / "Angles.h") << "float degres(float rad);\n";
  std::ofstream(d / "libs" / "Angles" / "src" / "Angles.cpp") << "#include \"Angles.h\"\nfloat degres(float r) { return r * 57.29578f; }\n";
  fs::create_directories(d / "libs" / "Plat");
  std::ofstream(d / "libs" / "Plat" / "Plat.h") << "int trois();\n";
  std::ofstream(d / "libs" / "Plat" / "Plat.cpp") << "#include \"Plat.h\"\nint trois() { return 3; }\n";
  const std::string p = writeSketch(d, "avec_lib", "#include <Angles.h>\n#include <Plat.h>\nvoid setup() { Serial.begin(9600); }\n"
                                                  "void loop() { Serial.print(\"deg:\"); Serial.print(degres(3.14159265f), 2);\n"
                                                  "  Serial.print(\",n:\"); Serial.println(trois()); delay(100); }\n");
  EXPECT_NE(buildError(p).find("Angles.h"), std::string::npos);  // not found without the folder
  const SketchBuild b = buildSketch(p, {(d / "libs").string()});
  EXPECT_NE(std::find(b.libraries.begin(), b.libraries.end(), "Angles"), b.libraries.end());
  EXPECT_NE(std::find(b.libraries.begin(), b.libraries.end(), "Plat"), b.libraries.end());
  const SketchRun r = runSketch("static_flat.yaml", p, {"duration_s=1", "firmware.libraries=[" + (d / "libs").string() + "]"},
                                "userlib_run");
  const auto deg = after(r.table, "deg", 0), n = after(r.table, "n", 0);
  ASSERT_FALSE(deg.empty());
  EXPECT_NEAR(deg.front(), 180.0, 0.01);
  EXPECT_EQ(n.front(), 3);
}

// Every setup wires the chip to the Uno's I2C: the same sketch reads gravity on each (flat at rest at the start: the
// table, the rig and the motor bench; the hand holds the board as it starts its motion), the board's Z up: az ~ +1 g.
TEST(SketchRun, TheChipAnswersOnEverySetup) {
  const std::string src = "#include \"LSM6DS3.h\"\nLSM6DS3 imu(I2C_MODE, 0x6A);\n"
                          "void setup() { Serial.begin(115200); imu.begin(); delay(20); }\n"
                          "void loop() { Serial.print(\"az:\"); Serial.println(imu.readFloatAccelZ(), 3); delay(50); }\n";
  const fs::path d = tempDir("setups");
  const std::string p = writeSketch(d, "az", src);
  for (const char* sc : {"static_flat.yaml", "rig_sweep.yaml", "motor_bench_500rpm.yaml", "hand_slow_rotation.yaml"}) {
    const SketchRun r = runSketch(sc, p, {"duration_s=1", "chip.errors={ideal: true}"}, std::string("setup_") + sc);
    const auto az = after(r.table, "az", 0.1);
    ASSERT_FALSE(az.empty()) << sc;
    EXPECT_GT(az.front(), 0.5) << sc;
    EXPECT_LT(az.front(), 1.5) << sc;
  }
}
