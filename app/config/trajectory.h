// Recorded pose files for the `hand` setup's `trajectory` segments: a CSV (plain or gzip) of times, orientations and
// positions, read with its gaps bridged, mapped into the bench's frame and smoothed before the physics differentiates it.
#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>

#include "sim/pose.h"

namespace imubench {

// A pose file that cannot be used: the message names the file, its line and the column.
struct TrajectoryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct TrajectorySpec {
  std::string file;                         // absolute path
  std::string frame = "nwu";                // nwu (the bench's: X north/forward, Y west, Z up) | enu (east-north-up)
  double cutoff_hz = 15;                    // zero-phase low-pass of positions and orientations (0: none)
  std::array<double, 3> lever_arm_m{};      // the chip in the recorded body's frame (m): p_chip = p + R r
};

struct TrajectoryInfo {
  size_t rows = 0;        // pose rows read
  size_t bridged = 0;     // rows whose pose was missing (nan) and is interpolated from its neighbours
  double rate_hz = 0;     // the file's median sample rate
  double start_s = 0, end_s = 0;
};

// Columns: `t_s` and a quaternion body -> world, `true_q_w, true_q_x, true_q_y, true_q_z` (BROAD's names) or
// `q_w, q_x, q_y, q_z` (truth.csv's); optionally the position `true_pos_{x,y,z}_m` or `pos_{x,y,z}_m` (without one the
// track does not translate). Other columns are ignored. `nan` is a gap: a pose missing in any of its columns is
// interpolated from the nearest valid rows on either side (linearly; spherically for the orientation), and before the
// first or after the last valid row the nearest valid pose holds. Then, at the file's median rate, each position
// coordinate and each quaternion component (signs made continuous) is low-passed forward and backward by a
// second-order Butterworth at `cutoff_hz` (zero phase; a -6 dB point at the cut-off): optical noise twice
// differentiated would otherwise swamp the specific force (0.1 mm of noise at 286 Hz is 8 m/s^2), while hand motion
// sits well below it (15 Hz: where the simulated accelerometer is closest to a real one on BROAD, docs/real-data.md). Each pass
// runs over the signal padded at both ends by its reflection about the end's even part (trajectory.cc, filtfilt), so
// a file that starts or ends moving keeps its velocity and acceleration there.
std::shared_ptr<const PoseSource> loadTrajectory(const TrajectorySpec& spec, TrajectoryInfo* info = nullptr);

}  // namespace imubench
