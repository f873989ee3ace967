#include "app/config/estimators.h"

#include <stdexcept>

#include "estimators/accel_tilt.h"
#include "estimators/complementary.h"
#include "estimators/gyro_integration.h"
#include "estimators/kalman.h"
#include "estimators/madgwick.h"
#include "estimators/mahony.h"
#include "estimators/quaternion_filters.h"
#include "estimators/vqf.h"

namespace imubench {

namespace {

// One firmware estimator's state (value-initialised, then its init) and its update, quaternion and own-angles functions.
template <class State, class Update, class Quat, class Own>
class Running final : public RunningEstimator {
 public:
  Running(Update update, Quat quat, Own own) : update_(update), quat_(quat), own_(own) {}
  void update(const ImuVector& g, const ImuVector& a, float dt) override { update_(&state, g, a, dt); }
  ImuQuaternion quaternion() const override { return quat_(&state); }
  ImuOwnAngles ownAngles() const override { return own_(&state); }
  State state{};

 private:
  Update update_;
  Quat quat_;
  Own own_;
};

// update: State*, gyro [dps], accel [g], dt [s]; quat: const State* -> ImuQuaternion; own: const State* -> ImuOwnAngles.
template <class State, class Init, class Update, class Quat, class Own>
std::unique_ptr<RunningEstimator> running(Init init, Update update, Quat quat, Own own) {
  auto r = std::make_unique<Running<State, Update, Quat, Own>>(update, quat, own);
  init(&r->state);
  return r;
}

float value(const EstimatorSpec& e, const char* key) { return static_cast<float>(e.param(key)); }
bool flag(const EstimatorSpec& e, const char* key) { return e.param(key) != 0; }

// One entry per estimator: its name, description, parameters (key, default, min, max, bool, integer, doc), how a
// running one is made from the firmware library's settings struct, and whether it has a heading.
EstimatorInfo accelTiltEntry() {
  return {"accel_tilt",
          "roll/pitch from the accelerometer alone (course §8), static only",
          {{"choice", 1, 1, 3, false, true,
            "the course's parameterisation: 1 roll then pitch, 2 pitch then roll, 3 independent"}},
          [](const EstimatorSpec& e, double) {
            AccelTiltSettings st = accelTiltDefaultSettings;
            st.choice = static_cast<uint8_t>(e.param("choice"));
            return running<AccelTilt>(
                [&](AccelTilt* s) { accelTiltInit(s, &st); },
                [](AccelTilt* s, const ImuVector&, const ImuVector& a, float) { accelTiltUpdate(s, a); },
                accelTiltQuaternion, accelTiltOwnAngles);
          },
          false};
}

EstimatorInfo gyroNaiveEntry() {
  return {"gyro_naive",
          "per-axis gyro integration (§9.3)",
          {{"wrap", 0, 0, 1, true, false,
            "wrap the sums into ±180° (§10.4); off, as the §9.4 sketch: they grow past 180°"}},
          [](const EstimatorSpec& e, double) {
            GyroNaiveSettings st = gyroNaiveDefaultSettings;
            st.wrap = flag(e, "wrap");
            return running<GyroNaive>(
                [&](GyroNaive* s) { gyroNaiveInitWith(s, &st); },
                [](GyroNaive* s, const ImuVector& g, const ImuVector&, float dt) { gyroNaiveUpdate(s, g, dt); },
                gyroNaiveQuaternion, gyroNaiveOwnAngles);
          }};
}

EstimatorInfo gyroEulerEntry() {
  return {"gyro_euler",
          "Euler-rate gyro integration with the ±180° wrap (§9.5.3, §10.4)",
          {{"use_accel_angles", 1, 0, 1, true, false,
            "rates at the accelerometer's angles, as the course's sketch (else the integrated ones)"},
           {"wrap", 1, 0, 1, true, false, "wrap the angles into ±180° (§10.4); off: the sums grow past 180°"}},
          [](const EstimatorSpec& e, double) {
            GyroEulerSettings st = gyroEulerDefaultSettings;
            st.useAccelAngles = flag(e, "use_accel_angles");
            st.wrap = flag(e, "wrap");
            return running<GyroEuler>([&](GyroEuler* s) { gyroEulerInit(s, &st); }, gyroEulerUpdate,
                                      gyroEulerQuaternion, gyroEulerOwnAngles);
          }};
}

EstimatorInfo complementaryEntry() {
  return {"complementary",
          "recursive complementary filter, alpha from f_ech and f_c (§11.3)",
          {{"cutoff_hz", 0.5, 1e-4, 100, false, false, "f_c: alpha = tau / (tau + dt), tau = 1 / (2 pi f_c)"},
           {"alpha", 0, 0, 0.99999, false, false, "a fixed alpha instead (0: from cutoff_hz and dt)"}},
          [](const EstimatorSpec& e, double) {
            ComplementarySettings st = complementaryDefaultSettings;
            st.cutoffHz = value(e, "cutoff_hz");
            st.alpha = value(e, "alpha");
            return running<Complementary>([&](Complementary* s) { complementaryInit(s, &st); }, complementaryUpdate,
                                          complementaryQuaternion, complementaryOwnAngles);
          }};
}

EstimatorInfo rigBlendEntry() {
  return {"rig_blend",
          "the rig sketch's non-recursive 0.9 gyro integral + 0.1 accelerometer blend",
          {{"gyro_weight", 0.9, 0, 1, false, false, "weight of the pure gyro integral"}},
          [](const EstimatorSpec& e, double) {
            RigBlendSettings st = rigBlendDefaultSettings;
            st.gyroWeight = value(e, "gyro_weight");
            return running<RigBlend>([&](RigBlend* s) { rigBlendInit(s, &st); }, rigBlendUpdate, rigBlendQuaternion,
                                     rigBlendOwnAngles);
          }};
}

EstimatorInfo madgwickEntry() {
  return {"madgwick",
          "Madgwick's gradient-descent filter, Arduino MadgwickAHRS-compatible (§11.4)",
          {{"beta", 0.1, 0, 10, false, false, "gain (2 x the proportional gain)"},
           {"init_from_accel", 0, 0, 1, true, false, "start from the first accelerometer sample (else identity)"},
           {"fast_inv_sqrt", 1, 0, 1, true, false, "the Arduino library's fast inverse square root (else 1/sqrtf)"},
           {"measured_dt", 0, 0, 1, true, false,
            "step by the loop's measured dt (the example sketch) instead of begin(loop_hz)'s fixed 1/loop_hz (the "
            "Arduino library's updateIMU: a loop at f' integrates f'/loop_hz of every rotation)"}},
          [](const EstimatorSpec& e, double loop_hz) {
            MadgwickSettings st = madgwickDefaultSettings;
            st.beta = value(e, "beta");
            st.initFromAccel = flag(e, "init_from_accel");
            st.fastInvSqrt = flag(e, "fast_inv_sqrt");
            st.sampleFreqHz = static_cast<float>(loop_hz);  // the sketch's begin(f_ech)
            if (flag(e, "measured_dt"))
              return running<MadgwickState>([&](MadgwickState* s) { madgwickInit(s, &st); },
                                            [](MadgwickState* s, const ImuVector& g, const ImuVector& a, float dt) {
                                              madgwickUpdateImuDt(s, g.x, g.y, g.z, a.x, a.y, a.z, dt);
                                            },
                                            madgwickQuaternion, madgwickOwnAngles);
            return running<MadgwickState>([&](MadgwickState* s) { madgwickInit(s, &st); },
                                          [](MadgwickState* s, const ImuVector& g, const ImuVector& a, float) {
                                            madgwickUpdateImu(s, g.x, g.y, g.z, a.x, a.y, a.z);
                                          },
                                          madgwickQuaternion, madgwickOwnAngles);
          }};
}

EstimatorInfo mahonyEntry() {
  return {"mahony",
          "Mahony's complementary filter on SO(3)",
          {{"kp", 0.5, 0, 100, false, false, "proportional gain [1/s]"},
           {"ki", 0, 0, 10, false, false, "integral gain [1/s^2]"}},
          [](const EstimatorSpec& e, double) {
            MahonySettings st = mahonyDefaultSettings;
            st.kp = value(e, "kp");
            st.ki = value(e, "ki");
            return running<Mahony>([&](Mahony* s) { mahonyInit(s, &st); }, mahonyUpdate, mahonyQuaternion,
                                   mahonyOwnAngles);
          }};
}

EstimatorInfo kalmanEntry() {
  return {"kalman",
          "classic 1-axis angle + gyro-bias Kalman filter per roll and pitch (§11.5)",
          {{"q_angle", 0.001, 1e-9, 10, false, false, "angle process noise [deg^2/s]"},
           {"q_bias", 0.003, 1e-9, 10, false, false, "bias process noise [(deg/s)^2/s]"},
           {"r_measure", 0.03, 1e-9, 100, false, false, "accelerometer angle variance [deg^2]"}},
          [](const EstimatorSpec& e, double) {
            KalmanSettings st = kalmanDefaultSettings;
            st.qAngle = value(e, "q_angle");
            st.qBias = value(e, "q_bias");
            st.rMeasure = value(e, "r_measure");
            return running<Kalman>([&](Kalman* s) { kalmanInit(s, &st); }, kalmanUpdate, kalmanQuaternion,
                                   kalmanOwnAngles);
          }};
}

EstimatorInfo quatGyroEntry() {
  return {"quat_gyro",
          "quaternion integration of the gyro (§13.1.5)",
          {{"start_from_accel", 0, 0, 1, true, false, "start from the accelerometer quaternion (else identity)"}},
          [](const EstimatorSpec& e, double) {
            QuatGyroSettings st = quatGyroDefaultSettings;
            st.startFromAccel = flag(e, "start_from_accel");
            return running<QuatGyro>([&](QuatGyro* s) { quatGyroInit(s, &st); }, quatGyroUpdate, quatGyroQuaternion,
                                     quatGyroOwnAngles);
          }};
}

EstimatorInfo quatAccEntry() {
  return {"quat_acc",
          "accelerometer quaternion, Valenti et al. (§13.1.6)",
          {},
          [](const EstimatorSpec&, double) {
            return running<QuatAcc>(
                quatAccInit, [](QuatAcc* s, const ImuVector&, const ImuVector& a, float) { quatAccUpdate(s, a); },
                quatAccQuaternion, quatAccOwnAngles);
          },
          false};
}

EstimatorInfo vqfEntry() {
  return {
      "vqf",
      "VQF-class filter (Laidig & Seel 2023, 6-axis): accelerometer low-passed in an almost-inertial frame, "
      "rest detection, gyro-bias Kalman filter at rest and in motion",
      {{"tau_acc_s", 3, 0.01, 1000, false, false,
        "accelerometer low-pass time constant (Butterworth, f_c = sqrt2/(2 pi tau))"},
       {"rest_bias_est", 1, 0, 1, true, false, "estimate the gyro bias at rest"},
       {"motion_bias_est", 1, 0, 1, true, false, "estimate the gyro bias in motion"},
       {"bias_sigma_init_dps", 0.5, 1e-4, 100, false, false, "initial bias uncertainty"},
       {"bias_forgetting_time_s", 100, 0.01, 1e6, false, false, "time for the bias uncertainty to grow by 0.1 deg/s"},
       {"bias_clip_dps", 2, 0, 100, false, false, "largest bias estimate and innovation"},
       {"bias_sigma_motion_dps", 0.5, 1e-4, 100, false, false, "measurement sigma of the motion bias update"},
       {"bias_vertical_forgetting_factor", 1e-4, 0, 1, false, false,
        "weight of the zero measurement of the vertical bias"},
       {"bias_sigma_rest_dps", 0.03, 1e-4, 100, false, false, "measurement sigma of the rest bias update"},
       {"rest_min_t_s", 1.5, 0, 100, false, false, "rest: conditions held this long"},
       {"rest_filter_tau_s", 0.5, 0.01, 100, false, false, "rest: low-pass time constant"},
       {"rest_th_gyr_dps", 2, 0, 100, false, false, "rest: |gyro - its low-pass| below this"},
       {"rest_th_acc_mps2", 0.5, 0, 100, false, false, "rest: |accel - its low-pass| below this"}},
      [](const EstimatorSpec& e, double loop_hz) {
        VqfSettings st = vqfDefaultSettings;
        st.sampleRateHz = static_cast<float>(loop_hz);  // the filters are designed for the loop's nominal rate
        st.tauAcc = value(e, "tau_acc_s");
        st.restBiasEst = flag(e, "rest_bias_est");
        st.motionBiasEst = flag(e, "motion_bias_est");
        st.biasSigmaInit = value(e, "bias_sigma_init_dps");
        st.biasForgettingTime = value(e, "bias_forgetting_time_s");
        st.biasClip = value(e, "bias_clip_dps");
        st.biasSigmaMotion = value(e, "bias_sigma_motion_dps");
        st.biasVerticalForgettingFactor = value(e, "bias_vertical_forgetting_factor");
        st.biasSigmaRest = value(e, "bias_sigma_rest_dps");
        st.restMinT = value(e, "rest_min_t_s");
        st.restFilterTau = value(e, "rest_filter_tau_s");
        st.restThGyr = value(e, "rest_th_gyr_dps");
        st.restThAcc = value(e, "rest_th_acc_mps2");
        return running<Vqf>([&](Vqf* s) { vqfInit(s, &st); }, vqfUpdate, vqfQuaternion, vqfOwnAngles);
      }};
}

// The facts an entry's function leaves to the table: family, colour, ranked on real data, in the example sketch.
EstimatorInfo with(EstimatorInfo e, EstimatorFamily family, const char* colour, bool ranked, bool in_sketch = false,
                   bool best_on_real = false) {
  e.family = family;
  e.colour = colour;
  e.ranked_filter = ranked;
  e.in_example_sketch = in_sketch;
  e.best_on_real_data = best_on_real;
  return e;
}

// Its own angles' parameterisation, as the own-angles table names it.
EstimatorInfo ownAngles(EstimatorInfo e, const char* en, const char* fr) {
  e.own_angles_en = en;
  e.own_angles_fr = fr;
  return e;
}

// Taught in the course: the plots' default under the course view.
EstimatorInfo course(EstimatorInfo e) {
  e.in_course = true;
  return e;
}

const char kEulerStateEn[] = "its Euler state (course convention)";
const char kEulerStateFr[] = "son état en angles d'Euler (convention du cours)";

}  // namespace

// The catalogue, in the order every table and plot lists it. Colours: far apart in hue and lightness within a family
// (the truth is black).
const std::vector<EstimatorInfo>& estimatorCatalogue() {
  using F = EstimatorFamily;
  static const std::vector<EstimatorInfo> cat = {
      //    entry                 family            colour     ranked  sketch  best on real data
      course(with(accelTiltEntry(), F::accelerometer, "#d62728", false)),
      course(with(gyroNaiveEntry(), F::gyroscope,     "#ff7f0e", false)),
      course(with(gyroEulerEntry(), F::gyroscope,     "#2ca02c", false)),
      course(ownAngles(with(complementaryEntry(), F::fusion, "#1f77b4", true, true), kEulerStateEn, kEulerStateFr)),
      ownAngles(with(rigBlendEntry(), F::fusion, "#ff7f0e", false), "the rig sketch's blend, as its LCD shows",
                "le mélange du programme du support, comme sur son LCD"),
      course(ownAngles(with(madgwickEntry(), F::fusion, "#2ca02c", true, true),
                       "Arduino MadgwickAHRS getRoll/getPitch/getYaw: ZYX, yaw + 180° (§11.4)",
                       "getRoll/getPitch/getYaw de MadgwickAHRS : ZYX, lacet + 180° (§11.4)")),
      with(mahonyEntry(),        F::fusion,        "#d62728", true),
      course(ownAngles(with(kalmanEntry(), F::fusion, "#9467bd", true, true), kEulerStateEn, kEulerStateFr)),
      with(quatGyroEntry(),      F::gyroscope,     "#9467bd", false),
      with(quatAccEntry(),       F::accelerometer, "#1f77b4", false),
      with(vqfEntry(),           F::fusion,        "#e377c2", true,   false,  true),
  };
  return cat;
}

bool estimatorInCourse(const std::string& name) {
  const EstimatorInfo* e = findEstimator(name);
  return e && e->in_course;
}

const EstimatorInfo* findEstimator(const std::string& name) {
  for (const auto& e : estimatorCatalogue())
    if (name == e.name) return &e;
  return nullptr;
}

double EstimatorSpec::param(const std::string& key) const {
  for (const auto& p : params)
    if (p.first == key) return p.second;
  throw std::logic_error("estimator " + name + " has no parameter " + key);
}

EstimatorSpec defaultSpec(const EstimatorInfo& info) {
  EstimatorSpec s;
  s.name = info.name;
  for (const auto& p : info.params) s.params.emplace_back(p.key, p.def);
  return s;
}

std::vector<EstimatorSpec> exampleSketchEstimators(bool madgwick_fixed_step) {
  std::vector<EstimatorSpec> v;
  for (const auto& e : estimatorCatalogue())
    if (e.in_example_sketch) v.push_back(defaultSpec(e));
  // Its Madgwick is given the measured dt (updateIMU(..., dt)), unless built with MADGWICK_FIXED_STEP.
  for (auto& spec : v)
    if (spec.name == "madgwick")
      for (auto& p : spec.params)
        if (p.first == "measured_dt") p.second = madgwick_fixed_step ? 0 : 1;
  return v;
}

std::vector<std::string> rankedFilters() {
  std::vector<std::string> v;
  for (const auto& e : estimatorCatalogue())
    if (e.ranked_filter) v.push_back(e.name);
  return v;
}

const char* bestOnRealData() {
  for (const auto& e : estimatorCatalogue())
    if (e.best_on_real_data) return e.name;
  throw std::logic_error("no estimator is best_on_real_data");
}

bool estimatorHasHeading(const std::string& name) {
  const EstimatorInfo* e = findEstimator(name);
  return e == nullptr || e->has_heading;
}

}  // namespace imubench
