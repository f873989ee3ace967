// The estimator registry: every firmware estimator as one entry (its name, its parameters with their defaults, ranges and
// docs as the scenario's `estimators:` key and the CLI's --estimators name them, and how to make a running one from the
// firmware library's settings struct, init, update and quaternion). The scenario loader, the CLI's list, the bench and
// app/pipeline/estimator_bank.h all read this one table: adding an estimator is its files in estimators/ and one entry in
// estimators.cc (a function returning its EstimatorInfo, named in estimatorCatalogue()'s list). (tests/firmware/
// bench_entries.h keeps its own table: it is compiled by avr-g++ into a 32 KB image, without the heap and the standard
// library this one uses.)
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "estimators/imu_math.h"
#include "estimators/own_angles.h"

namespace imubench {

struct ParamSpec {
  const char* key;
  double def;
  double min, max;
  bool is_bool;
  bool is_int;
  const char* doc;
};

// One estimator as a run uses it: its name and every parameter's value (defaults filled in).
struct EstimatorSpec {
  std::string name;
  std::vector<std::pair<std::string, double>> params;
  double param(const std::string& key) const;
};

// A firmware estimator's caller-owned state behind the two calls the firmware loop makes.
class RunningEstimator {
 public:
  virtual ~RunningEstimator() = default;
  virtual void update(const ImuVector& gyro_dps, const ImuVector& accel_g, float dt) = 0;
  virtual ImuQuaternion quaternion() const = 0;
  // Its own roll/pitch/yaw as the firmware computes and prints them (estimators/own_angles.h; issue 15).
  virtual ImuOwnAngles ownAngles() const = 0;
};

// Which sensors an estimator uses: the plots draw one column per family.
enum class EstimatorFamily { accelerometer, gyroscope, fusion };

struct EstimatorInfo {
  const char* name;
  const char* description;
  std::vector<ParamSpec> params;
  // The estimator initialised with the spec's parameters; loop_hz: the firmware loop's nominal rate.
  std::function<std::unique_ptr<RunningEstimator>(const EstimatorSpec& spec, double loop_hz)> make;
  // False: no heading (accelerometer only): heading, yaw and total errors are not scored (null, "—").
  bool has_heading = true;
  // The example sketch (estimators/arduino/examples/ImubenchRig) runs it and prints it in its E line (PIL), in the
  // catalogue's order.
  bool in_example_sketch = false;
  // Every other fact about it, set in the catalogue's one table (estimators.cc):
  EstimatorFamily family = EstimatorFamily::fusion;  // accelerometer only, gyroscope only, or both
  const char* colour = "#000000";  // its curves' colour in every plot and page (far apart within a family)
  // A general fusion filter, ranked against the others on real recordings (simreal's Spearman ρ); rig_blend, the
  // rig sketch's blend for its LCD, is none.
  bool ranked_filter = false;
  // The best filter on the real recordings (docs/real-data.md): the video's default ghost board.
  bool best_on_real_data = false;
  // Taught in the course (accel_tilt §8, the gyro sums §9, complementary §11.3, Madgwick §11.4, Kalman §11.5): under the
  // course view (outputs.angles: course) the plots draw these unless outputs.plots.estimators says otherwise; every
  // estimator of the run stays in the CSVs.
  bool in_course = false;
  // How its own angles (ownAngles) are parameterised, for the course's own-angles table, in English and French; null:
  // its quaternion in the course convention. (accel_tilt's and the gyro sums' depend on their parameters: the table's.)
  const char* own_angles_en = nullptr;
  const char* own_angles_fr = nullptr;
};

const std::vector<EstimatorInfo>& estimatorCatalogue();
const EstimatorInfo* findEstimator(const std::string& name);
// Whether the estimator gives a heading (false for accel_tilt and quat_acc: gravity alone says nothing of yaw);
// an unknown name counts as having one.
bool estimatorHasHeading(const std::string& name);
// Whether the course teaches it (EstimatorInfo::in_course); false for an unknown name.
bool estimatorInCourse(const std::string& name);
EstimatorSpec defaultSpec(const EstimatorInfo& info);
// The estimators of the example sketch (in_example_sketch), with their defaults, in its E line's order; its Madgwick
// steps the measured dt (measured_dt), or begin(F_ECH)'s fixed step when built with MADGWICK_FIXED_STEP.
std::vector<EstimatorSpec> exampleSketchEstimators(bool madgwick_fixed_step = false);
// The names of the ranked filters (ranked_filter), in the catalogue's order.
std::vector<std::string> rankedFilters();
// The one estimator with best_on_real_data.
const char* bestOnRealData();

}  // namespace imubench
