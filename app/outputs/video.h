// video.mp4: frames at outputs.video.fps in simulated time, the ghost board posed by one estimator, a HUD like the rig's
// LCD, and the progress line on a terminal. The GL context is made at the first frame, never when the video is off.
#pragma once

#include <memory>
#include <string>

#include "app/pipeline/simulate.h"
#include "app/util/progress.h"
#include "sim/render.h"

namespace imubench {

class VideoRecorder {
 public:
  VideoRecorder(const Scenario& s, std::string path);
  ~VideoRecorder();
  // The latest samples, for the HUD and the ghost.
  void onImu(const ImuRow& r);
  void onEstimate(const EstimateRow& r);
  void onLcd(const std::string& text) { lcd_ = text; }
  // One frame: the world posed as the physics was at truth t.
  void frame(World& w, const TruthSample& t);
  // Closes the file (if a frame was drawn) and ends the progress line.
  void close();
  long long frames() const;
  double fps() const;  // frames rendered (and encoded) per second of wall time

 private:
  void open(World& w);
  std::string angles(size_t k) const;
  void hud(const TruthSample& t, std::string& labels, std::string& values, std::string& warning) const;
  void progress() const;

  const Scenario& s_;
  std::string path_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<VideoEncoder> encoder_;
  size_t ghost_, at_index_, ge_index_;
  long long total_frames_;
  ProgressLine line_{stdout};
  double render_wall_ = 0;
  EstimateRow last_est_;
  bool have_est_ = false;
  std::string lcd_;  // pil: the rig's LCD as the sketch drew it
  int16_t last_raw_[6] = {};
};

}  // namespace imubench
