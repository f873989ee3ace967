// video.mp4: frames at outputs.video.fps in simulated time, the ghost board posed by one estimator, the body and world
// axes, a side panel (the HUD and a 16x2 LCD like the rig's) and the progress line on a terminal. The GL context is made
// at the first frame, never when the video is off.
#pragma once

#include <memory>
#include <string>

#include "app/pipeline/simulate.h"
#include "app/util/progress.h"
#include "sim/render.h"

namespace imubench {

// The rig's sketch (the course's §10.2 rig, its IMU_Gyroscope repository's platine_IMU.ino, as on the rig's photo) and
// its 16x2 LCD. Every pass of loop(), when more than 200 ms of millis() have passed since the last refresh, it clears
// the display and prints
//   "R:" roulis_pot ";" roulis_acc ";" roulis_gyr        (line 1, ROULIS)
//   "T:" tangage_pot ";" tangage_acc ";" tangage_gyr     (line 2, TANGAGE)
// the potentiometers' angle as the int16 of its two-point conversion, the accelerometer's and the gyro's through
// Arduino's print(float, 0). Before the first refresh it still shows its calibration message.
namespace sketch {
// The sketch's two-point conversion of the 10-bit ADC counts [deg]: roll -90/+90 deg at 876/158 (A0), pitch -90/+90 deg
// at 161/885 (A1), in float and rounded as Arduino's round() (half away from zero).
int potRollDeg(int counts);
int potPitchDeg(int counts);
// Arduino's Print::print(float, 0): a '-' for a negative value, then the magnitude + 0.5 truncated ("-0" for -0.3),
// "nan", "inf", "ovf" beyond +-4294967040.
std::string print0(float value);
// One line of the display as the sketch prints it after lcd.clear(): "R:36;34;29". `pot` < -9999: no potentiometer
// (a setup other than the rig), printed "--". The display shows the first 16 characters.
std::string lcdLine(char axis, int pot, float acc_deg, float gyr_deg);
// The accelerometer's roll and pitch [deg] as the sketch computes them (its choice 1) from the specific force in the
// body frame: roulis = atan2(ay, +-sqrt(ax^2 + az^2)) (the sign of az), tangage = atan2(-ax, az).
void accelAngles(const double f_body[3], double& roll_deg, double& pitch_deg);

class Lcd {
 public:
  Lcd();
  // One pass of loop() at time t [s] (after the calibration), with the angles of this pass. Returns true when the
  // display was refreshed.
  bool pass(double t_s, int pot_roll, int pot_pitch, float acc_roll, float acc_pitch, float gyr_roll, float gyr_pitch);
  const std::string& line(int row) const { return line_[row]; }

 private:
  long long t1_ms_ = -1;  // millis() of the last refresh (the end of setup() before the first)
  std::string line_[2];
};
}  // namespace sketch

class VideoRecorder {
 public:
  VideoRecorder(const Scenario& s, std::string path);
  ~VideoRecorder();
  // The latest samples, for the HUD, the LCD and the ghost.
  void onImu(const ImuRow& r);
  void onEstimate(const EstimateRow& r);
  void onLcd(const std::string& text) { lcd_ = text; }
  // One frame: the world posed as the physics was at truth t.
  void frame(World& w, const TruthSample& t);
  // Closes the file (if a frame was drawn) and ends the progress line.
  void close();
  long long frames() const;
  double fps() const;  // frames rendered (and encoded) per second of wall time
  // The side panel of the frame at truth t (tests read it).
  Overlay overlay(const TruthSample& t) const;
  // A student's worksheet video (imubench worksheet): the panel keeps only the time and the axes' colours, no angle,
  // no warning, no LCD, no ghost board, nothing that holds an answer.
  void answerFree(bool on) { answer_free_ = on; }

 private:
  void open(World& w);
  HudRow angles(const std::string& label, size_t k, bool heading) const;
  void progress() const;

  const Scenario& s_;
  std::string path_;
  bool answer_free_ = false;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<VideoEncoder> encoder_;
  size_t ghost_, at_index_, ge_index_;
  long long total_frames_;
  ProgressLine line_{stdout};
  double render_wall_ = 0;
  EstimateRow last_est_;
  bool have_est_ = false;
  std::string lcd_;  // pil: the rig's LCD as the sketch drew it
  sketch::Lcd sketch_lcd_;  // host: the rig sketch's LCD from this run's samples and estimates
  int16_t last_raw_[6] = {};
  bool has_pots_ = false;
  uint16_t pot_counts_[2] = {};
};

}  // namespace imubench
