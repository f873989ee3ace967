#include "app/outputs/report.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace imubench {

std::string metricsJson(const Scenario& s, const std::vector<EstimatorMetrics>& m,
                        const std::vector<std::string>& warnings) {
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["seed"] = s.seed;
  j["duration_s"] = s.duration_s;
  j["estimators"] = nlohmann::ordered_json::object();
  // A figure of nothing (no estimate, or a bus that returned garbage) is null, never a number.
  auto r = [](double v) -> nlohmann::ordered_json {
    if (!std::isfinite(v)) return nullptr;
    return std::round(v * 1e6) / 1e6;
  };
  for (const auto& e : m) {
    nlohmann::ordered_json o;
    o["tilt_rms_deg"] = r(e.tilt_rms_deg);
    o["tilt_max_deg"] = r(e.tilt_max_deg);
    o["total_rms_deg"] = r(e.total_rms_deg);
    o["heading_rms_deg"] = r(e.heading_rms_deg);
    o["roll_rms_deg"] = r(e.roll_rms_deg);
    o["pitch_rms_deg"] = r(e.pitch_rms_deg);
    o["yaw_rms_deg"] = r(e.yaw_rms_deg);
    o["final_tilt_deg"] = r(e.final_tilt_deg);
    o["nan_count"] = e.nan_count;
    o["converge_s"] = r(e.converge_s);
    o["samples"] = e.samples;
    if (!e.scored()) o["not_scored"] = e.unscored;
    j["estimators"][e.name] = o;
  }
  j["warnings"] = warnings;
  return j.dump(2) + "\n";
}

std::string reportMarkdown(const Scenario& s, const SimStats& st, const std::vector<EstimatorMetrics>& m,
                           const ReportExtras& x) {
  std::ostringstream r;
  char buf[512];
  r << "# " << s.name << "\n\n" << s.description << "\n\n";
  std::snprintf(buf, sizeof(buf), "Setup `%s`%s, %.1f s, seed %llu, physics step %.4g s, firmware loop %.0f Hz on %s.\n\n",
                s.setup.c_str(), s.setup == "wedge" ? (" (" + std::to_string(s.wedge_deg) + "°)").c_str() : "",
                s.duration_s, static_cast<unsigned long long>(s.seed), s.timestep_s, s.loop_hz, loopClockName(s.clock));
  r << buf;
  if (x.has_video) r << "Video: [video.mp4](video.mp4) (the translucent board is `" << s.video.ghost << "`'s attitude).\n\n";
  if (st.bursts_without_increment > 0) r << "**" << st.warnings.front() << ".**\n\n";
  r << "## Chip configuration (decoded from the registers the firmware wrote)\n\n```\n" << st.chip_config << "```\n\n";
  r << "## This device's error draw\n\n```\n" << st.chip_draw << "```\n\n";
  r << "## Calibration\n\n";
  const bool calibrated = s.calibration_samples > 0;
  if (!calibrated) {
    r << "None (`firmware.calibration_samples: 0`): the estimators take the values as the driver converted them, "
         "zero-rate and zero-g offsets included, from the first firmware pass.\n\n";
  } else if (st.calibration_end_s < 0) {
    std::snprintf(buf, sizeof(buf),
                  "%d samples at rest%s: not finished when the run ended at %.3f s, so there is no estimate.\n\n",
                  s.calibration_samples, s.calibrate_accel ? "" : " (gyro only)", s.duration_s);
    r << buf;
  } else {
    std::snprintf(buf, sizeof(buf),
                  "%d samples at rest%s, done at t = %.3f s. Offsets (LSB): gyro %.2f, %.2f, %.2f; accel %.2f, %.2f, %.2f "
                  "(Z rectified to +1 g).\n\n",
                  s.calibration_samples, s.calibrate_accel ? "" : " (gyro only)", st.calibration_end_s, st.offsets_lsb[0],
                  st.offsets_lsb[1], st.offsets_lsb[2], st.offsets_lsb[3], st.offsets_lsb[4], st.offsets_lsb[5]);
    r << buf;
  }
  r << (calibrated ? "## Metrics (after calibration, against the truth)\n\n"
                   : "## Metrics (no calibration: every firmware pass, against the truth)\n\n");
  for (const auto& e : m)
    if (!e.scored()) {
      r << "Not scored: " << e.unscored << " (every figure below is —, null in metrics.json).\n\n";
      break;
    }
  r << "| estimator | tilt RMS [°] | tilt max [°] | heading RMS [°] | total RMS [°] | roll RMS [°] | pitch RMS [°] | "
       "yaw RMS [°] | final tilt [°] | converged [s] | NaN |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& e : m) {
    if (!e.scored()) {
      r << "| `" << e.name << "` | — | — | — | — | — | — | — | — | — | " << e.nan_count << " |\n";
      continue;
    }
    char conv[32];
    if (e.converge_s < 0)
      std::snprintf(conv, sizeof(conv), "never");
    else
      std::snprintf(conv, sizeof(conv), "%.2f", e.converge_s);
    std::snprintf(buf, sizeof(buf), "| `%s` | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %s | %lld |\n",
                  e.name.c_str(), e.tilt_rms_deg, e.tilt_max_deg, e.heading_rms_deg, e.total_rms_deg, e.roll_rms_deg,
                  e.pitch_rms_deg, e.yaw_rms_deg, e.final_tilt_deg, conv, e.nan_count);
    r << buf;
  }
  r << "\nConverged: time from the first estimate until the tilt error stays below 1°. Tilt: angle between the true and estimated gravity directions; heading: rotation about the vertical; total: "
       "the whole attitude error. Roll, pitch, yaw: course convention R = Rz(yaw) Rx(roll) Ry(pitch).\n\n";
  if (!x.table.empty()) {
    r << "## The course's verification table (§5.1, §8.5.1)\n\n| position (true roll, pitch) | Ax [g] | Ay [g] | Az [g] | "
         "ROULIS acc [°] | TANGAGE acc [°] |\n|---|---|---|---|---|---|\n";
    for (const auto& row : x.table) {
      std::snprintf(buf, sizeof(buf), "| %+.1f°, %+.1f° | %.3f | %.3f | %.3f | %.2f | %.2f |\n", row.v[5], row.v[6],
                    row.v[0], row.v[1], row.v[2], row.v[3], row.v[4]);
      r << buf;
    }
    r << "\nOne row per hold of at least 2 s: means over its last second. Ax, Ay, Az as the driver converted the raw values "
         "(before calibration), ROULIS/TANGAGE from `accel_tilt` (choice 1, "
      << (calibrated ? "after calibration" : "uncalibrated: no calibration was done")
      << "). Expected: g·(−cos φ sin θ, sin φ, cos φ cos θ); on a wedge of angle θ, g·(−sin θ, 0, cos θ).\n\n";
  }
  if (x.table_skipped > 0) {
    if (x.table.empty())
      r << "## The course's verification table (§5.1, §8.5.1)\n\n";
    std::snprintf(buf, sizeof(buf),
                  "%s%d hold(s) of at least 2 s left out of the verification table: no estimate in their last second "
                  "(the firmware was still booting or calibrating).\n\n",
                  x.table.empty() ? "No row: " : "", x.table_skipped);
    r << buf;
  }
  if (!x.plots.empty()) {
    r << "## Plots\n\n";
    for (const auto& p : x.plots) r << "![" << p.substr(0, p.size() - 4) << "](" << p << ")\n\n";
  }
  r << "## Warnings\n\n";
  if (st.warnings.empty()) r << "None.\n";
  for (const auto& w : st.warnings) r << "- " << w << "\n";
  return r.str();
}

}  // namespace imubench
