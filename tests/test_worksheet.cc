// imubench worksheet's pieces (app/verbs/worksheet.h): the students' seeds, the answer cells and their tolerances, what
// a student types, the files handed in. The verb itself, end to end, is tests/worksheet_test.sh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/config/scenario.h"
#include "app/util/parallel.h"
#include "app/util/run_dir.h"
#include "app/verbs/worksheet.h"
#include "sensors/chip_errors.h"

using namespace imubench;

namespace {

std::string home() {
  const char* h = std::getenv("IMUBENCH_HOME");
  return h ? h : ".";
}

std::string tempFile(const std::string& name, const std::string& text) {
  const std::string p = (std::filesystem::temp_directory_path() / ("imubench_ws_" + name)).string();
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// Runs f and returns the ScenarioError's message ("" when none was thrown).
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Worksheet, StudentSeedIsFnv1a64OfTheUtf8Name) {
  // The published FNV-1a 64 test vectors (offset basis for "", 0xaf63dc4c8601ec8c for "a"), top bit cleared.
  EXPECT_EQ(studentSeed(""), 0xcbf29ce484222325ull & 0x7FFFFFFFFFFFFFFFull);
  EXPECT_EQ(studentSeed("a"), 0xaf63dc4c8601ec8cull & 0x7FFFFFFFFFFFFFFFull);
  EXPECT_EQ(studentSeed("foobar"), 0x85944171f73967e8ull & 0x7FFFFFFFFFFFFFFFull);
  // Accents are the name's UTF-8 bytes: "Élodie" is not "Elodie".
  EXPECT_NE(studentSeed("\xC3\x89lodie"), studentSeed("Elodie"));
  EXPECT_LE(studentSeed("zz"), static_cast<uint64_t>(INT64_MAX));
}

TEST(Worksheet, StudentNamesAreFolders) {
  EXPECT_EQ(errorOf([] { checkStudentName("Élodie Martin", "x"); }), "");
  for (const char* bad : {"", ".", "..", ".hidden", "a/b", "a\tb", " lead", "trail "}) {
    SCOPED_TRACE(bad);
    EXPECT_NE(errorOf([&] { checkStudentName(bad, "--student"); }).find("--student"), std::string::npos);
  }
  EXPECT_NE(errorOf([] { checkStudentName("\xC3(", "x"); }).find("UTF-8"), std::string::npos);
}

TEST(Worksheet, ClassFileNamesItsLine) {
  const std::string ok = tempFile("class_ok.txt", "\xEF\xBB\xBF# TP 1\r\nAlice\r\n\r\n  Bob  \nÉlodie\n");
  const std::vector<std::string> names = readClassFile(ok);
  ASSERT_EQ(names.size(), 3u);
  EXPECT_EQ(names[0], "Alice");
  EXPECT_EQ(names[1], "Bob");
  EXPECT_EQ(names[2], "Élodie");
  const std::string dup = tempFile("class_dup.txt", "Alice\nBob\nAlice\n");
  EXPECT_NE(errorOf([&] { readClassFile(dup); }).find(dup + ":3: the student 'Alice' is already on line 1"),
            std::string::npos);
  const std::string slash = tempFile("class_slash.txt", "Alice\n../etc\n");
  EXPECT_NE(errorOf([&] { readClassFile(slash); }).find(slash + ":2:"), std::string::npos);
  const std::string none = tempFile("class_none.txt", "# nobody\n\n");
  EXPECT_NE(errorOf([&] { readClassFile(none); }).find("no student name"), std::string::npos);
  EXPECT_NE(errorOf([] { readClassFile("/nonexistent/class.txt"); }).find("/nonexistent/class.txt"), std::string::npos);
}

TEST(Worksheet, WhatAStudentTypesIsRead) {
  double v = 0;
  std::string why;
  struct Case {
    const char* text;
    double value;
  } good[] = {{"0,71", 0.71},   {"0.71", 0.71},       {" -0,707 ", -0.707}, {"\xE2\x88\x92" "0,5", -0.5},
              {"+1.2 g", 1.2},  {"\xC2\xB1" "2", 2},  {"36 °/s", 36},      {"143 LSB", 143},
              {"45°", 45},      {"12", 12},           {",5", 0.5}};
  for (const auto& c : good) {
    SCOPED_TRACE(c.text);
    ASSERT_TRUE(parseStudentNumber(c.text, v, why)) << why;
    EXPECT_DOUBLE_EQ(v, c.value);
  }
  for (const char* bad : {"", "  ", "abc", "1,2,3", "0.7.1", "1e3", "--1", "1-2", "g", "nan", "½"}) {
    SCOPED_TRACE(bad);
    EXPECT_FALSE(parseStudentNumber(bad, v, why));
  }
}

namespace {

// A verification table as course_tables_motion.cc makes it: one visited row at ROULIS +90 (TANGAGE undefined there).
CourseTableData verification() {
  CourseTableData t;
  t.id = "verification";
  t.header.assign(13, "h");
  t.col_ids = {"position", "Ax_expected", "Ax", "Ay_expected", "Ay", "Az_expected", "Az", "roll_expected", "roll",
               "roll_error", "pitch_expected", "pitch", "pitch_error"};
  t.rows.push_back({TableCell::txt("X +90"), TableCell::num(0, 3), TableCell::num(0.021, 3), TableCell::num(1, 3),
                    TableCell::num(0.998, 3), TableCell::num(0, 3), TableCell::num(-0.012, 3), TableCell::num(90, 1),
                    TableCell::num(89.31, 2), TableCell::num(-0.69, 2), TableCell::none("undefined"),
                    TableCell::num(119.7, 2), TableCell::none("undefined")});
  t.row_ids.push_back("roll_p90");
  t.rows.push_back({TableCell::txt("Y +45"), TableCell::num(-0.707, 3), TableCell::none("not visited"),
                    TableCell::num(0, 3), TableCell::none("not visited"), TableCell::num(0.707, 3),
                    TableCell::none("not visited"), TableCell::num(0, 1), TableCell::none("not visited"),
                    TableCell::none(), TableCell::num(45, 1), TableCell::none("not visited"), TableCell::none()});
  t.row_ids.push_back("pitch_p45");
  t.rows.push_back({TableCell::txt("RMS"), TableCell::none(" ")});
  t.row_ids.push_back("rms");
  return t;
}

}  // namespace

TEST(Worksheet, AnswerCellsAreTheMeasuredAndDefinedOnes) {
  const std::vector<AnswerCell> cells = answerCells({verification()}, {});
  std::vector<std::string> ids;
  for (const auto& c : cells) ids.push_back(c.id);
  // The measured Ax, Ay, Az and the defined ROULIS; not the expected columns, not the errors (they give the answer
  // away), not TANGAGE at ROULIS +90° (undefined: its atan2 divides two zeros), nothing of an unvisited row.
  EXPECT_EQ(ids, (std::vector<std::string>{"verification.roll_p90.Ax", "verification.roll_p90.Ay",
                                           "verification.roll_p90.Az", "verification.roll_p90.roll"}));
  EXPECT_DOUBLE_EQ(cells[1].value, 0.998);
  EXPECT_EQ(cells[3].unit, "°");
  EXPECT_TRUE(answerCells({verification()}, {"calibration"}).empty());
}

TEST(Worksheet, TolerancesAreTheCoursePhysics) {
  CourseTableData cal;
  cal.id = "calibration";
  cal.header.assign(5, "h");
  cal.col_ids = {"axis", "offset_lsb", "offset", "unit", "status"};
  cal.rows.push_back({TableCell::txt("Gz"), TableCell::num(143.27, 2), TableCell::num(10.0289, 4), TableCell::txt("°/s"),
                      TableCell::txt("mean")});
  cal.row_ids.push_back("Gz");
  const std::vector<AnswerCell> cells = answerCells({verification(), cal}, {});
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_EQ(cells[0].id, "calibration.Gz.offset_lsb") << "the offsets first: the other values are computed after them";
  auto at = [&](const std::string& id) {
    for (const auto& a : cells)
      if (a.id == id) return a;
    ADD_FAILURE() << "no cell " << id;
    return AnswerCell();
  };
  // An accelerometer reading: at least the half unit of the 2 decimals Serial.print shows (0.005 g), and well under
  // the datasheet's zero-g level (±40 mg typ.), so a neighbour's device does not pass for one's own.
  EXPECT_GE(at("verification.roll_p90.Ax").tolerance, 0.005);
  EXPECT_LT(at("verification.roll_p90.Ax").tolerance, 0.040);
  // ±2 % of a reading of 1 g on top.
  EXPECT_NEAR(at("verification.roll_p90.Ay").tolerance, 0.01 + 0.02 * 0.998, 1e-4 + 1e-12);
  EXPECT_GE(at("verification.roll_p90.Ay").tolerance, 0.01 + 0.02 * 0.998);
  EXPECT_DOUBLE_EQ(at("verification.roll_p90.roll").tolerance, 1.0);  // an angle: ±1°
  // An offset: ±(3 LSB + 2 %); in °/s the same 3 LSB times the sensitivity (70 mdps/LSB at ±2000 dps) + 2 %.
  EXPECT_NEAR(at("calibration.Gz.offset_lsb").tolerance, 3 + 0.02 * 143.27, 1e-3);
  const AnswerCell unit = at("calibration.Gz.offset");
  EXPECT_EQ(unit.unit, "°/s");
  EXPECT_NEAR(unit.tolerance, 3 * 0.070 + 0.02 * 10.0289, 1e-4);
  // Below the zero-rate level's spread (±10 dps typ.): two devices' offsets are told apart.
  EXPECT_LT(unit.tolerance, 10.0);
}

TEST(Worksheet, HandedInFilesAreReadOrRefusedWithTheirLine) {
  const std::vector<KeyCell> key = {{"verification.flat.Ax", "g", 0.031, 0.011}, {"verification.flat.Ay", "g", -0.02, 0.011}};
  const std::string ok = tempFile("ws_ok.csv", "cell,value\nverification.flat.Ax,\"0,031\"\nverification.flat.Ay,\n");
  std::vector<HandedCell> h = readWorksheetCsv(ok, key);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0].value, "0,031");
  EXPECT_EQ(h[1].value, "");
  // The decimal comma typed in a text editor, unquoted: everything after the id's comma is the value.
  const std::string bare = tempFile("ws_bare.csv", "cell,value\nverification.flat.Ax,0,031\nverification.flat.Ay,-0,02,,\n");
  h = readWorksheetCsv(bare, key);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0].value, "0,031");
  EXPECT_EQ(h[1].value, "-0,02");
  // As a French spreadsheet saves it: ';' between fields, a decimal comma.
  const std::string fr = tempFile("ws_fr.csv", "cell;value\r\nverification.flat.Ax;0,031\r\nverification.flat.Ay;-0,02;;\r\n");
  h = readWorksheetCsv(fr, key);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[1].value, "-0,02");
  struct Bad {
    const char* text;
    const char* message;
  } bad[] = {{"cell,valeur\n", ":1: expected the header 'cell,value'"},
             {"cell,value\nverification.flat.Ax 0.031\n", ":2: expected 'cell,value'"},
             {"cell,value\nverification.flat.Ax,1\nverification.flat.Az,1\n", ":3: key 'cell': 'verification.flat.Az'"},
             {"cell,value\nverification.flat.Ax,1\nverification.flat.Ax,2\n", ":3: key 'cell': 'verification.flat.Ax' is "
                                                                              "already on line 2"},
             {"cell,value\nverification.flat.Ax,\"1\n", ":2: a quote is not closed"}};
  for (const auto& b : bad) {
    SCOPED_TRACE(b.text);
    const std::string p = tempFile("ws_bad.csv", b.text);
    EXPECT_NE(errorOf([&] { readWorksheetCsv(p, key); }).find(p + b.message), std::string::npos)
        << errorOf([&] { readWorksheetCsv(p, key); });
  }
  const std::string k = tempFile("key_bad.csv", "cell,value,tolerance,unit\nverification.flat.Ax,x,0.01,g\n");
  EXPECT_NE(errorOf([&] { readKeyCsv(k); }).find(k + ":2: key 'value'"), std::string::npos);
  EXPECT_NE(errorOf([] { readKeyCsv("/nonexistent/key.csv"); }).find("/nonexistent/key.csv"), std::string::npos);
}

TEST(Worksheet, EveryTpScenarioIsValid) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(home() + "/scenarios/tp")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const Scenario s = loadScenario(e.path().string());
    EXPECT_EQ(s.name, e.path().stem().string()) << "a scenario's name is its file name";
    EXPECT_NE(s.description.find("TP §"), std::string::npos) << "a TP scenario says which section it serves";
    EXPECT_TRUE(s.sketch.empty()) << "a worksheet runs the bench's firmware";
    ++n;
  }
  EXPECT_GE(n, 5);
}

TEST(Worksheet, ParallelRunsInOneFolderNeverRemoveEachOther) {
  // worksheet (key/NAME) and grade (runs/NAME) start a run per student in one folder, in parallel: a run starting
  // there removes stale partial folders, and must never take a sibling's partial folder, whose marker exists but is
  // not locked (nor written) yet, for a dead writer's.
  const std::filesystem::path parent = std::filesystem::temp_directory_path() / "imubench_ws_parallel";
  std::filesystem::remove_all(parent);
  std::filesystem::create_directories(parent);
  const size_t n = 256;
  parallelFor(n, 8, [&](size_t i) {
    RunDir d((parent / ("student" + std::to_string(i))).string(), false);
    writeFile(d.file("key.csv"), "cell,value,tolerance,unit\n");
    d.commit();
  });
  for (size_t i = 0; i < n; ++i)
    EXPECT_TRUE(std::filesystem::exists(parent / ("student" + std::to_string(i)) / "key.csv")) << i;
  std::filesystem::remove_all(parent);
}
