#include "app/outputs/video.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim/attitude.h"

namespace imubench {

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
}

void VideoRecorder::onEstimate(const EstimateRow& r) {
  last_est_ = r;
  have_est_ = true;
}

void VideoRecorder::open(World& w) {
  RenderSettings rs;
  rs.width = s_.video.width;
  rs.height = s_.video.height;
  rs.camera = s_.video.track ? "track" : s_.video.camera;
  rs.azimuth_deg = s_.video.azimuth_deg;
  rs.elevation_deg = s_.video.elevation_deg;
  rs.distance_m = s_.video.distance_m;
  rs.high_quality = s_.video.quality == "high";
  renderer_ = std::make_unique<Renderer>(w.m.get(), rs);
  encoder_ = std::make_unique<VideoEncoder>(path_, rs.width, rs.height, s_.video.fps);
}

// Estimator k's roll, pitch, yaw [deg] as the HUD shows them ("-" before its first estimate or without it).
std::string VideoRecorder::angles(size_t k) const {
  char out[48];
  if (!have_est_ || k >= last_est_.q.size()) {
    std::snprintf(out, sizeof(out), "-");
    return out;
  }
  const ImuQuaternion& q = last_est_.q[k];
  const Euler e = eulerFromQuat(toEigen(q));
  std::snprintf(out, sizeof(out), "%+6.1f  %+6.1f  %+7.1f", e.roll / kDeg, e.pitch / kDeg, e.yaw / kDeg);
  return out;
}

void VideoRecorder::hud(const TruthSample& t, std::string& labels, std::string& values, std::string& warning) const {
  const Euler te = eulerFromQuat(t.q);
  char tv[64];
  std::snprintf(tv, sizeof(tv), "%+6.1f  %+6.1f  %+7.1f", te.roll / kDeg, te.pitch / kDeg, te.yaw / kDeg);
  const std::string av = angles(at_index_), gv = angles(ge_index_), fv = angles(ghost_);
  char v[400];
  std::snprintf(v, sizeof(v), "%.2f s\n%s\n%s\n%s\n%s", t.t, tv, av.c_str(), gv.c_str(), fv.c_str());
  labels = "time\ntrue roll, pitch, yaw\naccel\ngyro (Euler)\n" +
           (ghost_ < s_.estimators.size() ? s_.estimators[ghost_].name + " (ghost)" : std::string("-"));
  values = v;
  if (s_.firmware_mode == "pil" && !lcd_.empty()) {  // the LCD's two lines and its backlight
    labels += "\nLCD\n\nbacklight";
    values += "\n" + lcd_;
  }
  bool gclip = false, aclip = false;
  for (int k = 0; k < 3; ++k) {
    gclip |= last_raw_[k] == 32767 || last_raw_[k] == -32768;
    aclip |= last_raw_[3 + k] == 32767 || last_raw_[3 + k] == -32768;
  }
  if (gclip || aclip) warning = std::string("SATURATED:") + (gclip ? " gyro" : "") + (aclip ? " accel" : "");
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
  std::string labels, values, warning;
  hud(t, labels, values, warning);
  double gq[4], gp[3];
  const bool show_ghost = have_est_ && ghost_ < last_est_.q.size();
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
  renderer_->render(w.m.get(), w.d.get(), show_ghost ? gq : nullptr, gp, labels, values, warning, rgb);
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
