// Motion driver: the scenario's motion segments, in order, turned into servo commands for the world's driven joints.
//
// Every segment lasts `duration` seconds and gives each driven joint one piece of reference trajectory:
//   hold   the joint stays where the previous piece ended;
//   move   smooth (minimum-jerk, quintic) move to `value` in the segment's duration;
//   rate   turn at `value` (rad/s or m/s) for the duration: it advances exactly value * duration;
//   sine   oscillate about the current position: value * sin(2 pi f t) (amplitude in rad or m);
//   free   the servo lets go (no force): the joint falls or swings as physics says;
// joints a segment does not name hold. Where the reference velocity jumps between two pieces (a rate starting or stopping,
// a sine starting), the two pieces are cross-faded with a smoothstep over `blend_s` centred on the boundary, so the velocity
// is continuous, a rate segment still advances value * duration, and away from the boundaries the reference is exact.
// After a free piece the next piece starts from wherever the joint is.
//
// Servo law (MuJoCo general actuator, affine bias): force = kp (q_ref - q) + kv (qd_ref - qd) + M a_ref + c qd_ref, with
// the feed-forward of the reference's inertial force (M = the joint's diagonal mass-matrix entry) and of the joint's
// viscous damping c folded into the control value. A joint in velocity control (a motor's speed loop) drops the
// position term: force = kv (qd_ref - qd) + M a_ref + c qd_ref.
#pragma once

#include <string>
#include <vector>

#include "sim/world.h"

namespace imubench {

enum class PieceKind { Hold, Move, Rate, Sine, Free };

struct JointCommand {
  std::string joint;
  PieceKind kind = PieceKind::Hold;
  double value = 0;  // move: target; rate: rate; sine: amplitude (SI: rad, m, rad/s, m/s)
};

struct Segment {
  double duration = 0;   // s, > 0
  double freq_hz = 0;    // sine segments
  std::vector<JointCommand> commands;  // joints not listed hold
};

enum class ControlMode { Position, Velocity };

struct Reference {
  double p = 0, v = 0, a = 0;  // position, velocity, acceleration
};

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

 private:
  struct Piece {
    PieceKind kind = PieceKind::Hold;
    double t0 = 0, t1 = 0;
    double value = 0, freq_hz = 0;
    double p0 = 0;
    bool resolved = false;
    Reference at(double t) const;  // extrapolates outside [t0, t1]
  };
  struct Track {
    std::vector<Piece> pieces;  // the last one is an endless hold
    ControlMode mode = ControlMode::Position;
    bool locked = false;
    bool has_servo = false;
    size_t current = 0;
  };
  void resolve(Track& tr, size_t k, const World& w);
  Reference blended(const Track& tr, size_t k, double t) const;
  double halfBlend(const Track& tr, size_t k) const;  // half-width of the blend at the start of piece k

  std::vector<Track> tracks_;
  double blend_s_;
  double total_ = 0;
};

}  // namespace imubench
