#include "sim/motion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/attitude.h"

namespace imubench {

Reference smoothedRateStep(double tau, double h) {
  Reference r;
  if (h <= 0) {
    if (tau > 0) r.p = tau, r.v = 1;
    return r;
  }
  if (tau <= -h) return r;
  if (tau >= h) return {tau, 1, 0};
  const Smooth e = smootherstep((tau + h) / (2 * h));
  return {2 * h * e.w, e.s, e.ds / (2 * h)};
}

double MotionDriver::Piece::full() const {
  switch (kind) {
    case PieceKind::Rate:
      return value * (t1 - t0);
    case PieceKind::Move:
      return delta;
    default:
      return 0;
  }
}

Reference MotionDriver::Piece::contribution(double t) const {
  Reference r;
  switch (kind) {
    case PieceKind::Hold:
    case PieceKind::Free:
      break;
    case PieceKind::Move: {
      const double T = t1 - t0;
      const double s = std::clamp((t - t0) / T, 0.0, 1.0);
      const double s2 = s * s, s3 = s2 * s;
      r.p = delta * (10 * s3 - 15 * s2 * s2 + 6 * s3 * s2);
      if (s > 0 && s < 1) {
        r.v = delta / T * (30 * s2 - 60 * s3 + 30 * s2 * s2);
        r.a = delta / (T * T) * (60 * s - 180 * s2 + 120 * s3);
      }
      break;
    }
    case PieceKind::Rate: {
      const Reference on = smoothedRateStep(t - t0, h0), off = smoothedRateStep(t - t1, h1);
      r.p = value * (on.p - off.p);
      r.v = value * (on.v - off.v);
      r.a = value * (on.a - off.a);
      break;
    }
    case PieceKind::Sine: {
      const Reference u = sineReference(freq_hz, t1 - t0, fade, t - t0);
      r = {value * u.p, value * u.v, value * u.a};
      break;
    }
  }
  return r;
}

MotionDriver::MotionDriver(const World& w, const std::vector<Segment>& segments, double blend_s,
                           const std::vector<std::string>& velocity_joints,
                           const std::vector<std::string>& locked_joints) {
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
  blend_s_ = blend_s;
  double t = 0;
  for (const auto& seg : segments) {
    checkCommands(w, seg);
    for (size_t j = 0; j < w.joints.size(); ++j) tracks_[j].pieces.push_back(pieceOf(seg, w.joints[j].name, t));
    t += seg.duration;
  }
  total_ = t;
  // A free body (the hand) follows the pose segments; it has no joints for the other kinds of segment.
  if (mj_name2id(w.m.get(), mjOBJ_JOINT, "hand") >= 0) {
    pose_servo_ = PoseServo(w, "hand");
    PoseSample at = startPose(segments);
    double t0 = 0;
    bool first = true;
    for (const auto& seg : segments) {
      PosePiece pp;
      pp.t0 = t0;
      pp.t1 = t0 + seg.duration;
      if (seg.pose) {
        pp.track = seg.pose;
        pp.from = seg.pose_from;
        const PoseSample s0 = seg.pose->at(seg.pose_from);
        if (!first) {
          pp.dq = (at.q * s0.q.conjugate()).normalized();
          pp.dp = at.p - pp.dq * s0.p;
        }
        first = false;
        pose_pieces_.push_back(pp);
        at = poseAt(pp.t1);
      } else {
        pp.hold = at;
        pose_pieces_.push_back(pp);
      }
      t0 = pp.t1;
    }
  }
  for (auto& tr : tracks_) {
    Piece end;
    end.t0 = t;
    end.t1 = std::numeric_limits<double>::infinity();
    tr.pieces.push_back(end);
    const size_t n = tr.pieces.size();
    tr.run.resize(n);
    tr.before.assign(n, 0.0);
    tr.base.assign(n, 0.0);
    tr.resolved.assign(n, false);
    for (size_t k = 0; k < n; ++k) {
      tr.pieces[k].h0 = edge(tr, k);
      tr.pieces[k].h1 = edge(tr, k + 1);
      tr.run[k] = (k == 0 || tr.pieces[k - 1].kind == PieceKind::Free) ? k : tr.run[k - 1];
    }
  }
  for (auto& tr : tracks_) resolve(tr, w);
}

MotionDriver::Piece MotionDriver::pieceOf(const Segment& seg, const std::string& joint, double t0) {
  Piece p;
  p.t0 = t0;
  p.t1 = t0 + seg.duration;
  p.freq_hz = seg.freq_hz;
  for (const auto& c : seg.commands)
    if (c.joint == joint) {
      p.kind = c.kind;
      p.value = c.value;
    }
  if (p.kind == PieceKind::Sine) p.fade = seg.fade_s > 0 ? seg.fade_s : defaultSineFade(p.freq_hz, seg.duration);
  return p;
}

void MotionDriver::checkCommands(const World& w, const Segment& seg) const {
  for (const auto& c : seg.commands) {
    const DrivenJoint* dj = w.joint(c.joint);
    if (!dj) throw SimError(w.model_path + ": the motion names joint '" + c.joint + "', which this setup lacks");
    const size_t j = static_cast<size_t>(dj - w.joints.data());
    if (tracks_[j].locked && c.kind != PieceKind::Hold)
      throw SimError("joint '" + c.joint + "' is locked and cannot be moved");
    if (!tracks_[j].has_servo && c.kind != PieceKind::Hold && c.kind != PieceKind::Free)
      throw SimError(w.model_path + ": joint '" + c.joint + "' has no servo to drive it");
  }
}

// Edge half-widths of the rate pieces: half the blend, never more than half of either neighbour.
double MotionDriver::edge(const Track& tr, size_t k) const {
  if (k == 0 || k >= tr.pieces.size()) return 0.0;
  const Piece &a = tr.pieces[k - 1], &b = tr.pieces[k];
  if (a.kind == PieceKind::Free || b.kind == PieceKind::Free) return 0.0;
  return std::min({blend_s_ / 2, (a.t1 - a.t0) / 2, (b.t1 - b.t0) / 2});
}

void MotionDriver::append(const World& w, const Segment& seg) {
  if (seg.pose) throw SimError("a pose segment cannot be appended to a motion");
  if (!(seg.duration > 0)) throw SimError("an appended segment needs a duration > 0");
  checkCommands(w, seg);
  const double t0 = total_, t1 = total_ + seg.duration;
  // The same hold or rate as the last segment for every joint: that segment lasts longer instead (the same reference,
  // as every piece lasts at least blend_s; a lab at rest then adds no piece).
  bool same = !tracks_.empty();
  for (size_t j = 0; j < tracks_.size() && same; ++j) {
    const Track& tr = tracks_[j];
    const Piece p = pieceOf(seg, w.joints[j].name, t0);
    if (tr.pieces.size() < 2) {
      same = false;
      break;
    }
    const Piece& last = tr.pieces[tr.pieces.size() - 2];
    same = (p.kind == PieceKind::Hold || p.kind == PieceKind::Rate) && last.kind == p.kind && last.value == p.value &&
           last.t1 == t0;
  }
  if (same) {
    for (auto& tr : tracks_) {
      const size_t k = tr.pieces.size() - 2;
      tr.pieces[k].t1 = t1;
      tr.pieces[k + 1].t0 = t1;
      tr.pieces[k].h1 = tr.pieces[k + 1].h0 = edge(tr, k + 1);
      if (tr.run[k + 1] == tr.run[k] && tr.resolved[tr.run[k]]) tr.before[k + 1] = tr.before[k] + tr.pieces[k].full();
    }
    total_ = t1;
    return;
  }
  for (size_t j = 0; j < tracks_.size(); ++j) {
    Track& tr = tracks_[j];
    // The endless hold at the end (index k) makes room for the new piece and follows it.
    const size_t k = tr.pieces.size() - 1;
    const Piece p = pieceOf(seg, w.joints[j].name, t0);
    Piece end = tr.pieces[k];
    end.t0 = t1;
    tr.pieces[k] = p;
    tr.pieces.push_back(end);
    tr.pieces[k].h0 = edge(tr, k);
    if (k > 0) tr.pieces[k - 1].h1 = tr.pieces[k].h0;
    tr.pieces[k].h1 = tr.pieces[k + 1].h0 = edge(tr, k + 1);
    tr.run.push_back(tr.pieces[k].kind == PieceKind::Free ? k + 1 : tr.run[k]);
    tr.base.push_back(0.0);
    tr.resolved.push_back(false);
    tr.before.push_back(0.0);
    const size_t run = tr.run[k];
    if (tr.resolved[run]) {  // the run has started: its displacements so far are known (resolve does the rest later)
      if (p.kind == PieceKind::Move) tr.pieces[k].delta = p.value - (tr.base[run] + tr.before[k]);
      if (tr.run[k + 1] == run) tr.before[k + 1] = tr.before[k] + tr.pieces[k].full();
    }
  }
  total_ = t1;
}

// Fixes the base of every run that has started (the joint's position then) and, from it, its moves' displacements.
void MotionDriver::resolve(Track& tr, const World& w) {
  const size_t j = static_cast<size_t>(&tr - tracks_.data());
  for (size_t k = tr.scanned; k < tr.pieces.size(); ++k) {  // runs before `scanned` are resolved
    if (tr.run[k] != k || tr.resolved[k]) continue;
    if (k != 0 && w.d->time + 1e-12 < tr.pieces[k].t0) {  // not yet: wait for the joint to get there
      tr.scanned = k;
      return;
    }
    tr.base[k] = w.d->qpos[w.joints[j].qpos];
    tr.resolved[k] = true;
    double sum = 0;
    for (size_t i = k; i < tr.pieces.size() && tr.run[i] == k; ++i) {
      tr.before[i] = sum;
      Piece& p = tr.pieces[i];
      if (p.kind == PieceKind::Move) p.delta = p.value - (tr.base[k] + sum);
      sum += p.full();
    }
  }
  tr.scanned = tr.pieces.size();
}

Reference MotionDriver::inRun(const Track& tr, size_t run, double t) const {
  // From the piece before the current one when t is not earlier (apply's t - h, t, t + h), else from the run's start.
  size_t k = std::max(run, tr.current > 0 ? tr.current - 1 : 0);
  if (k >= tr.pieces.size() || tr.pieces[k].t0 > t || tr.run[k] != run) k = run;
  while (k + 1 < tr.pieces.size() && tr.run[k + 1] == run && t >= tr.pieces[k].t1) ++k;
  // Pieces before k-1 are over (a rate's edge reaches at most half a neighbour into it); k+1 may have started its edge.
  const size_t lo = std::max(run, k == 0 ? 0 : k - 1);
  const size_t hi = (k + 1 < tr.pieces.size() && tr.run[k + 1] == run) ? k + 1 : k;
  Reference r;
  r.p = tr.base[run] + tr.before[lo];
  for (size_t i = lo; i <= hi; ++i) {
    const Reference c = tr.pieces[i].contribution(t);
    r.p += c.p;
    r.v += c.v;
    r.a += c.a;
  }
  return r;
}

Reference MotionDriver::reference(size_t j, double t) const {
  const Track& tr = tracks_[j];
  size_t k = 0;
  while (k + 1 < tr.pieces.size() && t >= tr.pieces[k].t1) ++k;
  return inRun(tr, tr.run[k], t);
}

PoseSample MotionDriver::startPose(const std::vector<Segment>& segments) {
  for (const auto& seg : segments)
    if (seg.pose) return seg.pose->at(seg.pose_from);
  PoseSample flat;
  flat.p = Eigen::Vector3d(0, 0, 1);
  return flat;
}

PoseVelocity MotionDriver::startVelocity(const std::vector<Segment>& segments, double h) {
  if (segments.empty() || !segments.front().pose) return {};
  const PoseSource& src = *segments.front().pose;
  const double t0 = segments.front().pose_from;
  return stepVelocity(src.extrapolated(t0 - h), src.at(t0), h);
}

std::vector<MotionDriver::PoseStep> MotionDriver::poseVelocitySteps(double h, double dv, double dw) const {
  std::vector<PoseStep> out;
  for (size_t k = 1; k < pose_pieces_.size(); ++k) {
    const double t = pose_pieces_[k].t0;
    const PoseVelocity before = stepVelocity(poseAt(t - h), poseAt(t), h);
    const PoseVelocity after = stepVelocity(poseAt(t), poseAt(t + h), h);
    PoseStep st{k, t, (after.v - before.v).norm(), (after.w - before.w).norm()};
    if (st.dv > dv || st.dw > dw) out.push_back(st);
  }
  // After the last segment the body holds its last pose.
  if (!pose_pieces_.empty()) {
    const double t = pose_pieces_.back().t1;
    const PoseVelocity before = stepVelocity(poseAt(t - h), poseAt(t), h);
    PoseStep st{pose_pieces_.size(), t, before.v.norm(), before.w.norm()};
    if (st.dv > dv || st.dw > dw) out.push_back(st);
  }
  return out;
}

PoseSample MotionDriver::poseAt(double t) const {
  if (pose_pieces_.empty()) return startPose({});
  size_t k = 0;
  while (k + 1 < pose_pieces_.size() && t >= pose_pieces_[k].t1) ++k;
  const PosePiece& pp = pose_pieces_[k];
  if (!pp.track) return pp.hold;
  const double tau = std::min(t, pp.t1) - pp.t0 + pp.from;  // after its end (the motion's last piece), it holds
  PoseSample s = pp.track->at(tau);
  s.p = pp.dq * s.p + pp.dp;
  s.q = (pp.dq * s.q).normalized();
  return s;
}

void MotionDriver::apply(World& w, double t) {
  if (pose_servo_.valid()) pose_servo_.apply(w, poseAt(t + w.m->opt.timestep));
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
    resolve(tr, w);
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
    // The reference as the integrator can follow it exactly: semi-implicit Euler moves q[n+1] = q[n] + h v[n+1], so a
    // joint on the sampled reference p(t_n) needs v[n+1] = (p(t + h) - p(t)) / h (the velocity the implicit damping
    // acts on) and the acceleration (p(t + h) - 2 p(t) + p(t - h)) / h^2. With the continuous v and a instead, the
    // servo lags and overshoots by O(h w): +0.8 % of amplitude on the 5 Hz shake at 1 ms, +4 % at 5 ms.
    const double h = m->opt.timestep;
    const size_t run = tr.run[tr.current];
    const double p0 = inRun(tr, run, t).p, p1 = inRun(tr, run, t + h).p, pm = inRun(tr, run, t - h).p;
    Reference r;
    r.p = p0;
    r.v = (p1 - p0) / h;
    r.a = ((p1 - p0) - (p0 - pm)) / (h * h);
    // Feed-forward of the reference's inertial force and of the joint's own viscous damping. (Not of its dry friction:
    // a friction feed-forward makes the stops worse, as MuJoCo's friction softens near rest and the feed-forward does
    // not; the servo keeps its static error frictionloss / kp.)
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
