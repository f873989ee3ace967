// The video's side panel and axes: the rig sketch's LCD text against the sketch's own format (Arduino's print and
// round, the two-point potentiometer conversion, 16 characters, the 200 ms refresh), the axis arrows against the model's
// truth, the HUD clear of the board in every setup, and the HUD in French.
#include <gtest/gtest.h>

#include <cmath>

#include "app/outputs/video.h"
#include "sim/attitude.h"
#include "sim/panel_text.h"
#include "sim/render.h"
#include "sim/world.h"

using namespace imubench;

TEST(VideoLcd, PotentiometerTwoPointConversionAsTheSketch) {
  // The sketch's calibration points: roll -90/+90 deg at 876/158 counts, pitch -90/+90 deg at 161/885.
  EXPECT_EQ(sketch::potRollDeg(876), -90);
  EXPECT_EQ(sketch::potRollDeg(158), 90);
  EXPECT_EQ(sketch::potRollDeg(517), 0);  // the midpoint (158 + 876) / 2
  EXPECT_EQ(sketch::potPitchDeg(161), -90);
  EXPECT_EQ(sketch::potPitchDeg(885), 90);
  EXPECT_EQ(sketch::potPitchDeg(523), 0);  // (161 + 885) / 2
  // 90 (2 * 520 - 1034) / (158 - 876) = -0.752: rounded half away from zero to -1; 90 * (0 - 1034) / -718 = 129.6.
  EXPECT_EQ(sketch::potRollDeg(520), -1);
  EXPECT_EQ(sketch::potRollDeg(0), 130);
  EXPECT_EQ(sketch::potRollDeg(1023), -127);  // -126.85
  // One count is 180 / 718 = 0.25 deg: the conversion is monotonic (decreasing for roll, increasing for pitch).
  for (int c = 1; c < 1024; ++c) {
    EXPECT_LE(sketch::potRollDeg(c), sketch::potRollDeg(c - 1));
    EXPECT_GE(sketch::potPitchDeg(c), sketch::potPitchDeg(c - 1));
  }
}

TEST(VideoLcd, ArduinoPrintWithoutDecimals) {
  // Print::printFloat(x, 0): '-' for a negative value, then (|x| + 0.5) truncated.
  EXPECT_EQ(sketch::print0(36.4f), "36");
  EXPECT_EQ(sketch::print0(36.5f), "37");
  EXPECT_EQ(sketch::print0(-36.6f), "-37");
  EXPECT_EQ(sketch::print0(-0.3f), "-0");  // the LCD really shows "-0" for a small negative angle
  EXPECT_EQ(sketch::print0(0.0f), "0");
  EXPECT_EQ(sketch::print0(179.6f), "180");
  EXPECT_EQ(sketch::print0(NAN), "nan");
  EXPECT_EQ(sketch::print0(INFINITY), "inf");
  EXPECT_EQ(sketch::print0(5e9f), "ovf");
}

TEST(VideoLcd, LinesInTheSketchsFormatFitSixteenCharacters) {
  // The rig's photo: "R:36;34;29" over "T:29;27;26".
  EXPECT_EQ(sketch::lcdLine('R', 36, 34.2f, 29.4f), "R:36;34;29");
  EXPECT_EQ(sketch::lcdLine('T', 29, 26.51f, 25.5f), "T:29;27;26");
  EXPECT_EQ(sketch::lcdLine('T', -5, -0.2f, 12.0f), "T:-5;-0;12");
  EXPECT_EQ(sketch::lcdLine('R', -32768, 3.0f, NAN), "R:--;3;--");  // no potentiometer, no gyro_euler
  // The widest line the sketch can print: every count, the angles' extremes (acc in (-180, 180], gyr wrapped).
  size_t widest = 0;
  for (int c = 0; c < 1024; ++c)
    for (float a : {-179.6f, 180.0f})
      for (int pot : {sketch::potRollDeg(c), sketch::potPitchDeg(c)})
        widest = std::max(widest, sketch::lcdLine('R', pot, a, a).size());
  EXPECT_EQ(widest, 16u);  // "R:-127;-180;-180": the display's width exactly
}

TEST(VideoLcd, RefreshedAfterMoreThan200MsOfMillis) {
  // (millis() - t1) > 200: at 250 Hz passes (4 ms) a refresh every 204 ms, at 1 kHz every 201 ms.
  for (const int step_ms : {4, 1}) {
    sketch::Lcd lcd;
    EXPECT_EQ(lcd.line(0).substr(0, 16), "ETALONNAGE EN CO");  // the calibration message until the first refresh
    std::vector<int> refreshes;
    for (int k = 0; k <= 1000 / step_ms; ++k) {
      const double t = 2.0 + k * step_ms / 1000.0;
      if (lcd.pass(t, 36, 29, 34.2f, 26.6f, 29.4f, 26.0f)) refreshes.push_back(k * step_ms);
    }
    ASSERT_GE(refreshes.size(), 4u);
    const int period = step_ms == 4 ? 204 : 201;
    EXPECT_EQ(refreshes[0], period);
    for (size_t i = 1; i < refreshes.size(); ++i) EXPECT_EQ(refreshes[i] - refreshes[i - 1], period);
    EXPECT_EQ(lcd.line(0), "R:36;34;29");
    EXPECT_EQ(lcd.line(1), "T:29;27;26");
  }
}

TEST(VideoLcd, AccelerometerAnglesAreTheSketchsChoiceOne) {
  // Gravity's direction in the body frame for R = Rz Rx Ry: R^T z0. Choice 1 gives the course's roll and pitch back
  // while the board is not upside down, and 180/180 when it is.
  Euler e;
  e.roll = 30 * kDeg;
  e.pitch = -20 * kDeg;
  e.yaw = 70 * kDeg;
  const Eigen::Vector3d f = quatFromEuler(e).conjugate() * Eigen::Vector3d::UnitZ();
  const double fb[3] = {f.x(), f.y(), f.z()};
  double roll, pitch;
  sketch::accelAngles(fb, roll, pitch);
  EXPECT_NEAR(roll, 30, 1e-9);
  EXPECT_NEAR(pitch, -20, 1e-9);
  const double upside_down[3] = {0, 0, -1};
  sketch::accelAngles(upside_down, roll, pitch);
  EXPECT_NEAR(std::fabs(roll), 180, 1e-9);
  EXPECT_NEAR(std::fabs(pitch), 180, 1e-9);
}

TEST(VideoAxes, BodyArrowsPointWhereTheTruthQuaternionTakesTheBodyAxes) {
  World w = loadWorld(imubenchHome() + "/models/rig.xml");
  Euler e;
  e.yaw = 35 * kDeg;
  e.roll = 25 * kDeg;
  e.pitch = -50 * kDeg;
  setJointPosition(w, "yaw", e.yaw);
  setJointPosition(w, "roll", e.roll);
  setJointPosition(w, "pitch", e.pitch);
  mj_forward(w.m.get(), w.d.get());
  const int site = mj_name2id(w.m.get(), mjOBJ_SITE, "imu");
  ASSERT_GE(site, 0);
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(w.m.get(), &scn, 20);
  const char* const labels[3] = {"X_IMU", "Y_IMU", "Z_IMU"};
  ASSERT_EQ(addAxes(&scn, w.d->site_xpos + 3 * site, w.d->site_xmat + 9 * site, 0.05, 0.0015, labels), 6);
  // The rig's joints are the course's Euler angles: the truth is quatFromEuler of them.
  const Eigen::Quaterniond q = quatFromEuler(e);
  const Eigen::Vector3d unit[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  for (int k = 0; k < 3; ++k) {
    const mjvGeom& arrow = scn.geoms[2 * k];
    const mjvGeom& label = scn.geoms[2 * k + 1];
    EXPECT_EQ(arrow.type, mjGEOM_ARROW);
    const Eigen::Vector3d dir(arrow.mat[2], arrow.mat[5], arrow.mat[8]);  // the arrow's own z axis
    EXPECT_LT((dir - q * unit[k]).norm(), 1e-5) << labels[k];
    // MuJoCo draws an arrow half of size[2] long: the drawn arrow is the length asked for.
    EXPECT_NEAR(arrow.size[2] / 2, 0.05, 1e-6);
    EXPECT_STREQ(label.label, labels[k]);
    const Eigen::Vector3d tip(label.pos[0] - w.d->site_xpos[3 * site], label.pos[1] - w.d->site_xpos[3 * site + 1],
                              label.pos[2] - w.d->site_xpos[3 * site + 2]);
    EXPECT_GT(tip.normalized().dot(q * unit[k]), 0.9999) << "the label sits beyond the arrow's tip";
  }
  mjv_freeScene(&scn);
}

TEST(VideoAxes, EveryModelHasItsWorldAxesSiteAtRestInTheWorld) {
  for (const char* model : {"rig", "table", "wedge", "motor_bench", "hand"}) {
    World w = loadWorld(imubenchHome() + "/models/" + model + ".xml");
    const int id = mj_name2id(w.m.get(), mjOBJ_SITE, "axes0");
    ASSERT_GE(id, 0) << model;
    EXPECT_EQ(w.m->site_bodyid[id], 0) << model << ": axes0 must be on the world body (the world axes do not move)";
    EXPECT_GT(w.m->site_size[3 * id], 0.01) << model;
    EXPECT_GT(w.m->site_size[3 * id + 1], 0.01) << model;
  }
}

TEST(VideoCameras, EveryModelHasTheCamerasTheSchemaOffers) {
  // outputs.video.camera is checked at its key against front, top and free: every setup's model must have the two.
  for (const auto& setup : setups()) {
    World w = loadWorld(imubenchHome() + "/models/" + setup.model_file);
    for (const char* cam : {"front", "top"}) EXPECT_GE(mj_name2id(w.m.get(), mjOBJ_CAMERA, cam), 0) << setup.model_file << ": " << cam;
  }
}

namespace {
// Pixels that change when the board turns magenta: where the board is in the frame.
std::vector<int> boardColumns(World& w, const RenderSettings& rs, int& panel) {
  Renderer r(w.m.get(), rs);
  std::vector<unsigned char> a, b;
  Overlay o;
  o.title = "t = 0.00 s";
  o.header.label = "deg";
  o.header.cells[0] = "roll";
  o.rows.push_back({"accelerometer (ghost)", {"+180.0", "-180.0", "+180.0"}});
  o.lcd = true;
  o.lcd_line[0] = "R:-127;-180;-180";
  mj_forward(w.m.get(), w.d.get());
  r.render(w.m.get(), w.d.get(), nullptr, nullptr, o, a);
  const int board = mj_name2id(w.m.get(), mjOBJ_BODY, "board");
  for (int g = 0; g < w.m->ngeom; ++g)
    if (w.m->geom_bodyid[g] == board) {
      w.m->geom_matid[g] = -1;
      const float magenta[4] = {1, 0, 1, 1};
      for (int k = 0; k < 4; ++k) w.m->geom_rgba[4 * g + k] = magenta[k];
    }
  r.render(w.m.get(), w.d.get(), nullptr, nullptr, o, b);
  panel = r.panelWidth();
  std::vector<int> columns;
  for (size_t i = 0; i < a.size(); i += 3) {
    int diff = 0;
    for (int k = 0; k < 3; ++k) diff += std::abs(int(a[i + k]) - int(b[i + k]));
    if (diff > 60) columns.push_back(int((i / 3) % rs.width));
  }
  return columns;
}
}  // namespace

TEST(VideoLayout, TheSidePanelNeverCoversTheBoard) {
  for (const char* scenario : {"rig_sweep", "spin_36dps", "wedge_45", "motor_bench_500rpm", "hand_combined"}) {
    const Scenario s = loadScenario(imubenchHome() + "/scenarios/" + scenario + ".yaml");
    World w = scenarioWorld(s);
    RenderSettings rs;  // 640 x 480, the front camera: the defaults of outputs.video
    int panel = 0;
    const std::vector<int> columns = boardColumns(w, rs, panel);
    EXPECT_GT(panel, 100) << scenario;
    EXPECT_LT(panel, rs.width / 2 + 1) << scenario;
    EXPECT_GT(columns.size(), 30u) << scenario << ": the board must be in the frame";
    for (int x : columns) ASSERT_GE(x, panel) << scenario << ": the board is drawn under the panel";
  }
}

TEST(VideoHud, FrenchUsesTheCoursesTermsAndTheDecimalComma) {
  const Scenario s = loadScenario(imubenchHome() + "/scenarios/rig_sweep.yaml", {"outputs.lang=fr"});
  VideoRecorder v(s, "/nonexistent/video.mp4");  // no frame is drawn: nothing is opened
  TruthSample t;
  t.t = 5.0;
  t.q = quatFromEuler(Euler{});
  const Overlay o = v.overlay(t);
  EXPECT_EQ(o.title, "t = 5,00 s");
  EXPECT_EQ(o.header.cells[0], "ROULIS");
  EXPECT_EQ(o.header.cells[1], "TANGAGE");
  EXPECT_EQ(o.header.cells[2], "LACET");
  ASSERT_GE(o.rows.size(), 3u);
  EXPECT_EQ(o.rows[1].label, "accéléromètre");
  EXPECT_EQ(o.rows[2].label, "gyromètre (Euler)");  // the English panel says "gyro (Euler)"
  Euler locked;
  locked.roll = 89 * kDeg;
  t.q = quatFromEuler(locked);
  const Overlay lo = v.overlay(t);
  ASSERT_EQ(lo.notes.size(), 2u);  // "ROULIS proche de ±90° :" and "TANGAGE, LACET indéfinis"
  EXPECT_NE(lo.notes[0].find("ROULIS proche de ±90°"), std::string::npos);
  EXPECT_NE(lo.notes[1].find("TANGAGE, LACET indéfinis"), std::string::npos);
  const Scenario en = loadScenario(imubenchHome() + "/scenarios/rig_sweep.yaml", {"outputs.lang=en"});
  VideoRecorder ve(en, "/nonexistent/video.mp4");
  EXPECT_EQ(ve.overlay(t).header.cells[0], "roll");
  EXPECT_EQ(ve.overlay(t).title, "t = 5.00 s");
}

TEST(VideoHud, AHalfTurnReadsPlus180AsTheConventionSays) {
  // yaw in (-180, 180]: a half turn (atan2 may give -pi) and a hair above -180 both read +180.0, as in truth.csv.
  const Scenario en = loadScenario(imubenchHome() + "/scenarios/spin_36dps.yaml", {"outputs.lang=en"});
  VideoRecorder v(en, "/nonexistent/video.mp4");
  TruthSample t;
  for (double yaw_deg : {180.0, -180.0, -179.99}) {
    Euler e;
    e.yaw = yaw_deg * kDeg;
    t.q = quatFromEuler(e);
    const Overlay o = v.overlay(t);
    ASSERT_FALSE(o.rows.empty());
    EXPECT_EQ(o.rows[0].cells[2], "+180.0") << yaw_deg;
  }
}

namespace {
// Pixels of a canvas that are not black inside [x0, x1) x [y0, y1).
int inked(const std::vector<unsigned char>& rgb, int width, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = rgb.data() + (static_cast<size_t>(y) * width + x) * 3;
      n += p[0] + p[1] + p[2] > 0;
    }
  return n;
}
}  // namespace

TEST(PanelText, Utf8DecodesTheCoursesLettersAndReplacesBrokenBytes) {
  EXPECT_EQ(decodeUtf8("é°±"), (std::vector<char32_t>{0xE9, 0xB0, 0xB1}));
  EXPECT_EQ(decodeUtf8("a\xC3"), (std::vector<char32_t>{U'a', 0xFFFD}));       // a sequence cut short
  EXPECT_EQ(decodeUtf8("\xC0\xAF"), (std::vector<char32_t>{0xFFFD, 0xFFFD}));  // an overlong '/'
  EXPECT_EQ(decodeUtf8("→"), (std::vector<char32_t>{0x2192}));
}

TEST(PanelText, AccentsAndTheDegreeSignAreDrawnWhereTheyBelong) {
  // The French panel's letters against the bare ones: the same advance for é and e (DejaVu's accented letters are the
  // base letter's width), but the accent is real ink above the x-height, and ° floats above the baseline where o sits.
  PanelFont f(defaultPanelFontPath(), 15);
  const int W = 160, H = 40, base = 28;
  std::vector<unsigned char> a(W * H * 3, 0), b(W * H * 3, 0);
  const float white[3] = {1, 1, 1};
  const auto accented = f.draw(Canvas{a.data(), W, H}, 4, base, "é è à °", white);
  const auto bare = f.draw(Canvas{b.data(), W, H}, 4, base, "e e a o", white);
  EXPECT_NE(a, b);
  ASSERT_EQ(accented.size(), 4u);  // the spaces have no ink
  ASSERT_EQ(bare.size(), 4u);
  const char32_t want[4] = {0xE9, 0xE8, 0xE0, 0xB0};
  for (int k = 0; k < 4; ++k) {
    const PanelFont::GlyphBox& g = accented[k];
    const PanelFont::GlyphBox& p = bare[k];
    EXPECT_EQ(g.code, want[k]);
    // Ink fills a good part of every glyph's box (a drawn glyph, not an empty box or a missing-glyph frame).
    const int area = (g.x1 - g.x0) * (g.y1 - g.y0);
    EXPECT_GT(inked(a, W, g.x0, g.y0, g.x1, g.y1), area / 5) << k;
    if (k < 3) {
      // The letter under the accent is the bare letter's (same bottom); the accent rises above its top and has ink
      // there, in the rows the bare letter leaves empty.
      EXPECT_EQ(g.y1, p.y1) << k;
      EXPECT_LT(g.y0, p.y0 - 2) << k;
      EXPECT_GT(inked(a, W, g.x0, g.y0, g.x1, p.y0 - 1), 2) << k;
      EXPECT_EQ(inked(b, W, p.x0, 0, p.x1, p.y0), 0) << k;
    } else {
      // The degree sign: a small ring up at the cap height, clear of the baseline; o sits on it.
      EXPECT_LT(g.y1, base - 4);
      EXPECT_GE(p.y1, base);
      EXPECT_LT(g.y1 - g.y0, p.y1 - p.y0 + 1);
    }
  }
  EXPECT_EQ(f.width("é"), f.width("e"));
  EXPECT_GT(f.width("é è à °"), 0);
}

TEST(PanelText, AMissingFontIsOneClearError) {
  try {
    PanelFont f("/nonexistent/DejaVuSans.ttf", 15);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/nonexistent/DejaVuSans.ttf"), std::string::npos) << what;
    EXPECT_NE(what.find("fonts-dejavu-core"), std::string::npos) << what;
  }
  // A file that is not a font.
  EXPECT_THROW(PanelFont(imubenchHome() + "/models/rig.xml", 15), std::runtime_error);
  // The renderer says it before making a GL context.
  World w = loadWorld(imubenchHome() + "/models/rig.xml");
  RenderSettings rs;
  rs.font_path = "/nonexistent/DejaVuSans.ttf";
  const int before = Renderer::contextsCreated();
  EXPECT_THROW(Renderer(w.m.get(), rs), std::runtime_error);
  EXPECT_EQ(Renderer::contextsCreated(), before);
}

TEST(VideoHud, TheFrenchPanelsAccentsReachTheFrameAndOnlyThePanel) {
  World w = loadWorld(imubenchHome() + "/models/rig.xml");
  mj_forward(w.m.get(), w.d.get());
  RenderSettings rs;
  rs.width = 480;
  rs.height = 360;
  Renderer r(w.m.get(), rs);
  Overlay o;
  o.title = "t = 0,00 s";
  o.rows.push_back({"accéléromètre", {"+1,0", "-", "-"}});
  std::vector<unsigned char> a, b, a2;
  o.notes = {"é è à °"};
  r.render(w.m.get(), w.d.get(), nullptr, nullptr, o, a);
  r.render(w.m.get(), w.d.get(), nullptr, nullptr, o, a2);
  EXPECT_EQ(a, a2) << "the same panel gives the same bytes";
  o.notes = {"e e a o"};
  r.render(w.m.get(), w.d.get(), nullptr, nullptr, o, b);
  ASSERT_EQ(a.size(), b.size());
  const int pw = r.panelWidth();
  ASSERT_GT(pw, 0);
  int differ = 0;
  for (size_t i = 0; i < a.size(); i += 3)
    if (a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2]) {
      ++differ;
      EXPECT_LT(static_cast<int>((i / 3) % rs.width), pw) << "only the panel changes";
    }
  EXPECT_GT(differ, 10);
}
