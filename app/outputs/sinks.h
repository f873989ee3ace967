// The run directory's CSV sinks, each owning its columns next to its writer (docs/outputs.md), and the
// course's verification table. runScenario (app/verbs/run.h) hands each one simulate()'s samples.
#pragma once

#include <string>
#include <vector>

#include "app/outputs/csv.h"
#include "app/outputs/metrics.h"
#include "app/outputs/report.h"
#include "app/pipeline/simulate.h"

namespace imubench {

// truth.csv's, imu.csv's and estimates.csv's columns, in order (the output contract).
const std::vector<std::string>& truthColumns();
const std::vector<std::string>& imuColumns();
std::vector<std::string> estimateColumns(const std::vector<EstimatorSpec>& estimators);

// Writes one estimates.csv row (the bench converts each quaternion to the course's Euler convention).
void writeEstimateRow(CsvWriter& csv, const EstimateRow& row);

// truth.csv: every `every`-th physics step.
class TruthCsv {
 public:
  TruthCsv(const std::string& path, int every) : csv_(path, truthColumns()), every_(every) {}
  void add(const TruthSample& t);
  void close() { csv_.close(); }
  size_t rows() const { return csv_.rows(); }

 private:
  CsvWriter csv_;
  int every_;
  long long step_ = 0;
};

// imu.csv: every chip output sample as the firmware read it.
class ImuCsv {
 public:
  explicit ImuCsv(const std::string& path) : csv_(path, imuColumns()) {}
  void add(const ImuRow& r);
  void close() { csv_.close(); }
  size_t rows() const { return csv_.rows(); }

 private:
  CsvWriter csv_;
};

// estimates.csv: every firmware loop pass that updated the estimators.
class EstimatesCsv {
 public:
  EstimatesCsv(const std::string& path, const std::vector<EstimatorSpec>& estimators)
      : csv_(path, estimateColumns(estimators)) {}
  void add(const EstimateRow& r) { writeEstimateRow(csv_, r); }
  void close() { csv_.close(); }
  size_t rows() const { return csv_.rows(); }

 private:
  CsvWriter csv_;
};

// errors.csv and the metrics: each estimate's tilt and heading error against the truth at the same instant.
class ErrorsCsv {
 public:
  ErrorsCsv(const std::string& path, const std::vector<EstimatorSpec>& estimators);
  void add(const EstimateRow& r);
  void close() { csv_.close(); }
  std::vector<EstimatorMetrics> metrics() const { return metrics_.result(); }
  const std::vector<AttitudeError>& lastErrors() const { return row_errors_; }  // the last row's (issue 16: the plots)

 private:
  static std::vector<std::string> columns(const std::vector<EstimatorSpec>& estimators);
  static std::vector<std::string> names(const std::vector<EstimatorSpec>& estimators);
  CsvWriter csv_;
  MetricsAccumulator metrics_;
  std::vector<AttitudeError> row_errors_;
};

}  // namespace imubench
