// imubench live: the scenario's setup, chip and firmware run paced to the wall clock while a person moves the rig
// (docs/live.md). The engine: one simulate() run with no end (SimHooks::live), whose motion is planned a tick at a time
// from the targets the person sets, and whose state the server (app/verbs/live_server.cc) reads.
//
// The motion. Every tick (tick_s, 20 ms) the planner appends one segment to the run's MotionDriver, a little before
// the physics gets there: for each joint a `rate` piece whose speed heads for the joint's target within kLiveMaxRate and
// kLiveMaxAccel (the acceleration of the driver's smoothed velocity edges included), or a `hold` when nothing moves; a
// shake or a tap is a `sine` segment. So the motion is the same machinery as a scenario's (a servo following a smooth
// reference, no teleport), and a recording is written as the very segments the physics followed: `imubench run` of the
// recorded scenario follows the same reference from the same start.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "app/config/scenario.h"
#include "app/pipeline/serial_table.h"
#include "app/pipeline/simulate.h"

namespace imubench {

// A request the live lab refuses (the server answers 400 with the message).
struct LiveRequestError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The planner's bounds on a joint moved by hand: a brisk wrist (0 to 180 deg/s in a tenth of a second), well inside the
// schema's rate limits.
constexpr double kLiveMaxRateDps = 180, kLiveMaxAccelDps2 = 3600;  // hinges
constexpr double kLiveMaxRateMps = 0.5, kLiveMaxAccelMps2 = 4.0;   // slides
constexpr double kLiveMotorMaxDps = 3000;                          // a joint in velocity control: its speed target
constexpr double kLiveMaxRecordS = 600;  // a recording ends by itself after 10 min (19 MB a minute in memory)

struct LiveOptions {
  std::string out_dir;       // where recordings go (recording-K.yaml and the run directory recording-K/)
  double tick_s = 0.02;      // the planner's segment length (also the scenario's blend_s)
  int frame_width = 640, frame_height = 480;
  double frame_hz = 40;      // the 3-D view's frames per second of simulated time
  bool render = true;        // false: no 3-D view (no GL context)
};

class LivePose;

class LiveLab {
 public:
  // `s`: the scenario as loaded (its motion is ignored: the person gives it). Throws ScenarioError for a setup with
  // nothing to move by hand that the live lab cannot take.
  LiveLab(const Scenario& s, const LiveOptions& o);
  ~LiveLab();
  LiveLab(const LiveLab&) = delete;
  LiveLab& operator=(const LiveLab&) = delete;

  void start();  // the simulation (and the render) threads
  void stop();   // ends them (idempotent)
  // Why the simulation stopped by itself (an exception), empty while it runs.
  std::string failure() const;

  nlohmann::json info() const;   // GET /api/info
  nlohmann::json state() const;  // GET /api/state and the event stream
  // POST bodies (parsed JSON): each returns the reply or throws LiveRequestError.
  nlohmann::json setTargets(const nlohmann::json& body);
  nlohmann::json press(const nlohmann::json& body);
  nlohmann::json impulse(const nlohmann::json& body);
  nlohmann::json record(const nlohmann::json& body);

  // The latest frame of the 3-D view, waiting up to timeout_s for one numbered above `after` (0: any): false when
  // there is none (yet).
  bool frame(std::string& jpeg, long long& number, double& t, long long after = 0, double timeout_s = 0) const;

  const Scenario& scenario() const { return s_; }
  bool recording() const;  // a recording is under way (Ctrl-C then drops it: said)

 private:
  struct JointState {
    std::string name;
    bool hinge = true, velocity = false, movable = true;
    double min = 0, max = 0;  // the target's range in its unit (deg, m, deg/s)
    double target = 0;        // SI (rad, m, rad/s)
    double plan = 0;          // the planned position at the plan's end (SI); velocity joints: unused
    double v = 0;             // the last tick's rate (SI)
    int qpos = -1;            // its address in qpos
    double actual = 0;        // where it was at the last frame (SI)
  };
  struct Impulse {
    std::string kind;
  };
  bool recordingNow() const;  // samples from rec_t0_ on belong to the recording (mu_ held)
  bool physicsStep(double t, const World& w, MotionDriver& driver);  // SimHooks::live.step
  void planTick(const World& w, MotionDriver& driver);
  void pace(double t);
  void renderLoop();
  void runSimulation();
  nlohmann::json finishRecording();
  double toUnit(const JointState& j, double si) const;
  bool shakeable() const;  // the setup has a joint to shake or tap (mu_ held)

  Scenario orig_;     // the scenario as given (a recording's scenario is this one with the recorded motion)
  Scenario s_;        // the live scenario: the setup's, with no end
  LiveOptions o_;
  SimHooks hooks_;
  LiveHooks live_;

  mutable std::mutex mu_;
  mutable std::condition_variable state_cv_;
  std::vector<JointState> joints_;  // the setup's joints, or the hand's six pose coordinates
  std::shared_ptr<LivePose> pose_;  // the hand: its live pose (null for the other setups)
  double planned_end_ = 0;          // the end of the motion planned so far (physics thread; read under mu_)
  std::deque<Impulse> impulses_;
  std::vector<Scenario::Press> presses_;
  // The state the server reads (written by the sensing thread).
  TruthSample truth_;
  bool have_imu_ = false;
  ImuRow imu_;
  std::vector<std::array<double, 3>> est_;  // per estimator: roll, pitch, yaw [deg] (NaN: none yet)
  std::string lcd_;                        // the LCD hook's text ("line0\nline1\nrgb r,g,b")
  struct ShownLine {
    SimStats::SerialLine line;
    std::vector<SerialValue> values;  // parsed once, when it arrives (the state is made 50 times a second)
  };
  std::deque<ShownLine> serial_;
  long long serial_total_ = 0;
  double sim_t_ = 0;
  // Pace.
  double wall_origin_ = 0;   // the wall-clock second (steady) at which simulated time 0 was
  double rt_factor_ = 1;
  double last_slowdown_wall_ = -1e9;
  std::deque<std::pair<double, double>> rt_window_;  // (wall, sim) every 50 ms over the last second
  // Recording.
  enum class Rec { off, starting, on, stop_requested, stopping, stopped };
  Rec rec_ = Rec::off;
  double rec_t0_ = 0, rec_t1_ = 0;
  std::vector<JointValue> rec_start_;
  std::vector<MotionSpec> rec_motion_;
  bool rec_started_moving_ = false;
  std::vector<TruthSample> rec_truth_;
  std::vector<SimStats::SerialLine> rec_serial_;
  std::vector<Scenario::Press> rec_presses_;  // at_s from the recording's start
  int rec_count_ = 0;
  std::mutex record_mu_;  // one record request at a time
  mutable std::condition_variable rec_cv_;
  // Frames.
  mutable std::mutex frame_mu_;
  std::condition_variable frame_cv_;         // new positions for the renderer
  mutable std::condition_variable jpeg_cv_;  // a new frame encoded
  std::unique_ptr<mjModel, void (*)(mjModel*)> view_model_{nullptr, mj_deleteModel};
  std::vector<mjtNum> frame_qpos_;
  double frame_qpos_t_ = 0;
  long long frame_qpos_n_ = 0;
  std::string jpeg_;
  long long jpeg_n_ = 0;
  double jpeg_t_ = 0;
  double render_ms_ = 0, encode_ms_ = 0;

  double load_us_ = 0;  // $IMUBENCH_LIVE_LOAD_US: wall time spent per physics step on top of the step (tests)
  std::atomic<bool> stop_{false};
  std::string failure_;
  std::thread sim_thread_, render_thread_;
};

// Starts the lab and serves it until Ctrl-C (app/verbs/live_server.cc): `listen` 127.0.0.1 unless told otherwise,
// another address only with a random token in the URL. Prints the URL; opens a browser unless `browser` is false.
struct LiveServerOptions {
  std::string listen = "127.0.0.1";
  int port = 8765;  // 0: any free port
  bool browser = true;
};
int serveLive(LiveLab& lab, const LiveServerOptions& o);

}  // namespace imubench
