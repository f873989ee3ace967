#include "app/verbs/replay.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "app/outputs/csv.h"
#include "app/util/run_dir.h"
#include "app/verbs/run.h"

namespace imubench {

std::vector<ImuQuaternion> runEstimators(const std::vector<ReplaySample>& samples, const std::vector<EstimatorSpec>& estimators,
                                         double rate_hz, std::vector<ImuOwnAngles>* own) {
  EstimatorBank bank(estimators, rate_hz);
  if (own) own->clear();
  std::vector<ImuQuaternion> q;
  q.reserve(samples.size() * bank.size());
  const float dt = static_cast<float>(1.0 / rate_hz);
  for (const auto& s : samples) {
    bank.update(s.gyro_dps, s.acc_g, dt);
    for (size_t k = 0; k < bank.size(); ++k) q.push_back(bank.quaternion(k));
    if (own)
      for (size_t k = 0; k < bank.size(); ++k) own->push_back(bank.ownAngles(k));
    if (stopRequested()) throw Interrupted("interrupted");
  }
  return q;
}

ReplayResult runReplay(const std::string& input, double rate_hz, const std::vector<EstimatorSpec>& estimators,
                       const std::string& resolved_yaml, const std::string& out, bool force, const ReplayOptions& options) {
  // Everything is read and checked before the output directory exists.
  const std::vector<ReplaySample> samples = readReplaySamples(input);
  ReplayTruth truth = readReplayTruth(input, options.mask);
  if (!truth.present && options.align != HeadingAlign::kNone)
    throw ReplayError(input +
                      msgText(": --heading-align needs a truth (true_q_w, true_q_x, true_q_y, true_q_z columns)",
                              ": --heading-align demande une vérité (colonnes true_q_w, true_q_x, true_q_y, "
                              "true_q_z)"));
  if (truth.present && truth.q.size() != samples.size())
    throw std::logic_error(input + ": " + std::to_string(truth.q.size()) + " truth rows for " +
                           std::to_string(samples.size()) + " samples");
  std::vector<ImuOwnAngles> own;
  const std::vector<ImuQuaternion> q = runEstimators(samples, estimators, rate_hz, &own);
  const size_t n = estimators.size();
  RunDir dir(out, force);
  writeFile(dir.file("replay.yaml"), resolved_yaml);
  CsvWriter csv(dir.file("estimates.csv"), estimateColumns(estimators));
  EstimateRow row;
  row.q.resize(n);
  row.own.resize(n);
  for (size_t r = 0; r < samples.size(); ++r) {
    row.t = samples[r].t;
    for (size_t k = 0; k < n; ++k) row.q[k] = q[r * n + k], row.own[k] = own[r * n + k];
    writeEstimateRow(csv, row);
  }
  csv.close();
  ReplayResult res;
  if (truth.present) {
    std::vector<std::string> names;
    for (const auto& e : estimators) names.push_back(e.name);
    CsvWriter errors(dir.file("errors.csv"), truthErrorColumns(names, options.align));
    res.scores = scoreAgainstTruth(samples, q, names, truth, options.align, &errors);
    errors.close();
    writeFile(dir.file("metrics.json"), truthMetricsJson(input, rate_hz, samples.size(), truth, options.align, res.scores));
    res.scored = true;
  }
  dir.commit();
  res.dir = dir.finalPath();
  res.rows = samples.size();
  truth.q.clear();
  truth.scored.clear();
  res.truth = truth;
  return res;
}

}  // namespace imubench
