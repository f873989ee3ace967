// Scenario files (scenarios/*.yaml): loading, strict validation, --set overrides, and the resolved form written to a run's
// scenario.yaml. The schema is documented in docs/scenario-reference.md; this file is its one implementation.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/config/estimators.h"
#include "app/config/hand_motion.h"
#include "app/config/loop_clock.h"
#include "app/config/trajectory.h"
#include "app/util/lang.h"
#include "sensors/lsm6ds3.h"
#include "sim/motion.h"

namespace imubench {

// A bad scenario: the message names the file, line and column (or the --set argument) and the key.
struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One joint of a setup, as the scenario sees it.
struct SetupJoint {
  const char* name;
  bool hinge;  // hinge (deg, dps, rpm) or slide (m, mps)
};

enum class SetupKind { rig, table, wedge, motor_bench, hand };

// The setups and their MJCF files under models/.
struct SetupInfo {
  SetupKind kind;
  const char* name;        // rig | table | wedge | motor_bench | hand, as scenario files write it
  const char* model_file;  // relative to models/
  std::vector<SetupJoint> joints;
  std::vector<std::string> lockable;          // joints the setup can lock (the rig's knob: roll)
  std::vector<std::string> default_velocity;  // joints in velocity control unless the scenario says otherwise
};
const std::vector<SetupInfo>& setups();  // in SetupKind's order
const SetupInfo* findSetup(const std::string& name);
const SetupInfo& setupInfo(SetupKind kind);
const char* setupName(SetupKind kind);

// A joint value as written in the file (key with its unit suffix, value in that unit) and converted to SI.
struct JointValue {
  std::string key;     // e.g. "roll_deg", "yaw_rpm", "x_m"
  std::string joint;   // e.g. "roll"
  double value = 0;    // as written
  double si = 0;       // rad, rad/s, m or m/s
};

enum class MotionKind { hold, move, rate, sine, free, trajectory, hand };
const char* motionKindName(MotionKind kind);  // as scenario files write it (a hold is written hold_s)

struct MotionSpec {
  MotionKind kind = MotionKind::hold;
  double duration_s = 0;
  double freq_hz = 0;                 // sine
  double fade_s = 0;                  // sine: its fade in and out [s] (resolved: the default filled in)
  std::vector<JointValue> values;     // move, rate, sine
  std::vector<std::string> free;      // free
  TrajectorySpec trajectory;          // trajectory: the pose file, read into `track`
  HandMotionSpec hand;                // hand: the synthetic motion, made into `track`
  HandTranslationInfo hand_info;      // hand: what its translation became within the hand's reach
  double from_s = 0;                  // trajectory: where in the file the segment starts (its own t_s)
  std::shared_ptr<const PoseSource> track;
};

enum class JointControl { position, velocity };
enum class VideoQuality { fast, high };
enum class ChipVariant { lsm6ds3, lsm6ds3trc };
enum class FirmwareMode { host, pil };

struct Scenario {
  std::string source;       // the file it came from
  std::string name;
  std::string description;
  std::string description_fr;  // the same in French ("" when the file has none: the English one is shown)
  double duration_s = 0;
  uint64_t seed = 1;
  SetupKind setup = SetupKind::table;
  int wedge_deg = 45;                      // wedge only
  std::vector<JointValue> start;           // initial joint positions
  std::vector<std::string> locked;         // joints held by their lock
  std::vector<std::pair<std::string, JointControl>> control;  // joint -> position | velocity (every joint listed)
  double temp_start_c = 25, temp_end_c = 25;
  double timestep_s = 0.001;
  double blend_s = 0.1;
  std::vector<MotionSpec> motion;
  int truth_every = 1;

  // outputs
  Lang lang = Lang::en;  // outputs.lang; when the file and --set do not say: langFromEnvironment()
  bool lang_given = false;
  bool plots = true;    // angles.png, errors.png, raw.png (and allan.png for static scenarios), via gnuplot
  std::vector<std::string> plot_estimators;  // key: outputs.plots.estimators (issue 15): the plotted ones (empty: all)
  bool report = true;   // report.md
  bool own_angles = false;  // key: outputs.angles (issue 15): course (false) | own: the angles the report and plots show
  // outputs.serial.angles: which labels the sketch prints are which angles, in which convention (docs/your-sketch.en.md).
  struct SerialAngles {
    std::string roll, pitch, yaw;  // printed labels ("" = not mapped)
    std::string convention = "course";  // course | zyx | madgwick | choice1 | choice2 | choice3
    bool any() const { return !roll.empty() || !pitch.empty() || !yaw.empty(); }
  } serial_angles;
  struct Video {
    bool enabled = true;
    int width = 640, height = 480, fps = 30;
    std::string camera = "front";     // a camera of the model, or "free" (azimuth/elevation/distance below)
    double azimuth_deg = 135, elevation_deg = -25, distance_m = 0.35;
    bool track = false;               // a free camera that follows the board
    std::string ghost = bestOnRealData();   // the estimator whose attitude poses the translucent ghost board ("none": no ghost)
    VideoQuality quality = VideoQuality::fast;  // fast (no MSAA, no shadows) | high (4x MSAA, shadows, reflections)
  } video;

  // chip: the virtual LSM6DS3 (variant, I2C address, ODR clock error, error-model values in the units of their keys).
  ChipVariant chip_variant = ChipVariant::lsm6ds3;  // lsm6ds3 (WHO_AM_I 0x69) | lsm6ds3trc (0x6A)
  int chip_address = 0x6A;                // SA0 low 0x6A, high 0x6B
  double clock_ppm = 0;
  std::vector<std::pair<std::string, double>> chip_errors;  // every key of chipErrorKeys(), in that order
  // firmware: what the driver's begin() writes.
  std::string firmware_preset = "rig_sketch";
  int firmware_address = 0x6A;
  std::vector<std::pair<std::string, int>> registers;  // register name -> value, every writable CTRL register
  double loop_hz = 250;                 // the sketch's f_ech
  LoopClock clock = LoopClock::millis;  // how the loop measures its period
  int calibration_samples = 500;        // at rest, at the start (0: none)
  bool calibrate_accel = true;          // false: gyro offsets only (a board that starts tilted, e.g. on a wedge)
  double gyro_sensitivity_mdps_lsb = 0;  // key: firmware.gyro_sensitivity_mdps_lsb (issue 15): 0 = the datasheet's
  double boot_s = 0;                    // when setup() runs (begin(), then the loop); the chip is off before
  double loop_cost_us = 0;              // CPU time of one loop pass (Serial prints...): the next check waits for it
  FirmwareMode firmware_mode = FirmwareMode::host;  // host: the library compiled for the host | pil: the sketch's ELF on simavr
  int serial_every = 25;                // pil: the sketch prints every Nth estimator pass (1..255)
  bool madgwick_fixed_step = false;     // pil: the example sketch's Madgwick steps begin(F_ECH)'s 1/F_ECH (the mistake)
  // firmware.sketch: a student's sketch (an .ino or a sketch folder) run instead of the example (implies mode: pil);
  // the path as resolved (relative to the scenario file's folder, or to the current folder for --set / --sketch).
  std::string sketch;
  std::vector<std::string> libraries;  // firmware.libraries: more Arduino library folders for the sketch's build
  struct Press { int pin = 4; double at_s = 0, hold_s = 0.3; };
  std::vector<Press> presses;           // pil: push buttons (D4 recalibrates, D5 picks the filter shown)
  // estimators: which run, with every parameter (defaults filled in).
  std::vector<EstimatorSpec> estimators;
  bool estimators_none = false;  // `estimators: none` was written (allowed with firmware.sketch only)

  double chipError(const std::string& key) const;
  // The virtual chip's parameters (chip.*: variant, clock error, chip.errors in SI).
  ChipParams chipParams() const;

  // The motion as the driver takes it.
  std::vector<Segment> segments() const;
  std::vector<std::string> velocityJoints() const;
  double motionDuration() const;
  // Die temperature at time t: linear from temp_start_c at 0 to temp_end_c at duration_s.
  double temperatureAt(double t) const;
};

// The example sketch's own build (estimators/arduino/examples/ImubenchRig: F_ECH, CAL_SAMPLES = 2 s of it, PRINT_EVERY =
// 10 Hz of it): a PIL scenario that runs it and does not set firmware.loop_hz, calibration_samples or serial_every gets
// these, not host mode's 250 Hz / 500 / 25 (which a pass of that sketch cannot keep on the Uno).
constexpr int kExampleSketchLoopHz = 100;
constexpr int kExampleSketchCalibrationSamples = 2 * kExampleSketchLoopHz;
constexpr int kExampleSketchSerialEvery = kExampleSketchLoopHz / 10;

// The description a person reads in `lang`: description_fr under French when the file has one, else description.
inline const std::string& scenarioDescription(const Scenario& s, Lang lang) {
  return lang == Lang::fr && !s.description_fr.empty() ? s.description_fr : s.description;
}

// The register presets of firmware.preset: name -> (register, value) in the order begin() writes them.
const std::vector<std::pair<std::string, std::vector<std::pair<std::string, int>>>>& registerPresets();

// Loads and validates a scenario file, then selects `estimators` ("a,b", the CLI's --estimators: those estimators with
// the file's parameters for them) and applies `sets` ("key.path=value", the CLI's --set: one value changed, everything
// else kept), with the same validation. Throws ScenarioError (Interrupted if stopped while reading a pipe). The file
// must be a regular file or a pipe of at most 1 MiB holding one YAML document.
Scenario loadScenario(const std::string& path, const std::vector<std::string>& sets = {}, const std::string& estimators = "");
// The same from text (tests; `source` names it in messages).
Scenario parseScenario(const std::string& text, const std::string& source, const std::vector<std::string>& sets = {},
                       const std::string& estimators = "");
// A scenario file's text, as loadScenario reads it (the same checks).
std::string readScenarioFile(const std::string& path);

// The one rule for every number: in scenario files, --set, --seed, --duration and sweep's --param. Decimal (leading zeros
// are decimal, never octal: 010 is 10), or an integer written 0x... (hex) or 0b... (binary), a sign allowed; nothing
// before or after it. Range: an integer beyond 64 bits, or a number beyond the double range (1e999); a number below it
// (1e-320, subnormal) is accepted as the nearest double.
enum class NumberParse { Ok, Bad, Range };
NumberParse parseInteger(const std::string& text, long long& out);
NumberParse parseNumber(const std::string& text, double& out);

// --sketch PATH as the --set it stands for: firmware.sketch="PATH" (YAML double quotes, escaped: any path is one string).
std::string sketchSet(const std::string& path);

// The resolved scenario (every default filled in, the seed recorded), as YAML that loadScenario reads back unchanged.
std::string toYaml(const Scenario& s);

// Every key of the schema as a Markdown table (key, type and range, default, what it does): `imubench schema`, and the
// docs/scenario-reference.md's key reference, which a test keeps equal to it.
std::string schemaMarkdown();

}  // namespace imubench
