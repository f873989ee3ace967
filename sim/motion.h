// Motion driver: the scenario's motion segments, in order, turned into servo commands for the world's driven joints.
//
// Every segment lasts `duration` seconds and gives each driven joint one piece of reference trajectory:
//   hold   the joint stays where the previous pieces brought it;
//   move   smooth (minimum-jerk, quintic) move to `value` in the segment's duration: starts and ends at rest;
//   rate   turn at `value` (rad/s or m/s) for the duration: it advances exactly value * duration;
//   sine   oscillate about the current position: value * e(t) * sin(2 pi f (t - t0)) (amplitude in rad or m), with an
//          envelope e that fades in over the first `fade` seconds and out over the last as much (quintic smootherstep;
//          default min(a quarter period, duration / 3), see defaultSineFade): the sine starts and ends at rest, with
//          position, velocity and acceleration continuous, back where it started. A quarter-period fade ends exactly on
//          the first crest (and the fade out starts on the last one when the segment holds whole half periods), so every
//          crest is at full amplitude; getting there from rest in a quarter period costs a speed of 1.29 A w and an
//          acceleration of 2.92 A w^2 within the fades (at most 1.31 and 3.45 when the segment does not last whole half
//          periods; any start from rest to a crest in a quarter period needs at least (4 / pi)^2 A w^2 = 1.62 A w^2);
//   free   the servo lets go (no force): the joint falls or swings as physics says;
// joints a segment does not name hold. The reference is the sum of each piece's own displacement, so one piece never
// bends another: velocities add. Only a rate piece starts or stops with a velocity jump; its velocity is a smoothed box,
// each edge a quintic smootherstep centred on the segment boundary, h = min(blend_s / 2, each neighbour's duration / 2)
// on either side (0 next to a free piece or at t = 0: a velocity step there). A centred edge is antisymmetric, so the
// rate still advances exactly value * duration; two rates meeting at a boundary give a velocity that goes monotonically
// from one to the other, and a segment shorter than blend_s gets a proportionally shorter edge (never a spike). A move's
// target is absolute: its displacement is the target minus where the earlier pieces end. After a free piece the next
// piece starts from wherever the joint is.
//
// Servo law (MuJoCo general actuator, affine bias): force = kp (q_ref - q) + kv (qd_ref - qd) + M a_ref + c qd_ref, with
// the feed-forward of the reference's inertial force (M = the joint's diagonal mass-matrix entry) and of the joint's
// viscous damping c folded into the control value. A joint in velocity control (a motor's speed loop) drops the
// position term: force = kv (qd_ref - qd) + M a_ref + c qd_ref.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sim/pose.h"
#include "sim/sine.h"
#include "sim/world.h"

namespace imubench {

enum class PieceKind { Hold, Move, Rate, Sine, Free };

struct JointCommand {
  std::string joint;
  PieceKind kind = PieceKind::Hold;
  double value = 0;  // move: target; rate: rate; sine: amplitude (SI: rad, m, rad/s, m/s)
};

struct Segment {
  Segment() = default;
  Segment(double d, double f, std::vector<JointCommand> c, double fade = 0)
      : duration(d), freq_hz(f), fade_s(fade), commands(std::move(c)) {}
  double duration = 0;   // s, > 0
  double freq_hz = 0;    // sine segments
  double fade_s = 0;     // sine segments: the fade in and out [s], 0 < fade_s <= duration / 2; 0: defaultSineFade
  std::vector<JointCommand> commands;  // joints not listed hold
  // A pose segment (a free body's: the hand setup): the body follows `pose` from its time `pose_from` on. The first
  // pose segment of a motion plays its track as it is (the body starts at rest at its first pose, see startPose);
  // a later one is moved and turned (about the world's axes) to start where the body is. Other segments hold.
  std::shared_ptr<const PoseSource> pose;
  double pose_from = 0;
};

enum class ControlMode { Position, Velocity };

// A velocity step of 1 at tau = 0 smoothed over [-h, h] by a quintic smootherstep: its displacement, velocity and
// acceleration at tau. A rate piece is value x (this at its start - this at its end); h = 0 is a sharp step.
Reference smoothedRateStep(double tau, double h);


class MotionDriver {
 public:
  // `velocity_joints` are driven in velocity control; `locked_joints` are held by a constraint and get no command.
  // Throws SimError for a command naming a joint the world lacks or a locked joint.
  MotionDriver(const World& w, const std::vector<Segment>& segments, double blend_s,
               const std::vector<std::string>& velocity_joints, const std::vector<std::string>& locked_joints);

  // Writes d->ctrl, the servo gains for the active mode and the driven joints' damping (the servo's velocity gain is
  // joint damping, integrated implicitly) for time t. Call between mj_step1 and mj_step2.
  void apply(World& w, double t);

  // The reference of joint index j (in World::joints order) at time t; valid after apply(w, t). For tests.
  Reference reference(size_t j, double t) const;

  double duration() const { return total_; }

  // Adds a segment after the last one (imubench live: the motion a person asks for, planned a little ahead of the
  // physics). The result is the driver the whole list would have made, provided that (a) the segment lasts at least
  // blend_s, so no rate edge already planned gets narrower, and (b) the physics has not yet reached the last
  // segment's end minus blend_s / 2, where a rate piece's closing edge begins. Pose segments cannot be appended.
  // Throws SimError as the constructor does for a command it cannot take.
  void append(const World& w, const Segment& seg);

  // Where a free body starts for these segments: at the first pose segment's first pose (or flat at (0, 0, 1)).
  static PoseSample startPose(const std::vector<Segment>& segments);
  // The velocity it starts with (timestep h): when the motion opens with a pose segment, the velocity that carried the
  // track into its first pose over the step before (the track continued before its start, PoseSource::extrapolated),
  // so a recording that starts moving is entered at its own speed, with no velocity step at t = 0; else at rest.
  static PoseVelocity startVelocity(const std::vector<Segment>& segments, double h);

  // Where the free body's reference changes velocity within one step after t = 0 (a pose segment that starts or ends
  // moving next to a hold, or two that do not meet at one speed): more than `dv` m/s or `dw` rad/s between the step
  // before and the step after time t, which the physics then follows as a one-step spike of dv / h.
  struct PoseStep {
    size_t segment = 0;  // the segment that starts at t
    double t = 0, dv = 0, dw = 0;
  };
  std::vector<PoseStep> poseVelocitySteps(double h, double dv, double dw) const;

 private:
  struct Piece {
    PieceKind kind = PieceKind::Hold;
    double t0 = 0, t1 = 0;
    double value = 0, freq_hz = 0;
    double h0 = 0, h1 = 0;  // rate: half-widths of the velocity edges at t0 and t1
    double fade = 0;        // sine: duration of the fade in (and of the fade out)
    double delta = 0;       // move: target minus the position the run's earlier pieces reach (set when resolved)
    double full() const;    // the displacement once the piece is over
    Reference contribution(double t) const;  // its displacement, velocity and acceleration at t
  };
  struct Track {
    std::vector<Piece> pieces;  // the last one is an endless hold
    std::vector<size_t> run;    // run[k]: first piece of k's run (a run restarts after every free piece)
    std::vector<double> before; // before[k]: sum of full() of the run's pieces before k
    std::vector<double> base;   // base[k] at a run's first piece: the joint's position when the run started
    std::vector<bool> resolved; // at a run's first piece
    ControlMode mode = ControlMode::Position;
    bool locked = false;
    bool has_servo = false;
    size_t current = 0;
    size_t scanned = 0;          // resolve(): every run starting before this piece is resolved
  };
  void resolve(Track& tr, const World& w);
  Reference inRun(const Track& tr, size_t run, double t) const;  // the reference of one run's pieces at t

  static Piece pieceOf(const Segment& seg, const std::string& joint, double t0);  // joint's piece of seg, from t0
  void checkCommands(const World& w, const Segment& seg) const;
  double edge(const Track& tr, size_t k) const;  // the rate edges' half-width at the boundary before piece k

  std::vector<Track> tracks_;
  double total_ = 0;
  double blend_s_ = 0;

  // The free body's pose pieces (hand setup), each with the offset that makes it start where the previous one ended.
  struct PosePiece {
    double t0 = 0, t1 = 0;
    std::shared_ptr<const PoseSource> track;  // null: hold
    double from = 0;
    Eigen::Vector3d dp{0, 0, 0};
    Eigen::Quaterniond dq{1, 0, 0, 0};  // world-frame turn
    PoseSample hold;                    // a hold's pose
  };
  PoseServo pose_servo_;
  std::vector<PosePiece> pose_pieces_;
  PoseSample poseAt(double t) const;
};

}  // namespace imubench
