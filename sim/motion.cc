#include "sim/motion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/attitude.h"

namespace imubench {

Reference MotionDriver::Piece::at(double t) const {
  Reference r;
  switch (kind) {
    case PieceKind::Hold:
    case PieceKind::Free:
      r.p = p0;
      break;
    case PieceKind::Move: {
      const double T = t1 - t0;
      const double s = std::clamp((t - t0) / T, 0.0, 1.0);
      const double d = value - p0;
      const double s2 = s * s, s3 = s2 * s;
      r.p = p0 + d * (10 * s3 - 15 * s2 * s2 + 6 * s3 * s2);
      if (s > 0 && s < 1) {
        r.v = d / T * (30 * s2 - 60 * s3 + 30 * s2 * s2);
        r.a = d / (T * T) * (60 * s - 180 * s2 + 120 * s3);
      }
      break;
    }
    case PieceKind::Rate:
      r.p = p0 + value * (t - t0);
      r.v = value;
      break;
    case PieceKind::Sine: {
      const double w = 2 * kPi * freq_hz;
      const double ph = w * (t - t0);
      r.p = p0 + value * std::sin(ph);
      r.v = value * w * std::cos(ph);
      r.a = -value * w * w * std::sin(ph);
      break;
    }
  }
  return r;
}

MotionDriver::MotionDriver(const World& w, const std::vector<Segment>& segments, double blend_s,
                           const std::vector<std::string>& velocity_joints,
                           const std::vector<std::string>& locked_joints)
    : blend_s_(blend_s) {
  auto contains = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (const auto& name : velocity_joints)
    if (!w.joint(name)) throw SimError(w.model_path + ": no joint '" + name + "' to drive in velocity control");
  for (const auto& name : locked_joints)
    if (!w.joint(name)) throw SimError(w.model_path + ": no joint '" + name + "' to lock");

  tracks_.resize(w.joints.size());
  for (size_t j = 0; j < w.joints.size(); ++j) {
    tracks_[j].mode = contains(velocity_joints, w.joints[j].name) ? ControlMode::Velocity : ControlMode::Position;
    tracks_[j].locked = contains(locked_joints, w.joints[j].name);
    tracks_[j].has_servo = w.joints[j].actuator >= 0;
  }
  double t = 0;
  for (const auto& seg : segments) {
    for (const auto& c : seg.commands) {
      const DrivenJoint* dj = w.joint(c.joint);
      if (!dj) throw SimError(w.model_path + ": the motion names joint '" + c.joint + "', which this setup lacks");
      const size_t j = static_cast<size_t>(dj - w.joints.data());
      if (tracks_[j].locked && c.kind != PieceKind::Hold)
        throw SimError("joint '" + c.joint + "' is locked and cannot be moved");
      if (!tracks_[j].has_servo && c.kind != PieceKind::Hold && c.kind != PieceKind::Free)
        throw SimError(w.model_path + ": joint '" + c.joint + "' has no servo to drive it");
    }
    for (size_t j = 0; j < w.joints.size(); ++j) {
      Piece p;
      p.t0 = t;
      p.t1 = t + seg.duration;
      p.freq_hz = seg.freq_hz;
      for (const auto& c : seg.commands)
        if (c.joint == w.joints[j].name) {
          p.kind = c.kind;
          p.value = c.value;
        }
      tracks_[j].pieces.push_back(p);
    }
    t += seg.duration;
  }
  total_ = t;
  for (auto& tr : tracks_) {
    Piece end;
    end.t0 = t;
    end.t1 = std::numeric_limits<double>::infinity();
    tr.pieces.push_back(end);
  }
  for (size_t j = 0; j < tracks_.size(); ++j) resolve(tracks_[j], 0, w);
}

// Fixes the start value of piece k and of every later piece whose start follows from it analytically; stops at a piece
// that follows a free one (its start is the joint's position when it begins).
void MotionDriver::resolve(Track& tr, size_t k, const World& w) {
  const size_t j = static_cast<size_t>(&tr - tracks_.data());
  for (; k < tr.pieces.size(); ++k) {
    Piece& p = tr.pieces[k];
    if (p.resolved) continue;
    if (k == 0 || tr.pieces[k - 1].kind == PieceKind::Free) {
      if (k != 0 && w.d->time + 1e-12 < p.t0) return;  // not yet: wait for the joint to get there
      p.p0 = w.d->qpos[w.joints[j].qpos];
    } else {
      const Piece& prev = tr.pieces[k - 1];
      if (!prev.resolved) return;
      p.p0 = prev.at(prev.t1).p;
    }
    p.resolved = true;
  }
}

double MotionDriver::halfBlend(const Track& tr, size_t k) const {
  if (k == 0 || k >= tr.pieces.size()) return 0;
  const Piece& a = tr.pieces[k - 1];
  const Piece& b = tr.pieces[k];
  if (a.kind == PieceKind::Free || b.kind == PieceKind::Free) return 0;
  const double db = b.t1 - b.t0;
  return std::min({blend_s_ / 2, (a.t1 - a.t0) / 2, db / 2});
}

// Smoothstep cross-fade of pieces k-1 and k around their boundary tb, w(s) = 3s^2 - 2s^3, s = (t - tb + h) / 2h:
// p = (1-w) pa + w pb, and its first two derivatives.
Reference MotionDriver::blended(const Track& tr, size_t k, double t) const {
  const Piece& b = tr.pieces[k];
  const double h = halfBlend(tr, k);
  if (h <= 0 || k == 0) return b.at(t);
  const Piece& a = tr.pieces[k - 1];
  const double tb = b.t0;
  if (t <= tb - h || t >= tb + h) return (t < tb ? a : b).at(t);
  const double s = (t - tb + h) / (2 * h);
  const double wgt = s * s * (3 - 2 * s);
  const double w1 = 6 * s * (1 - s) / (2 * h);
  const double w2 = (6 - 12 * s) / (4 * h * h);
  const Reference ra = a.at(t), rb = b.at(t);
  Reference r;
  r.p = ra.p + wgt * (rb.p - ra.p);
  r.v = ra.v + wgt * (rb.v - ra.v) + w1 * (rb.p - ra.p);
  r.a = ra.a + wgt * (rb.a - ra.a) + 2 * w1 * (rb.v - ra.v) + w2 * (rb.p - ra.p);
  return r;
}

Reference MotionDriver::reference(size_t j, double t) const {
  const Track& tr = tracks_[j];
  size_t k = 0;
  while (k + 1 < tr.pieces.size() && t >= tr.pieces[k].t1) ++k;
  // The blend with the next piece starts before this one ends.
  if (k + 1 < tr.pieces.size() && t > tr.pieces[k + 1].t0 - halfBlend(tr, k + 1) && tr.pieces[k + 1].resolved)
    return blended(tr, k + 1, t);
  return blended(tr, k, t);
}

void MotionDriver::apply(World& w, double t) {
  mjModel* m = w.m.get();
  mjData* d = w.d.get();
  bool damping_changed = false;
  auto setDamping = [&](int dof, double value) {
    if (m->dof_damping[dof] == value) return;
    m->dof_damping[dof] = value;
    damping_changed = true;
  };
  for (size_t j = 0; j < tracks_.size(); ++j) {
    Track& tr = tracks_[j];
    const DrivenJoint& dj = w.joints[j];
    resolve(tr, 0, w);
    if (dj.actuator < 0) continue;
    while (tr.current + 1 < tr.pieces.size() && t >= tr.pieces[tr.current].t1) ++tr.current;
    mjtNum* gain = m->actuator_gainprm + dj.actuator * mjNGAIN;
    mjtNum* bias = m->actuator_biasprm + dj.actuator * mjNBIAS;
    const PieceKind kind = tr.pieces[tr.current].kind;
    // The servo's velocity gain acts as joint damping (dof_damping = the joint's own + kv) rather than through the
    // actuator's bias: MuJoCo's Euler integrator integrates joint damping implicitly, so a stiff velocity loop stays
    // stable at any timestep, where an actuator's velocity term is explicit (stable only while h kv / M < 2).
    if (tr.locked || kind == PieceKind::Free) {
      gain[0] = 0;
      bias[1] = bias[2] = 0;
      d->ctrl[dj.actuator] = 0;
      setDamping(dj.dof, dj.damping);
      continue;
    }
    setDamping(dj.dof, dj.damping + dj.kv);
    bias[2] = 0;
    const Reference r = reference(j, t);
    // Feed-forward of the reference's inertial force and of the joint's own viscous damping.
    const double ff = d->qM[m->dof_Madr[dj.dof]] * r.a + dj.damping * r.v;
    if (tr.mode == ControlMode::Velocity) {
      // kv (ctrl - qdot) - c qdot, with ctrl = r.v + ff / kv
      gain[0] = dj.kv;
      bias[1] = 0;
      d->ctrl[dj.actuator] = r.v + ff / dj.kv;
    } else {
      // kp (ctrl - q) - kv qdot - c qdot, with ctrl = r.p + (kv r.v + ff) / kp
      gain[0] = dj.kp;
      bias[1] = -dj.kp;
      d->ctrl[dj.actuator] = r.p + (dj.kv * r.v + ff) / dj.kp;
    }
  }
  // mj_step1 computed the damping forces with the old values: redo them, so the step's explicit forces and its
  // implicit damping agree.
  if (damping_changed) mj_passive(m, d);
}

}  // namespace imubench
