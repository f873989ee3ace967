#include "app/verbs/live.h"

#include <jpeglib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "app/outputs/sinks.h"
#include "app/outputs/sketch_score.h"
#include "app/pipeline/serial_table.h"
#include "app/util/lang.h"
#include "app/util/run_dir.h"
#include "app/util/text.h"
#include "estimators/accel_tilt.h"
#include "estimators/rig_pots.h"
#include "app/verbs/run.h"
#include "sim/attitude.h"
#include "sim/render.h"
#include "sim/sine.h"

namespace imubench {

namespace {

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A frame as JPEG (libjpeg-turbo), quality 85: about 40 kB for 640x480, encoded in a few milliseconds.
std::string encodeJpeg(const std::vector<unsigned char>& rgb, int width, int height) {
  jpeg_compress_struct c;
  jpeg_error_mgr err;
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  unsigned char* buf = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&c, &buf, &size);
  c.image_width = static_cast<JDIMENSION>(width);
  c.image_height = static_cast<JDIMENSION>(height);
  c.input_components = 3;
  c.in_color_space = JCS_RGB;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 85, TRUE);
  jpeg_start_compress(&c, TRUE);
  while (c.next_scanline < c.image_height) {
    JSAMPROW row = const_cast<unsigned char*>(rgb.data() + static_cast<size_t>(c.next_scanline) * width * 3);
    jpeg_write_scanlines(&c, &row, 1);
  }
  jpeg_finish_compress(&c);
  std::string out(reinterpret_cast<const char*>(buf), size);
  jpeg_destroy_compress(&c);
  std::free(buf);
  return out;
}

// A finite number from a JSON value, or the request's error naming `what`.
double jsonNumber(const nlohmann::json& v, const std::string& what) {
  if (!v.is_number()) throw LiveRequestError(what + msgText(": expected a number", " : un nombre est attendu"));
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw LiveRequestError(what + msgText(": not a finite number", " : pas un nombre fini"));
  return x;
}

nlohmann::json angleOrNull(double deg) { return std::isfinite(deg) ? nlohmann::json(deg) : nlohmann::json(nullptr); }

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f.flush()) throw std::runtime_error(tmp + msgText(": cannot write", " : écriture impossible"));
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

// The hand's pose in the live lab: six coordinates (x, y, z from the start position [m]; roll, pitch, yaw of the course's
// R = Rz(yaw) Rx(roll) Ry(pitch)), each a sum of one rate piece per tick with the motion driver's smoothed edges
// (half-width half a tick), so the hand moves as a joint of the rig would. Appended on the physics thread, read there by
// the pose servo and by the recording's thread (hence the lock).
class LivePose : public PoseSource {
 public:
  LivePose(double tick_s, const Eigen::Vector3d& p0) : T_(tick_s), p0_(p0) {}
  double start() const override { return 0; }
  double end() const override { return 1e6; }
  PoseSample at(double t) const override {
    std::lock_guard<std::mutex> lock(mu_);
    std::array<double, 6> c{};
    const long long n = static_cast<long long>(v_.size());
    const long long k = std::clamp(static_cast<long long>(std::floor(t / T_)), 0LL, n);
    // Ticks before k - 1 are over (an edge reaches half a tick past its boundary): their displacement is the prefix sum.
    const long long lo = std::max(0LL, k - 1), hi = std::min(n - 1, k + 1);
    if (lo > 0 || n > 0) c = sum_[static_cast<size_t>(std::min(lo, n))];
    for (long long m = lo; m <= hi; ++m) {
      const double on = smoothedRateStep(t - m * T_, T_ / 2).p, off = smoothedRateStep(t - (m + 1) * T_, T_ / 2).p;
      for (int i = 0; i < 6; ++i) c[i] += v_[static_cast<size_t>(m)][i] * (on - off);
    }
    PoseSample s;
    s.t = t;
    s.p = p0_ + Eigen::Vector3d(c[0], c[1], c[2]);
    s.q = quatFromEuler({c[3], c[4], c[5]});
    return s;
  }
  void append(const std::array<double, 6>& v) {
    std::lock_guard<std::mutex> lock(mu_);
    if (sum_.empty()) sum_.push_back({});
    std::array<double, 6> next = sum_.back();
    for (int i = 0; i < 6; ++i) next[i] += v[i] * T_;
    v_.push_back(v);
    sum_.push_back(next);
  }

 private:
  const double T_;
  const Eigen::Vector3d p0_;
  mutable std::mutex mu_;
  std::vector<std::array<double, 6>> v_;    // each tick's rates (m/s, rad/s)
  std::vector<std::array<double, 6>> sum_;  // sum_[k]: the displacement of ticks 0..k-1
};

LiveLab::LiveLab(const Scenario& in, const LiveOptions& o) : orig_(in), s_(in), o_(o) {
  s_.duration_s = 1e6;  // no end: the person stops it
  s_.temp_end_c = s_.temp_start_c;
  s_.blend_s = o_.tick_s;
  s_.motion.clear();
  MotionSpec first;
  first.kind = MotionKind::hold;
  first.duration_s = o_.tick_s;
  if (s_.setup == SetupKind::hand) {
    // The hand follows one endless pose segment, the live pose, from flat at 1 m (where a hand scenario starts).
    pose_ = std::make_shared<LivePose>(o_.tick_s, MotionDriver::startPose({}).p);
    pose_->append({});  // the first tick at rest, as the other setups' first hold
    first.kind = MotionKind::trajectory;
    first.duration_s = s_.duration_s;
    first.track = pose_;
  }
  planned_end_ = o_.tick_s;
  s_.motion.push_back(first);
  s_.video.enabled = false;
  s_.presses.clear();
  const World w = scenarioWorld(s_);
  if (s_.setup == SetupKind::hand) {
    static const char* const kCoordinates[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
    for (int i = 0; i < 6; ++i) {
      JointState j;
      j.name = kCoordinates[i];
      j.hinge = i >= 3;
      j.min = j.hinge ? -180 : -kHandReachM;
      j.max = j.hinge ? 180 : kHandReachM;
      if (i == 3) j.min = -85, j.max = 85;  // roll is the middle angle: gimbal lock at +-90
      joints_.push_back(j);
    }
  }
  for (const SetupJoint& sj : setupInfo(s_.setup).joints) {
    JointState j;
    j.name = sj.name;
    j.hinge = sj.hinge;
    for (const auto& c : s_.control)
      if (c.first == j.name) j.velocity = c.second == JointControl::velocity;
    j.movable = std::find(s_.locked.begin(), s_.locked.end(), j.name) == s_.locked.end();
    for (const auto& v : s_.start)
      if (v.joint == j.name) j.target = j.plan = j.actual = v.si;
    const DrivenJoint* dj = w.joint(j.name);
    j.qpos = dj ? dj->qpos : -1;
    const bool limited = dj && w.m->jnt_limited[dj->joint];
    if (j.velocity) {
      j.min = -kLiveMotorMaxDps, j.max = kLiveMotorMaxDps, j.target = 0;
    } else if (j.hinge) {
      j.min = limited ? w.m->jnt_range[2 * dj->joint] / kDeg : -180;
      j.max = limited ? w.m->jnt_range[2 * dj->joint + 1] / kDeg : 180;
    } else {
      j.min = limited ? w.m->jnt_range[2 * dj->joint] : -0.4;
      j.max = limited ? w.m->jnt_range[2 * dj->joint + 1] : 0.4;
    }
    joints_.push_back(j);
  }
  est_.assign(s_.estimators.size(), {NAN, NAN, NAN});
  if (const char* load = std::getenv("IMUBENCH_LIVE_LOAD_US")) load_us_ = std::max(0.0, std::atof(load));

  hooks_.truth = [this](const TruthSample& t) {
    std::lock_guard<std::mutex> lock(mu_);
    truth_ = t;
    sim_t_ = t.t;
    const double h = s_.timestep_s;
    if (recordingNow() && t.t > rec_t0_ - h / 2) {
      if (rec_ == Rec::stopping && t.t > rec_t1_ - h / 2) {
        rec_ = Rec::stopped;
        rec_cv_.notify_all();
      } else {
        rec_truth_.push_back(t);
      }
    }
  };
  hooks_.imu = [this](const ImuRow& r) {
    std::lock_guard<std::mutex> lock(mu_);
    imu_ = r;
    have_imu_ = true;
  };
  hooks_.estimate = [this](const EstimateRow& r) {
    std::lock_guard<std::mutex> lock(mu_);
    for (size_t k = 0; k < r.q.size() && k < est_.size(); ++k) {
      const Eigen::Quaterniond q = toEigen(r.q[k]);
      if (!scorable(q)) continue;
      const Euler e = eulerFromQuat(q.normalized());
      est_[k] = {e.roll / kDeg, e.pitch / kDeg, e.yaw / kDeg};
    }
  };
  hooks_.lcd = [this](const std::string& text) {
    std::lock_guard<std::mutex> lock(mu_);
    lcd_ = text;
  };
  hooks_.serial = [this](const SimStats::SerialLine& l) {
    std::lock_guard<std::mutex> lock(mu_);
    serial_.push_back({l, parseSerialLine(l.text)});
    if (serial_.size() > 50) serial_.pop_front();
    ++serial_total_;
    if (recordingNow() && l.t >= rec_t0_) rec_serial_.push_back(l);
  };
  hooks_.frame_hz = o_.frame_hz;
  hooks_.frame = [this](World& view, const TruthSample& t) {
    std::lock_guard<std::mutex> lock(frame_mu_);
    if (!view_model_) view_model_.reset(mj_copyModel(nullptr, view.m.get()));
    frame_qpos_.assign(view.d->qpos, view.d->qpos + view.m->nq);
    frame_qpos_t_ = t.t;
    {
      std::lock_guard<std::mutex> state(mu_);
      for (auto& j : joints_)
        if (j.qpos >= 0 && j.qpos < view.m->nq) j.actual = view.d->qpos[j.qpos];
    }
    ++frame_qpos_n_;
    frame_cv_.notify_all();
  };
  live_.step = [this](double t, const World& w, MotionDriver& d) { return physicsStep(t, w, d); };
  live_.presses = [this](double t, std::vector<Scenario::Press>& out) {
    std::lock_guard<std::mutex> lock(mu_);
    for (auto p : presses_) {
      p.at_s = t;
      out.push_back(p);
      if (recordingNow() && t >= rec_t0_) rec_presses_.push_back({p.pin, t - rec_t0_, p.hold_s});
    }
    presses_.clear();
  };
  live_.batch_steps = 5;
  hooks_.live = &live_;
}

LiveLab::~LiveLab() { stop(); }

void LiveLab::start() {
  sim_thread_ = std::thread([this] { runSimulation(); });
  if (o_.render) render_thread_ = std::thread([this] { renderLoop(); });
}

void LiveLab::stop() {
  stop_ = true;
  frame_cv_.notify_all();
  jpeg_cv_.notify_all();
  rec_cv_.notify_all();
  if (sim_thread_.joinable()) sim_thread_.join();
  if (render_thread_.joinable()) render_thread_.join();
}

std::string LiveLab::failure() const {
  std::lock_guard<std::mutex> lock(mu_);
  return failure_;
}

void LiveLab::runSimulation() {
  try {
    simulate(s_, hooks_);
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mu_);
    failure_ = e.what();
  }
  stop_ = true;
  frame_cv_.notify_all();
  jpeg_cv_.notify_all();
  rec_cv_.notify_all();
}

bool LiveLab::recording() const {
  std::lock_guard<std::mutex> lock(mu_);
  return rec_ != Rec::off;
}

bool LiveLab::recordingNow() const {
  return rec_ == Rec::on || rec_ == Rec::stop_requested || rec_ == Rec::stopping;
}

bool LiveLab::physicsStep(double t, const World& w, MotionDriver& driver) {
  if (stop_) return false;
  if (load_us_ > 0) {  // a machine too slow for real time, made on purpose (the test of the slowdown)
    const double until = wallNow() + load_us_ * 1e-6;
    while (wallNow() < until) {
    }
  }
  pace(t);
  // The next tick is planned while the current one still has more than a rate edge's half-width to go.
  const double h = w.m->opt.timestep;
  while (planned_end_ - t < o_.tick_s / 2 + 1.5 * h) planTick(w, driver);
  return true;
}

// Simulated time follows the wall clock: the physics waits when it is ahead; when it falls more than 0.1 s behind, the
// clock's origin moves (the simulation slows down rather than skipping time to catch up).
void LiveLab::pace(double t) {
  static constexpr double kMaxLag = 0.1;
  double now = wallNow();
  std::unique_lock<std::mutex> lock(mu_);
  if (rt_window_.empty()) wall_origin_ = now - t;
  const double ahead = wall_origin_ + t - now;
  if (ahead > 0.002) {
    lock.unlock();
    std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    now = wallNow();
    lock.lock();
  } else if (-ahead > kMaxLag) {
    wall_origin_ = now - t - kMaxLag;
    last_slowdown_wall_ = now;
  }
  if (rt_window_.empty() || now - rt_window_.back().first >= 0.05) {
    rt_window_.emplace_back(now, t);
    while (rt_window_.size() > 2 && now - rt_window_.front().first > 1.0) rt_window_.pop_front();
    const double dw = now - rt_window_.front().first;
    if (dw > 0.2) rt_factor_ = (t - rt_window_.front().second) / dw;
  }
}

double LiveLab::toUnit(const JointState& j, double si) const { return j.hinge ? si / kDeg : si; }

bool LiveLab::shakeable() const {
  return !pose_ && std::any_of(joints_.begin(), joints_.end(),
                               [](const JointState& x) { return x.movable && !x.velocity && x.name != "yaw"; });
}

void LiveLab::planTick(const World& w, MotionDriver& driver) {
  std::lock_guard<std::mutex> lock(mu_);
  const double T = o_.tick_s;
  const double t0 = planned_end_;
  // The recording's ends fall on tick boundaries: its motion is exactly the segments appended in between.
  if (rec_ == Rec::starting) {
    rec_ = Rec::on;
    rec_t0_ = t0;
    rec_start_.clear();
    rec_started_moving_ = false;
    for (const auto& j : joints_) {
      // A joint in velocity control starts where it is (its reference's angle is not servoed: the truth's).
      const double at = j.velocity ? j.actual : j.plan;
      if (!pose_) rec_start_.push_back({j.name + (j.hinge ? "_deg" : "_m"), j.name, toUnit(j, at), at});
      rec_started_moving_ = rec_started_moving_ || j.v != 0;
    }
    rec_motion_.clear();
    rec_truth_.clear();
    rec_serial_.clear();
    rec_presses_.clear();
    rec_cv_.notify_all();
  }
  Segment seg;
  MotionSpec spec;
  const bool at_rest = std::all_of(joints_.begin(), joints_.end(), [](const JointState& j) { return j.v == 0; });
  if (!impulses_.empty() && at_rest && !pose_) {
    // A shake or a tap: a sine on the setup's joints, about where they are (it ends where it began, at rest).
    const bool shake = impulses_.front().kind == "shake";
    impulses_.pop_front();
    seg.freq_hz = spec.freq_hz = shake ? 2.5 : 12;
    seg.duration = spec.duration_s = shake ? 1.5 : 0.25;
    spec.kind = MotionKind::sine;
    for (const auto& j : joints_) {
      if (!j.movable || j.velocity) continue;
      const bool tap_joint = j.name == "pitch" || j.name == "x";
      if (!shake && !tap_joint) continue;
      if (shake && j.name == "yaw") continue;
      // The shake within the hand's 3600 deg/s^2 and 4 m/s^2 (2.92 A w^2 in its fades: 2880 deg/s^2, 3.6 m/s^2); a
      // tap is an impact.
      const double amp = j.hinge ? (shake ? 4.0 : 0.5) : (shake ? 0.005 : 0.001);
      seg.commands.push_back({j.name, PieceKind::Sine, j.hinge ? amp * kDeg : amp});
      spec.values.push_back({j.name + (j.hinge ? "_deg" : "_m"), j.name, amp, j.hinge ? amp * kDeg : amp});
    }
    spec.fade_s = seg.fade_s = defaultSineFade(seg.freq_hz, seg.duration);
  } else {
    seg.duration = spec.duration_s = T;
    spec.kind = MotionKind::rate;
    for (auto& j : joints_) {
      if (!j.movable) continue;
      const double vmax = j.velocity ? kLiveMotorMaxDps * kDeg : j.hinge ? kLiveMaxRateDps * kDeg : kLiveMaxRateMps;
      const double amax = j.hinge ? kLiveMaxAccelDps2 * kDeg : kLiveMaxAccelMps2;
      // The velocity changes over one tick through the driver's smootherstep edge, whose peak slope is 15/8 of the
      // mean: so a tick's change of speed is at most amax T / 1.875.
      const double dv = amax * T / 1.875;
      double want = 0;
      if (j.velocity) {
        want = std::clamp(j.target, -vmax, vmax);
      } else {
        const double e = j.target - j.plan, a = std::fabs(e);
        // The fastest speed from which braking by dv a tick still stops within |e|: T v^2 / (2 dv) + T v / 2 = |e|.
        const double brake = dv * (std::sqrt(0.25 + 2 * a / (T * dv)) - 0.5);
        want = std::copysign(std::min({vmax, a / T, brake}), e);
      }
      double v = std::clamp(want, j.v - dv, j.v + dv);
      if (std::fabs(v) < 1e-12) v = 0;
      j.v = v;
      if (!j.velocity) j.plan += v * T;
      if (v != 0) {
        seg.commands.push_back({j.name, PieceKind::Rate, v});
        spec.values.push_back({j.name + (j.hinge ? "_dps" : "_mps"), j.name, j.hinge ? v / kDeg : v, v});
      }
    }
    if (spec.values.empty()) spec.kind = MotionKind::hold;
  }
  if (pose_) {
    std::array<double, 6> v{};
    for (size_t i = 0; i < 6 && i < joints_.size(); ++i) v[i] = joints_[i].v;
    pose_->append(v);
  } else {
    driver.append(w, seg);
  }
  planned_end_ += seg.duration;
  if (rec_ == Rec::on || rec_ == Rec::stop_requested) {  // the tick that the stop ends on is the recording's last
    // Consecutive equal segments make one (the same reference: every piece lasts at least blend_s, so no edge moves).
    MotionSpec* last = rec_motion_.empty() ? nullptr : &rec_motion_.back();
    auto same = [](const MotionSpec& a, const MotionSpec& b) {
      if (a.kind != b.kind || a.kind == MotionKind::sine || a.values.size() != b.values.size()) return false;
      for (size_t k = 0; k < a.values.size(); ++k)
        if (a.values[k].joint != b.values[k].joint || a.values[k].si != b.values[k].si) return false;
      return true;
    };
    if (last && same(*last, spec))
      last->duration_s += spec.duration_s;
    else
      rec_motion_.push_back(spec);
  }
  if (rec_ == Rec::on && planned_end_ - rec_t0_ >= kLiveMaxRecordS) rec_ = Rec::stop_requested;  // ends; a stop says
  if (rec_ == Rec::stop_requested) {
    rec_ = Rec::stopping;
    rec_t1_ = planned_end_;
    rec_cv_.notify_all();
  }
}

void LiveLab::renderLoop() {
  try {
    std::unique_ptr<Renderer> renderer;
    World view;
    long long seen = 0;
    std::vector<unsigned char> rgb;
    RenderSettings rs;
    rs.width = o_.frame_width;
    rs.height = o_.frame_height;
    rs.camera = s_.video.track ? "track" : s_.video.camera;
    rs.azimuth_deg = s_.video.azimuth_deg;
    rs.elevation_deg = s_.video.elevation_deg;
    rs.distance_m = s_.video.distance_m;
    rs.panel = false;
    for (;;) {
      double t = 0;
      {
        std::unique_lock<std::mutex> lock(frame_mu_);
        frame_cv_.wait(lock, [&] { return stop_ || frame_qpos_n_ > seen; });
        if (stop_) return;
        if (!view.m) {
          view.m.reset(mj_copyModel(nullptr, view_model_.get()));
          view.d.reset(mj_makeData(view.m.get()));
        }
        std::copy(frame_qpos_.begin(), frame_qpos_.end(), view.d->qpos);
        seen = frame_qpos_n_;
        t = frame_qpos_t_;
      }
      if (!renderer) renderer = std::make_unique<Renderer>(view.m.get(), rs);
      const double w0 = wallNow();
      mj_forward(view.m.get(), view.d.get());
      renderer->render(view.m.get(), view.d.get(), nullptr, nullptr, Overlay{}, rgb);
      const double w1 = wallNow();
      std::string jpeg = encodeJpeg(rgb, rs.width, rs.height);
      const double w2 = wallNow();
      std::lock_guard<std::mutex> lock(frame_mu_);
      render_ms_ = render_ms_ == 0 ? 1e3 * (w1 - w0) : 0.9 * render_ms_ + 0.1e3 * (w1 - w0);
      encode_ms_ = encode_ms_ == 0 ? 1e3 * (w2 - w1) : 0.9 * encode_ms_ + 0.1e3 * (w2 - w1);
      jpeg_.swap(jpeg);
      jpeg_t_ = t;
      ++jpeg_n_;
      jpeg_cv_.notify_all();
    }
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mu_);
    failure_ = std::string(msgText("the 3-D view: ", "la vue 3D : ")) + e.what();
  }
}

bool LiveLab::frame(std::string& jpeg, long long& number, double& t, long long after, double timeout_s) const {
  std::unique_lock<std::mutex> lock(frame_mu_);
  if (timeout_s > 0)
    jpeg_cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return stop_ || jpeg_n_ > after; });
  if (jpeg_n_ == 0 || jpeg_n_ <= after) return false;
  jpeg = jpeg_;
  number = jpeg_n_;
  t = jpeg_t_;
  return true;
}

nlohmann::json LiveLab::info() const {
  const Lang L = s_.lang;
  nlohmann::json j;
  j["setup"] = setupName(s_.setup);
  j["scenario"] = s_.name;
  j["description"] = scenarioDescription(s_, L);
  j["lang"] = langName(L);
  j["joints"] = nlohmann::json::array();
  std::lock_guard<std::mutex> lock(mu_);
  for (const auto& js : joints_) {
    if (!js.movable) continue;
    const char* unit = js.velocity ? "deg/s" : js.hinge ? "deg" : "m";
    j["joints"].push_back({{"name", js.name}, {"unit", unit}, {"min", js.min}, {"max", js.max},
                           {"step", js.hinge || js.velocity ? 0.5 : 0.001}, {"value", toUnit(js, js.target)}});
  }
  j["estimators"] = nlohmann::json::array();
  for (const auto& e : s_.estimators) j["estimators"].push_back(e.name);
  const bool pil = s_.firmware_mode == FirmwareMode::pil;
  j["sketch"] = pil;
  j["buttons"] = nlohmann::json::array();
  if (pil) {
    j["buttons"].push_back({{"pin", 4}, {"label", tr(L, "D4 recalibrate", "D4 recalibrer")}});
    j["buttons"].push_back({{"pin", 5}, {"label", tr(L, "D5 filter", "D5 filtre")}});
  }
  j["impulses"] = nlohmann::json::array();
  if (shakeable()) j["impulses"] = {"shake", "tap"};
  j["frame"] = {{"width", o_.frame_width}, {"height", o_.frame_height}, {"hz", o_.frame_hz}, {"enabled", o_.render},
                {"after", true}};  // GET api/frame.jpg?after=N waits for the next frame
  j["tick_s"] = o_.tick_s;
  return j;
}

nlohmann::json LiveLab::state() const {
  nlohmann::json j;
  {
    std::lock_guard<std::mutex> frames(frame_mu_);
    j["frame"] = jpeg_n_;  // the latest frame's number (api/frame.jpg)
    j["render_ms"] = render_ms_;  // the view's cost: drawing a frame, and its JPEG (moving averages)
    j["encode_ms"] = encode_ms_;
  }
  std::lock_guard<std::mutex> lock(mu_);
  j["t_s"] = sim_t_;
  j["realtime_factor"] = rt_factor_;
  j["keeping_up"] = wallNow() - last_slowdown_wall_ > 2.0;
  const Euler e = eulerFromQuat(truth_.q);
  const Eigen::Quaterniond q = canonical(truth_.q);
  j["truth"] = {{"roll_deg", e.roll / kDeg}, {"pitch_deg", e.pitch / kDeg}, {"yaw_deg", e.yaw / kDeg},
                {"q", {q.w(), q.x(), q.y(), q.z()}}};
  nlohmann::json joints = nlohmann::json::object(), targets = nlohmann::json::object();
  for (const auto& js : joints_) {
    targets[js.name] = std::round(toUnit(js, js.target) * 1e9) / 1e9;
    // Where the joint is (a speed for one in velocity control: the planned one): the truth's joints every step, the
    // others as the last frame had them.
    double value = js.velocity ? js.v : pose_ ? js.plan : js.actual;  // the hand's body is exactly at its reference
    static const char* const kTruthJoints[3] = {"yaw", "roll", "pitch"};
    for (int k = 0; k < 3; ++k)
      if (js.name == kTruthJoints[k] && truth_.has_joint[k] && !js.velocity) value = truth_.joints[k];
    joints[js.name] = toUnit(js, value);
  }
  j["joints"] = joints;
  j["targets"] = targets;
  j["calibrating"] = s_.firmware_mode == FirmwareMode::host && s_.calibration_samples > 0 && !(have_imu_ && imu_.calibrated);
  if (have_imu_) {
    const float* a = imu_.calibrated ? imu_.cal_a_g : imu_.a_g;
    float roll = 0, pitch = 0;
    accelTiltAngles(1, ImuVector{a[0], a[1], a[2]}, &roll, &pitch);
    j["accel"] = {{"roll_deg", roll}, {"pitch_deg", pitch}};
    j["pots"] = imu_.has_pots ? nlohmann::json{{"roll_deg", rigPotRollDeg(imu_.pot_roll)},
                                               {"pitch_deg", rigPotPitchDeg(imu_.pot_pitch)}}
                              : nlohmann::json(nullptr);
  } else {
    j["accel"] = nullptr;
    j["pots"] = nullptr;
  }
  nlohmann::json est = nlohmann::json::object();
  for (size_t k = 0; k < est_.size(); ++k)
    est[s_.estimators[k].name] = {{"roll_deg", angleOrNull(est_[k][0])}, {"pitch_deg", angleOrNull(est_[k][1])},
                                  {"yaw_deg", angleOrNull(est_[k][2])}};
  j["estimates"] = est;
  if (lcd_.empty()) {
    j["lcd"] = nullptr;
    j["lcd_rgb"] = nullptr;
  } else {
    const size_t a = lcd_.find('\n'), b = lcd_.find('\n', a + 1);
    int r = 0, g = 0, bl = 0;
    const std::string rgb = b == std::string::npos ? lcd_.substr(a + 1) : lcd_.substr(b + 1);
    std::sscanf(rgb.c_str(), "rgb %d,%d,%d", &r, &g, &bl);
    if (b == std::string::npos)  // the display is off: no text
      j["lcd"] = {"", ""};
    else
      j["lcd"] = {lcd_.substr(0, a), lcd_.substr(a + 1, b - a - 1)};
    j["lcd_rgb"] = {r, g, bl};
  }
  nlohmann::json lines = nlohmann::json::array(), values = nlohmann::json::array();
  for (const auto& l : serial_) {
    lines.push_back(l.line.text);  // the server writes invalid UTF-8 as U+FFFD
    nlohmann::json v = nlohmann::json::object();
    for (const auto& kv : l.values)
      if (std::isfinite(kv.value) && !v.contains(kv.label)) v[kv.label] = kv.value;
    values.push_back(v);
  }
  j["serial"] = lines;
  j["serial_total"] = serial_total_;
  // The angles the sketch last printed under outputs.serial.angles' labels, beside the truth in their convention.
  j["sketch"] = nullptr;
  const auto& sa = s_.serial_angles;
  if (sa.any()) {
    const std::string* labels[3] = {&sa.roll, &sa.pitch, &sa.yaw};
    static const char* const kKeys[3] = {"roll_deg", "pitch_deg", "yaw_deg"};
    for (auto it = serial_.rbegin(); it != serial_.rend(); ++it) {
      nlohmann::json printed = nlohmann::json::object(), truth = nlohmann::json::object();
      bool any = false;
      const std::vector<SerialValue>& vals = it->values;
      for (int k = 0; k < 3; ++k) {
        printed[kKeys[k]] = nullptr;
        truth[kKeys[k]] = nullptr;
        if (labels[k]->empty()) continue;
        for (const auto& v : vals)
          if (v.label == *labels[k]) {
            printed[kKeys[k]] = angleOrNull(v.value);
            truth[kKeys[k]] = angleOrNull(trueSketchAngle(it->line.q_true, sa.convention, k));
            any = true;
            break;
          }
      }
      if (!any) continue;
      j["sketch"] = {{"convention", sa.convention}, {"t_s", it->line.t}, {"printed", printed}, {"truth", truth}};
      break;
    }
  }
  j["serial_values"] = values;
  const bool recording = rec_ == Rec::starting || rec_ == Rec::on || rec_ == Rec::stop_requested || rec_ == Rec::stopping;
  j["recording"] = recording;
  j["record_t_s"] = recording && rec_ != Rec::starting ? nlohmann::json(std::max(0.0, sim_t_ - rec_t0_))
                                                        : nlohmann::json(nullptr);
  j["warnings"] = nlohmann::json::array();
  if (!failure_.empty()) j["warnings"].push_back(failure_);
  return j;
}

nlohmann::json LiveLab::setTargets(const nlohmann::json& body) {
  if (!body.is_object() || !body.contains("joints") || !body["joints"].is_object())
    throw LiveRequestError(msgText("expected {\"joints\": {NAME: value, ...}}", "attendu : {\"joints\": {NOM: valeur, ...}}"));
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<std::pair<JointState*, double>> set;
  for (const auto& [name, value] : body["joints"].items()) {
    JointState* j = nullptr;
    for (auto& x : joints_)
      if (x.name == name) j = &x;
    if (!j) {
      std::string shown;  // the name as it can be read (control characters as '?')
      for (char c : name) shown += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
      std::string names;
      for (const auto& x : joints_)
        if (x.movable) names += (names.empty() ? "" : ", ") + x.name;
      throw LiveRequestError(msgText("unknown joint '", "articulation inconnue « ") + shown +
                             msgText("' (this setup moves: ", " » (ce montage déplace : ") +
                             (names.empty() ? std::string(msgText("nothing", "rien")) : names) + ")");
    }
    if (!j->movable)
      throw LiveRequestError(msgText("joint '", "l'articulation « ") + name +
                             msgText("' is locked (setup.locked)", " » est bloquée (setup.locked)"));
    const double v = jsonNumber(value, "joints." + name);
    if (v < j->min || v > j->max)
      throw LiveRequestError("joints." + name + msgText(": ", " : ") + significant(messageLang(), v, 12) +
                             msgText(" is out of range [", " est hors de l'intervalle [") +
                             significant(messageLang(), j->min, 6) + msgText(", ", " ; ") +
                             significant(messageLang(), j->max, 6) + "]");
    set.emplace_back(j, j->hinge || j->velocity ? v * kDeg : v);
  }
  nlohmann::json targets = nlohmann::json::object();
  for (auto& [j, v] : set) j->target = v;
  for (const auto& j : joints_) targets[j.name] = std::round(toUnit(j, j.target) * 1e9) / 1e9;  // not 29.999999999999996
  return {{"ok", true}, {"targets", targets}};
}

nlohmann::json LiveLab::press(const nlohmann::json& body) {
  if (!body.is_object() || !body.contains("pin"))
    throw LiveRequestError(msgText("expected {\"pin\": 4, \"hold_s\": 0.3}", "attendu : {\"pin\": 4, \"hold_s\": 0.3}"));
  if (s_.firmware_mode != FirmwareMode::pil)
    throw LiveRequestError(msgText("the buttons are the sketch's: start imubench live with --sketch (firmware.mode: pil)",
                                   "les boutons sont ceux du programme Arduino : lancez imubench live avec --sketch "
                                   "(firmware.mode: pil)"));
  const double pin = jsonNumber(body["pin"], "pin");
  if (pin != 4 && pin != 5)
    throw LiveRequestError(msgText("pin: the rig's buttons are on D4 and D5", "pin : les boutons du banc sont sur D4 et D5"));
  double hold = 0.3;
  if (body.contains("hold_s")) hold = jsonNumber(body["hold_s"], "hold_s");
  if (hold < 0.01 || hold > 10)
    throw LiveRequestError(msgText("hold_s: expected 0.01 to 10 s", "hold_s : de 0,01 à 10 s attendu"));
  std::lock_guard<std::mutex> lock(mu_);
  if (presses_.size() >= 16)
    throw LiveRequestError(msgText("sixteen presses are already waiting", "seize appuis attendent déjà"));
  Scenario::Press p;
  p.pin = static_cast<int>(pin);
  p.hold_s = hold;
  presses_.push_back(p);
  return {{"ok", true}, {"pin", p.pin}, {"hold_s", hold}};
}

nlohmann::json LiveLab::impulse(const nlohmann::json& body) {
  if (!body.is_object() || !body.contains("kind") || !body["kind"].is_string() ||
      (body["kind"] != "shake" && body["kind"] != "tap"))
    throw LiveRequestError(msgText("expected {\"kind\": \"shake\"} or {\"kind\": \"tap\"}",
                                   "attendu : {\"kind\": \"shake\"} ou {\"kind\": \"tap\"}"));
  std::lock_guard<std::mutex> lock(mu_);
  if (!shakeable())
    throw LiveRequestError(msgText("this setup has nothing to shake or tap", "ce montage n'a rien à secouer ni à tapoter"));
  if (impulses_.size() >= 4)
    throw LiveRequestError(msgText("four impulses are already waiting", "quatre impulsions attendent déjà"));
  impulses_.push_back({body["kind"].get<std::string>()});
  return {{"ok", true}, {"kind", body["kind"]}};
}

nlohmann::json LiveLab::record(const nlohmann::json& body) {
  if (!body.is_object() || !body.contains("action") || !body["action"].is_string() ||
      (body["action"] != "start" && body["action"] != "stop"))
    throw LiveRequestError(msgText("expected {\"action\": \"start\"} or {\"action\": \"stop\"}",
                                   "attendu : {\"action\": \"start\"} ou {\"action\": \"stop\"}"));
  std::lock_guard<std::mutex> one(record_mu_);
  if (body["action"] == "start") {
    std::lock_guard<std::mutex> lock(mu_);
    if (rec_ != Rec::off) throw LiveRequestError(msgText("already recording", "l'enregistrement est déjà en cours"));
    rec_ = Rec::starting;
    return {{"recording", true}};
  }
  {
    std::unique_lock<std::mutex> lock(mu_);
    if (rec_ == Rec::off) throw LiveRequestError(msgText("not recording", "aucun enregistrement en cours"));
    // A stop right after the start: the recording begins at the next tick first.
    rec_cv_.wait(lock, [&] { return stop_ || rec_ != Rec::starting; });
    if (rec_ == Rec::on) rec_ = Rec::stop_requested;
    rec_cv_.wait(lock, [&] { return stop_ || rec_ == Rec::stopped; });
    if (rec_ != Rec::stopped) throw std::runtime_error(msgText("the simulation stopped", "la simulation s'est arrêtée"));
  }
  try {
    nlohmann::json r = finishRecording();
    std::lock_guard<std::mutex> lock(mu_);
    rec_ = Rec::off;
    return r;
  } catch (...) {
    std::lock_guard<std::mutex> lock(mu_);
    rec_ = Rec::off;
    throw;
  }
}

nlohmann::json LiveLab::finishRecording() {
  std::vector<TruthSample> truth;
  std::vector<SimStats::SerialLine> serial;
  Scenario rec = orig_;
  double t0 = 0, t1 = 0;
  bool moving = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    truth.swap(rec_truth_);
    serial.swap(rec_serial_);
    rec.motion.swap(rec_motion_);
    rec.start = rec_start_;
    rec.presses = rec_presses_;
    t0 = rec_t0_;
    t1 = rec_t1_;
    moving = rec_started_moving_;
  }
  const Lang L = orig_.lang;
  std::filesystem::create_directories(o_.out_dir);
  // The next number free in the folder (a lab started again with the same --out keeps the recordings it finds).
  int k = 0;
  std::string base;
  do {
    k = ++rec_count_;
    base = o_.out_dir + "/recording-" + std::to_string(k);
  } while (std::filesystem::exists(base) || std::filesystem::exists(base + ".yaml"));
  rec.name = orig_.name + "-live-" + std::to_string(k);
  char what[160];
  std::snprintf(what, sizeof(what), "%.2f s of motion given by hand in imubench live (recording %d of %s)", t1 - t0, k,
                orig_.name.c_str());
  rec.description = what;
  std::snprintf(what, sizeof(what), "%s s de mouvement donné à la main dans imubench live (enregistrement %d de %s)",
                number(Lang::fr, t1 - t0, 2).c_str(), k, orig_.name.c_str());
  rec.description_fr = what;
  rec.duration_s = t1 - t0;
  rec.temp_end_c = rec.temp_start_c;
  rec.blend_s = o_.tick_s;
  const std::string yaml_path = base + ".yaml";
  // The scenario under a hidden name until its run directory is published: a stop interrupted (Ctrl-C) leaves neither.
  const std::string yaml_tmp = o_.out_dir + "/.recording-" + std::to_string(k) + ".yaml";
  std::string pose_path;
  if (pose_) {
    // The hand: its reference pose at every physics step of the recording (the pose servo puts the body exactly
    // there), played back as a trajectory without smoothing; the spline through 1 kHz samples of this motion is it.
    const std::string pose_name = "recording-" + std::to_string(k) + ".pose.csv";
    std::string csv = "t_s,q_w,q_x,q_y,q_z,pos_x_m,pos_y_m,pos_z_m\n";
    const long long n = std::llround((t1 - t0) / orig_.timestep_s);
    char row[256];
    for (long long i = 0; i <= n; ++i) {
      const PoseSample p = pose_->at(t0 + static_cast<double>(i) * orig_.timestep_s);
      const Eigen::Quaterniond q = canonical(p.q);
      std::snprintf(row, sizeof(row), "%.6f,%.15g,%.15g,%.15g,%.15g,%.15g,%.15g,%.15g\n",
                    static_cast<double>(i) * orig_.timestep_s, q.w(), q.x(), q.y(), q.z(), p.p.x(), p.p.y(), p.p.z());
      csv += row;
    }
    pose_path = o_.out_dir + "/" + pose_name;
    writeFileAtomically(pose_path, csv);
    MotionSpec m;
    m.kind = MotionKind::trajectory;
    m.duration_s = t1 - t0;
    m.trajectory.file = pose_name;  // beside the scenario
    m.trajectory.cutoff_hz = 0;
    rec.motion = {m};
    rec.start.clear();
    moving = false;  // a trajectory starts at its own speed
  }
  RunResult rr;
  try {
    writeFileAtomically(yaml_tmp, "# " + rec.description + "\n# imubench run " + yaml_path +
                                      " follows the same reference from the same start.\n" + toYaml(rec));
    const Scenario loaded = loadScenario(yaml_tmp);
    RunOptions ro;
    ro.out = base;
    ro.video = orig_.video.enabled;
    // What happened live, beside what the recorded scenario gives: the truth (t from the recording's start) and the
    // lines the sketch printed.
    ro.before_commit = [&](const RunDir& dir) {
      TruthCsv csv(dir.file("live_truth.csv"), 1);
      for (TruthSample t : truth) {
        t.t -= t0;
        csv.add(t);
      }
      csv.close();
      if (orig_.firmware_mode == FirmwareMode::pil) {
        std::string text;
        for (const auto& l : serial) text += l.text + "\n";
        writeFileAtomically(dir.file("live_serial.txt"), text);
      }
    };
    rr = runScenario(loaded, ro);
    std::filesystem::rename(yaml_tmp, yaml_path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(yaml_tmp, ec);
    if (!pose_path.empty()) std::filesystem::remove(pose_path, ec);
    throw;
  }
  // The replay's truth against the live one, row by row (truth.csv keeps every truth_every-th step).
  double max_total = 0, max_roll = 0, max_pitch = 0;
  long long compared = 0;
  LineReader in(rr.dir + "/truth.csv", "truth CSV");
  std::string line;
  in.next(line);
  const std::vector<std::string> head = splitCsvLine(line);
  auto col = [&](const char* name) {
    return static_cast<size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  const size_t ct = col("t_s"), cw = col("q_w"), cx = col("q_x"), cy = col("q_y"), cz = col("q_z"),
               cr = col("roll_deg"), cp = col("pitch_deg"), cpx = col("pos_x_m"), cpy = col("pos_y_m"),
               cpz = col("pos_z_m");
  double max_pos = 0;
  while (in.next(line)) {
    const std::vector<std::string> f = splitCsvLine(line);
    if (f.size() != head.size()) continue;
    const double t = std::stod(f[ct]);
    // A recording stopped while a joint moves: its motion ends at the stop, so the re-run's reference slows down over
    // the last half tick (the rate's closing edge) where the live one went on. Those 10 ms are not compared.
    if (t > t1 - t0 - o_.tick_s / 2 + 1e-9) continue;
    const long long i = std::llround(t / orig_.timestep_s);
    if (i < 0 || i >= static_cast<long long>(truth.size())) continue;
    const Eigen::Quaterniond q(std::stod(f[cw]), std::stod(f[cx]), std::stod(f[cy]), std::stod(f[cz]));
    const Euler e = eulerFromQuat(truth[static_cast<size_t>(i)].q);
    max_total = std::max(max_total, totalError(q.normalized(), truth[static_cast<size_t>(i)].q) / kDeg);
    max_roll = std::max(max_roll, std::fabs(std::stod(f[cr]) - e.roll / kDeg));
    max_pitch = std::max(max_pitch, std::fabs(std::stod(f[cp]) - e.pitch / kDeg));
    const Eigen::Vector3d pos(std::stod(f[cpx]), std::stod(f[cpy]), std::stod(f[cpz]));
    max_pos = std::max(max_pos, (pos - truth[static_cast<size_t>(i)].pos).norm());
    ++compared;
  }
  nlohmann::json r = {{"run_dir", std::filesystem::absolute(rr.dir).lexically_normal().string()},
                      {"scenario", std::filesystem::absolute(yaml_path).lexically_normal().string()},
                      {"duration_s", t1 - t0},
                      {"segments", rec.motion.size()},
                      {"replay_max_dev_deg", max_total},
                      {"replay_max_roll_dev_deg", max_roll},
                      {"replay_max_pitch_dev_deg", max_pitch},
                      {"replay_max_pos_dev_m", max_pos},
                      {"rows_compared", compared},
                      {"started_moving", moving}};
  if (moving)
    r["warning"] = tr(L, "the recording began while a joint was moving: its scenario starts at rest there, so it differs "
                         "from what happened live (a joint in velocity control keeps the lag of its start)",
                      "l'enregistrement a commencé pendant qu'une articulation bougeait : son scénario part du repos à cet "
                      "endroit et diffère donc de ce qui s'est passé en direct (une articulation pilotée en vitesse garde "
                      "le retard de son départ)");
  return r;
}

}  // namespace imubench
