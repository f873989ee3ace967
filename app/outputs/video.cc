#include "app/outputs/video.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim/attitude.h"
#include "estimators/rig_pots.h"

namespace imubench {

namespace sketch {

namespace {
// Arduino's round(): half away from zero, on the AVR's float.
int arduinoRound(float x) { return static_cast<int>(x >= 0 ? static_cast<long>(x + 0.5f) : static_cast<long>(x - 0.5f)); }
constexpr int kNoPot = -32768;
}  // namespace

int potRollDeg(int counts) { return arduinoRound(rigPotRollDeg(counts)); }  // the firmware library's line, rounded
int potPitchDeg(int counts) { return arduinoRound(rigPotPitchDeg(counts)); }

std::string print0(float value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return "inf";
  if (value > 4294967040.0f || value < -4294967040.0f) return "ovf";
  std::string out;
  if (value < 0) {
    out = "-";
    value = -value;
  }
  value += 0.5f;
  return out + std::to_string(static_cast<unsigned long>(value));
}

std::string lcdLine(char axis, int pot, float acc_deg, float gyr_deg) {
  std::string s(1, axis);
  s += ':';
  s += pot <= -10000 ? std::string("--") : std::to_string(pot);
  s += ';';
  s += std::isnan(acc_deg) ? std::string("--") : print0(acc_deg);
  s += ';';
  s += std::isnan(gyr_deg) ? std::string("--") : print0(gyr_deg);
  return s;
}

void accelAngles(const double f[3], double& roll_deg, double& pitch_deg) {
  const double h = std::sqrt(f[0] * f[0] + f[2] * f[2]);
  roll_deg = std::atan2(f[1], f[2] >= 0 ? h : -h) / kDeg;
  pitch_deg = std::atan2(-f[0], f[2]) / kDeg;
}

// etalonnage()'s message, until the first refresh (the display holds 40 characters a line and shows 16).
Lcd::Lcd() : line_{"ETALONNAGE EN COURS ", "! Ne pas bouger !     "} {}

bool Lcd::pass(double t_s, int pot_roll, int pot_pitch, float acc_roll, float acc_pitch, float gyr_roll,
               float gyr_pitch) {
  const long long ms = static_cast<long long>(std::floor(t_s * 1000.0 + 1e-6));  // millis()
  if (t1_ms_ < 0) {
    t1_ms_ = ms;  // setup() ends: t1 = millis()
    return false;
  }
  if (ms - t1_ms_ <= 200) return false;
  line_[0] = lcdLine('R', pot_roll, acc_roll, gyr_roll);
  line_[1] = lcdLine('T', pot_pitch, acc_pitch, gyr_pitch);
  t1_ms_ = ms;
  return true;
}

}  // namespace sketch

VideoRecorder::VideoRecorder(const Scenario& s, std::string path)
    : s_(s), path_(std::move(path)), ghost_(s.estimators.size()), at_index_(s.estimators.size()),
      ge_index_(s.estimators.size()),
      total_frames_(static_cast<long long>(std::ceil(s.duration_s * s.video.fps - 1e-9))) {
  for (size_t k = 0; k < s.estimators.size(); ++k) {
    if (s.estimators[k].name == s.video.ghost) ghost_ = k;
    if (s.estimators[k].name == "accel_tilt") at_index_ = k;
    if (s.estimators[k].name == "gyro_euler") ge_index_ = k;
  }
}

VideoRecorder::~VideoRecorder() = default;

void VideoRecorder::onImu(const ImuRow& r) {
  for (int k = 0; k < 3; ++k) {
    last_raw_[k] = r.raw_g[k];
    last_raw_[3 + k] = r.raw_a[k];
  }
  has_pots_ = r.has_pots;
  pot_counts_[0] = r.pot_roll;
  pot_counts_[1] = r.pot_pitch;
}

void VideoRecorder::onEstimate(const EstimateRow& r) {
  last_est_ = r;
  have_est_ = true;
  // The sketch's LCD pass: the accelerometer's angles from the direction accel_tilt found (the specific force in the
  // body frame, R^T z0), the gyro's as gyro_euler sums them (its own angles; its quaternion where they are unknown).
  float acc[2] = {NAN, NAN}, gyr[2] = {NAN, NAN};
  if (at_index_ < r.q.size()) {
    const ImuQuaternion& q = r.q[at_index_];
    const Eigen::Vector3d f = Eigen::Quaterniond(q.w, q.x, q.y, q.z).conjugate() * Eigen::Vector3d::UnitZ();
    const double fb[3] = {f.x(), f.y(), f.z()};
    double roll, pitch;
    sketch::accelAngles(fb, roll, pitch);
    acc[0] = static_cast<float>(roll);
    acc[1] = static_cast<float>(pitch);
  }
  if (ge_index_ < r.own.size()) {
    gyr[0] = r.own[ge_index_].roll;
    gyr[1] = r.own[ge_index_].pitch;
  } else if (ge_index_ < r.q.size()) {
    const ImuQuaternion& q = r.q[ge_index_];
    const Euler e = eulerFromQuat(Eigen::Quaterniond(q.w, q.x, q.y, q.z));
    gyr[0] = static_cast<float>(e.roll / kDeg);
    gyr[1] = static_cast<float>(e.pitch / kDeg);
  }
  const int none = -32768;
  sketch_lcd_.pass(r.t, has_pots_ ? sketch::potRollDeg(pot_counts_[0]) : none,
                   has_pots_ ? sketch::potPitchDeg(pot_counts_[1]) : none, acc[0], acc[1], gyr[0], gyr[1]);
}

void VideoRecorder::open(World& w) {
  RenderSettings rs;
  rs.width = s_.video.width;
  rs.height = s_.video.height;
  rs.camera = s_.video.track ? "track" : s_.video.camera;
  rs.azimuth_deg = s_.video.azimuth_deg;
  rs.elevation_deg = s_.video.elevation_deg;
  rs.distance_m = s_.video.distance_m;
  rs.high_quality = s_.video.quality == VideoQuality::high;
  renderer_ = std::make_unique<Renderer>(w.m.get(), rs);
  encoder_ = std::make_unique<VideoEncoder>(path_, rs.width, rs.height, s_.video.fps);
}

namespace {
// "+59.9" / "+59,9", "-0.0" never (number() drops the sign of a zero).
// An angle in the convention's (-180, 180] at one decimal: what would print as -180.0 (atan2 of -pi) is +180.0, as in
// the CSVs (CsvWriter::angle).
std::string signedAngle(Lang lang, double deg) {
  if (std::isfinite(deg) && std::nearbyint(deg * 10) <= -1800) deg += 360;
  std::string v = number(lang, deg, 1);
  return v[0] == '-' ? v : "+" + v;
}
}  // namespace

// Estimator k's roll, pitch, yaw [deg] in the course convention ("-" before its first estimate or without it; no yaw
// for an estimator without a heading).
HudRow VideoRecorder::angles(const std::string& label, size_t k, bool heading) const {
  HudRow row;
  row.label = label;
  if (!have_est_ || k >= last_est_.q.size()) {
    for (auto& c : row.cells) c = "-";
    return row;
  }
  const ImuQuaternion& q = last_est_.q[k];
  const Euler e = eulerFromQuat(toEigen(q));
  row.cells[0] = signedAngle(s_.lang, e.roll / kDeg);
  row.cells[1] = signedAngle(s_.lang, e.pitch / kDeg);
  row.cells[2] = heading ? signedAngle(s_.lang, e.yaw / kDeg) : "-";
  return row;
}

Overlay VideoRecorder::overlay(const TruthSample& t) const {
  const Lang L = s_.lang;
  Overlay o;
  o.title = "t = " + number(L, t.t, 2) + " s";
  if (answer_free_) {
    o.legend = tr(L, "X red  Y green  Z blue", "X rouge  Y vert  Z bleu");
    return o;
  }
  o.header.label = tr(L, "deg", "degrés");
  o.header.cells[0] = tr(L, "roll", "ROULIS");
  o.header.cells[1] = tr(L, "pitch", "TANGAGE");
  o.header.cells[2] = tr(L, "yaw", "LACET");
  const Euler te = eulerFromQuat(t.q);
  HudRow truth;
  truth.label = tr(L, "true", "vrai");
  truth.cells[0] = signedAngle(L, te.roll / kDeg);
  truth.cells[1] = signedAngle(L, te.pitch / kDeg);
  truth.cells[2] = signedAngle(L, te.yaw / kDeg);
  o.rows.push_back(truth);
  // Rows for the estimators this run has (a PIL sketch runs its own three).
  if (at_index_ < s_.estimators.size()) o.rows.push_back(angles(tr(L, "accelerometer", "accéléromètre"), at_index_, false));
  if (ge_index_ < s_.estimators.size())
    o.rows.push_back(angles(tr(L, "gyro (Euler)", "gyromètre (Euler)"), ge_index_, true));
  if (ghost_ < s_.estimators.size())
    o.rows.push_back(angles(s_.estimators[ghost_].name + tr(L, " (ghost)", " (orange)"), ghost_, true));
  // Where the course convention has no pitch or yaw: roll at +-90 deg (the middle angle).
  if (std::fabs(te.roll / kDeg) > 85.0) {  // two short lines: the panel is a third of the frame
    o.notes.push_back(tr(L, "roll near ±90°:", "ROULIS proche de ±90° :"));
    o.notes.push_back(tr(L, "pitch and yaw undefined", "TANGAGE, LACET indéfinis"));
  }
  bool gclip = false, aclip = false;
  for (int k = 0; k < 3; ++k) {
    gclip |= last_raw_[k] == 32767 || last_raw_[k] == -32768;
    aclip |= last_raw_[3 + k] == 32767 || last_raw_[3 + k] == -32768;
  }
  if (gclip || aclip)
    o.notes.push_back(std::string(tr(L, "SATURATED:", "SATURÉ :")) + (gclip ? tr(L, " gyro", " gyromètre") : "") +
                      (aclip ? tr(L, " accel", " accéléromètre") : ""));
  o.lcd = true;
  if (s_.firmware_mode == FirmwareMode::pil) {
    // The sketch on the emulated Uno drew it: its two lines, then "rgb r,g,b" (the PCA9633's PWM).
    o.lcd_caption = tr(L, "LCD (sketch on the Uno)", "LCD (programme sur l'Uno)");
    const size_t a = lcd_.find('\n'), b = a == std::string::npos ? a : lcd_.find('\n', a + 1);
    if (b != std::string::npos) {
      o.lcd_line[0] = lcd_.substr(0, a);
      o.lcd_line[1] = lcd_.substr(a + 1, b - a - 1);
      int rgb[3] = {0, 0, 0};
      if (std::sscanf(lcd_.c_str() + b + 1, "rgb %d,%d,%d", &rgb[0], &rgb[1], &rgb[2]) == 3)
        for (int k = 0; k < 3; ++k) o.lcd_backlight[k] = 0.06f + 0.9f * rgb[k] / 255.0f;
    } else {
      for (float& c : o.lcd_backlight) c = 0.06f;  // nothing written yet: the backlight is off
    }
  } else {
    o.lcd_caption = tr(L, "LCD: pot;acc;gyr (sketch)", "LCD du support : pot;acc;gyr");
    o.lcd_line[0] = sketch_lcd_.line(0);
    o.lcd_line[1] = sketch_lcd_.line(1);
  }
  o.legend = tr(L, "X red  Y green  Z blue", "X rouge  Y vert  Z bleu");
  o.caption = scenarioDescription(s_, L);
  return o;
}

void VideoRecorder::progress() const {
  if (!line_.active() || (encoder_->frames() % 10 != 0 && encoder_->frames() != total_frames_)) return;
  const double fps = encoder_->frames() / std::max(render_wall_, 1e-9);
  line_.show("video: frame %lld/%lld  %.0f fps  ETA %.0f s   ", encoder_->frames(), total_frames_, fps,
             (total_frames_ - encoder_->frames()) / std::max(fps, 1e-9));
}

void VideoRecorder::frame(World& w, const TruthSample& t) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!renderer_) open(w);
  const Overlay o = overlay(t);
  double gq[4], gp[3];
  const bool show_ghost = have_est_ && ghost_ < last_est_.q.size() && !answer_free_;
  if (show_ghost) {
    const ImuQuaternion& q = last_est_.q[ghost_];
    gq[0] = q.w;
    gq[1] = q.x;
    gq[2] = q.y;
    gq[3] = q.z;
    const int site = mj_name2id(w.m.get(), mjOBJ_SITE, "imu");
    for (int k = 0; k < 3; ++k) gp[k] = w.d->site_xpos[3 * site + k];
  }
  std::vector<unsigned char> rgb;
  renderer_->render(w.m.get(), w.d.get(), show_ghost ? gq : nullptr, gp, o, rgb);
  encoder_->write(rgb);
  render_wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress();
}

void VideoRecorder::close() {
  if (!encoder_) return;
  encoder_->close();
  line_.done();
}

long long VideoRecorder::frames() const { return encoder_ ? encoder_->frames() : 0; }
double VideoRecorder::fps() const { return frames() / std::max(render_wall_, 1e-9); }

}  // namespace imubench
