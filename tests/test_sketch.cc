// Your own sketch (README "Your own sketch"): built as the Arduino IDE builds it (prototypes, #line, libraries, the
// Uno's memory), run on the emulated Uno against the virtual chip, its printed values scored against physics.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/config/scenario.h"
#include "app/outputs/run.h"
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
