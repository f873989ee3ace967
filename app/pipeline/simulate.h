// The pipeline of one run: the MuJoCo world set up as the scenario says, the motion driver, truth every physics step,
// the virtual chip and the firmware loop, handing samples to hooks (the output sinks, app/outputs/sinks.h).
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "app/config/scenario.h"
#include "estimators/imu_math.h"
#include "estimators/own_angles.h"
#include "sensors/lsm6ds3.h"
#include "sim/motion.h"
#include "sim/truth.h"

namespace imubench {

// The project's root (models/, scenarios/): $IMUBENCH_HOME, else the source tree the binary was built from.
std::string imubenchHome();
std::string modelPath(const Scenario& s);

// One chip output sample as the firmware read it through the bus (data-ready driven: every sample is read).
struct ImuRow {
  double t = 0;                  // s, the chip's ODR tick
  bool new_g = false, new_xl = false;  // STATUS_REG's GDA / XLDA as the firmware read it before the outputs
  int16_t raw_g[3] = {}, raw_a[3] = {}, raw_temp = 0;  // int16 as assembled from the registers
  float g_dps[3] = {}, a_g[3] = {}, temp_c = 0;       // the firmware's conversions
  bool has_pots = false;         // the rig's potentiometers
  uint16_t pot_roll = 0, pot_pitch = 0;
  bool calibrated = false;       // the firmware's offsets were known: cal_* = (raw - offset) x sensitivity
  float cal_g_dps[3] = {}, cal_a_g[3] = {};
};

struct SimStats {
  long long steps = 0;
  double wall_s = 0;
  std::chrono::steady_clock::time_point loop_start;  // when the first physics step began (model loaded, chip made)
  std::vector<std::string> warnings;
  ChipSummary chip;               // its registers as the firmware wrote them, decoded, and this device's error draw
  long long gyro_samples = 0, accel_samples = 0, gyro_clipped = 0, accel_clipped = 0;
  double calibration_end_s = -1;  // when the firmware's calibration finished (-1: never)
  double gyro_fs_dps = 0, accel_fs_g = 0, odr_xl_hz = 0;
  float offsets_lsb[6] = {};      // its offsets: gyro X, Y, Z, accel X, Y, Z
  long long bursts_without_increment = 0;  // multi-byte reads the chip answered with IF_INC off (one register n times)
  std::string unscored;           // why the estimates are not scored (empty: they are)
  std::string unscored_fr;        // the same in French (the report's)
  // firmware.mode: pil (app/pipeline/pil_run.h): the UART's text, the AVR's cycles, the loop as measured at the chip.
  bool pil = false;
  std::string serial;
  unsigned long long pil_cycles = 0;
  long long pil_passes = 0, pil_uart_bytes = 0, pil_twi_bytes = 0;
  double pil_period_s = 0, pil_jitter_s = 0, pil_period_min_s = 0, pil_period_max_s = 0;
  double pil_cpu_load = 0;  // share of the time in loop() calls that did work (used the I2C bus)
  long long pil_loop_calls = 0;
  // Every line the sketch printed ('\n'-terminated; '\r' dropped), with the emulated time its last byte left the UART,
  // and the Grove LCD at each change of its text or colour (serial.csv and lcd.csv).
  struct SerialLine {
    double t;
    std::string text;
    Eigen::Quaterniond q_true{1, 0, 0, 0};  // the truth at t (the nearest physics step)
    bool still = false;                     // the board at rest then (|omega| < 1 dps, |f| within 1 % of g)
    // The sketch read the chip's outputs before its first sample (their power-on zeros) since the previous line: its
    // values may be those zeros (not scored).
    bool before_data = false;
    bool unterminated = false;  // the text after the last '\n' at the end of the run (never ended by println)
  };
  std::vector<SerialLine> serial_lines;
  struct LcdState {
    double t;
    std::string line0, line1;
    int r, g, b;
  };
  std::vector<LcdState> lcd_states;
  // firmware.sketch: the student's sketch as built (app/pipeline/sketch_build.h).
  std::string sketch_name;
  long long sketch_flash_bytes = 0, sketch_ram_bytes = 0;
  bool sketch_cached = false;
  double sketch_build_s = 0;
};

// One pass of the firmware loop's estimators (after calibration): the time and every estimator's quaternion.
struct EstimateRow {
  double t = 0;
  std::vector<ImuQuaternion> q;  // in the order of Scenario::estimators
  std::vector<ImuOwnAngles> own;  // each one's own angles, same order (empty when unknown: pil, replay)
  TruthSample truth;             // the truth at the same instant
};

// imubench live (app/verbs/live.h): a run without an end, whose motion a person gives while it goes.
struct LiveHooks {
  // On the physics thread before every step, with the step's time, the world and the run's motion driver: the live
  // lab paces the run to the wall clock and appends the motion it plans (MotionDriver::append). false: the run ends
  // there (simulate() returns normally).
  std::function<bool(double t, const World& w, MotionDriver& driver)> step;
  // On the sensing thread before each sample reaches the emulated Uno (firmware.mode pil): the push buttons pressed
  // since the last call, their at_s in simulated time (not before the sample's).
  std::function<void(double t, std::vector<Scenario::Press>& presses)> presses;
  long long batch_steps = 10;  // physics steps a batch hands the sensing thread (a run's 256 would lag 0.26 s)
};

// Called on simulate()'s worker thread (one thread, in simulated-time order; simulate() returns after the last). An
// exception a hook throws ends the run and comes out of simulate().
struct SimHooks {
  std::function<void(const TruthSample&)> truth;    // every physics step
  std::function<void(const ImuRow&)> imu;           // every chip output sample
  std::function<void(const EstimateRow&)> estimate; // every firmware loop pass that updated the estimators
  double frame_hz = 0;                              // > 0: call `frame` at these instants of simulated time
  // A copy of the world posed as the physics was at that step (positions and what follows from them), for drawing.
  std::function<void(World&, const TruthSample&)> frame;
  std::function<void(const std::string&)> lcd;      // pil: the Grove LCD's text changed (2 lines, then "rgb r,g,b")
  std::function<void(uint8_t reg, const uint8_t* bytes, int n, double t)> pil_read;  // pil: a read of the chip ended
  std::function<void(const SimStats::SerialLine&)> serial;  // pil: the sketch ended a line (as serial.csv gets it)
  const LiveHooks* live = nullptr;  // imubench live: no duration, the motion given as the run goes
};

// The scenario's world as simulate() starts it (its model and timestep, start positions, locks, the wedge's board
// placed) and its motion driver: the physics loop is mj_step1, driver.apply(w, d->time), stepWithTruthAcceleration
// (mj_step2 with the accelerometer reading the acceleration the integrator applies).
World scenarioWorld(const Scenario& s);
MotionDriver scenarioDriver(const World& w, const Scenario& s);

// The virtual chip's parameters for a scenario (chip.*).
ChipParams chipParams(const Scenario& s);

// Runs the physics, the virtual LSM6DS3 and the firmware driver's reads. Throws SimError, ScenarioError (the
// firmware's begin() failed: wrong address), Interrupted.
SimStats simulate(const Scenario& s, const SimHooks& hooks);
SimStats simulate(const Scenario& s, const std::function<void(const TruthSample&)>& on_truth);

}  // namespace imubench
