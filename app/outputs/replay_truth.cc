#include "app/outputs/replay_truth.h"


#include <Eigen/Geometry>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>

#include "app/outputs/csv.h"
#include "app/util/lang.h"
#include "app/util/text.h"
#include "sim/attitude.h"

namespace imubench {

std::vector<ReplaySample> readReplaySamples(const std::string& path) { return readReplayCsv(path); }

namespace {

const char* const kTruthQ[4] = {"true_q_w", "true_q_x", "true_q_y", "true_q_z"};

// The truth's columns in a header: the four true_q_* (-1 where absent) and the mask's (-1: none).
struct TruthColumns {
  int q[4];
  int found = 0;  // how many of the four are there
  int mask = -1;
};

TruthColumns findTruthColumns(const std::vector<std::string>& header, const std::string& path, const std::string& mask,
                              ReplayTruth& t) {
  auto find = [&](const std::string& name) {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  };
  TruthColumns c;
  for (int k = 0; k < 4; ++k) c.found += (c.q[k] = find(kTruthQ[k])) >= 0;
  if (mask == "none") {
  } else if (!mask.empty()) {
    c.mask = find(mask);
    if (c.mask < 0)
      throw ReplayError(path + msgText(":1: missing mask column '", ":1: colonne de masque « ") + mask +
                        msgText("' in the header (--mask)", " » absente de l'en-tête (--mask)"));
    t.mask_column = mask;
  } else if ((c.mask = find("movement")) >= 0) {
    t.mask_column = "movement";
  }
  return c;
}

// One data row (fields f, line lineno): its truth quaternion (normalised, or NaNs) and whether it is scored, into t.
void addTruthRow(const std::vector<std::string>& f, const std::string& path, long long lineno, const TruthColumns& c,
                 ReplayTruth& t) {
  auto where = [&](int col, const std::string& name) {
    return path + ":" + std::to_string(lineno) + ":" + std::to_string(col + 1) + " (" + name + ")";
  };
  // A number, NaN (or an empty field: no value), never text or an infinity.
  auto number = [&](int col, const std::string& name) {
    if (static_cast<size_t>(col) >= f.size())
      throw ReplayError(where(col, name) + msgText(": the row has ", ": la ligne n'a que ") + std::to_string(f.size()) +
                        msgText(" fields", " champs"));
    const std::string text = trimSpaces(f[col]);
    if (text.empty()) return std::nan("");
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (*end != '\0' || (errno == ERANGE && std::fabs(v) > 1.0))
      throw ReplayError(where(col, name) +
                        msgText(": expected a number or nan, got '", ": un nombre ou nan est attendu, pas « ") + text +
                        msgText("'", " »"));
    if (std::isinf(v))
      throw ReplayError(where(col, name) + ": " + text +
                        msgText(" is not a finite number", " n'est pas un nombre fini"));
    return v;
  };
  std::array<double, 4> q;
  bool finite = true;
  for (int k = 0; k < 4; ++k) {
    q[k] = number(c.q[k], kTruthQ[k]);
    finite &= std::isfinite(q[k]);
  }
  bool on = true;
  if (c.mask >= 0) {
    const double m = number(c.mask, t.mask_column);
    if (!(m == 0.0 || m == 1.0))
      throw ReplayError(where(c.mask, t.mask_column) +
                        msgText(": a mask is 0 or 1, got '", ": un masque vaut 0 ou 1, pas « ") +
                        trimSpaces(f[c.mask]) + msgText("'", " »"));
    on = m == 1.0;
  }
  if (finite) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (std::fabs(n - 1.0) > 0.01)
      throw ReplayError(where(c.q[0], "true_q_w..true_q_z") +
                        msgText(": the truth quaternion has norm ", ": le quaternion de vérité a pour norme ") +
                        std::to_string(n) + msgText(" (a rotation has 1)", " (celle d'une rotation vaut 1)"));
    for (double& x : q) x /= n;
  } else {
    q = {NAN, NAN, NAN, NAN};
  }
  if (!finite) ++t.nan_rows;
  else if (!on) ++t.masked_rows;
  else ++t.scored_rows;
  t.q.push_back(q);
  t.scored.push_back(finite && on ? 1 : 0);
}

}  // namespace

ReplayTruth parseReplayTruth(LineReader& in, const std::string& mask) try {
  const std::string& path = in.name();
  ReplayTruth t;
  std::vector<std::string> header;
  if (!readCsvHeader(in, header)) return t;
  const TruthColumns c = findTruthColumns(header, path, mask, t);
  if (c.found == 0) {
    if (!mask.empty() && mask != "none")
      throw ReplayError(path + ":1: --mask " + mask +
                        msgText(" given but the file has no true_q_* columns",
                                " est donné mais le fichier n'a pas de colonnes true_q_*"));
    return t;
  }
  for (int k = 0; k < 4; ++k)
    if (c.q[k] < 0)
      throw ReplayError(path + msgText(":1: missing column '", ":1: colonne « ") + kTruthQ[k] +
                        msgText("' in the header (the truth needs all four)",
                                " » absente de l'en-tête (la vérité demande les quatre)"));
  t.present = true;
  std::string line;
  while (in.next(line)) {
    if (trimSpaces(line).empty()) continue;
    addTruthRow(splitCsvLine(line), path, static_cast<long long>(in.lineNumber()), c, t);
  }
  return t;
} catch (const TextFileError& e) {
  throw ReplayError(e.what());
}

ReplayTruth readReplayTruth(const std::string& path, const std::string& mask) {
  try {
    LineReader in(path, msgText("CSV log", "journal CSV"));
    return parseReplayTruth(in, mask);
  } catch (const TextFileError& e) {
    throw ReplayError(e.what());
  }
}

HeadingAlign parseHeadingAlign(const std::string& text) {
  if (text == "none" || text.empty()) return HeadingAlign::kNone;
  if (text == "first") return HeadingAlign::kFirst;
  if (text == "mean") return HeadingAlign::kMean;
  throw ReplayError("--heading-align " + text +
                    msgText(": expected none, first or mean", ": none, first ou mean est attendu"));
}

const char* headingAlignName(HeadingAlign a) {
  switch (a) {
    case HeadingAlign::kFirst: return "first";
    case HeadingAlign::kMean: return "mean";
    default: return "none";
  }
}

std::vector<std::string> truthErrorColumns(const std::vector<std::string>& names, HeadingAlign align) {
  std::vector<std::string> cols = {"t_s"};
  for (const auto& n : names) {
    cols.push_back(n + "_tilt_err_deg");
    if (align != HeadingAlign::kNone) {
      cols.push_back(n + "_heading_err_deg");
      cols.push_back(n + "_total_err_deg");
    }
  }
  return cols;
}

namespace {

// Estimator k's estimate at row r (est is rows x n, row-major); false when it cannot be scored.
bool estimateAt(const std::vector<ImuQuaternion>& est, size_t n, size_t r, size_t k, Eigen::Quaterniond* q) {
  *q = toEigen(est[r * n + k]);
  return scorable(*q);
}

Eigen::Quaterniond truthAt(const ReplayTruth& truth, size_t r) {
  const auto& q = truth.q[r];
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

// The heading of q_est * q_true^-1 (twist about world Z).
double headingOf(const Eigen::Quaterniond& e, const Eigen::Quaterniond& t) {
  const Eigen::Quaterniond d = canonical(e.normalized() * t.conjugate());
  return 2.0 * std::atan2(d.z(), d.w());
}

// Each estimator's heading offset to the truth (its first scored row's, or the circular mean over every scored row),
// into out[k].heading_offset_deg; all zero without an alignment.
std::vector<double> headingOffsets(const std::vector<ImuQuaternion>& est, size_t n, size_t rows, const ReplayTruth& truth,
                                   HeadingAlign align, std::vector<TruthScore>& out) {
  std::vector<double> offset(n, 0.0);
  if (align == HeadingAlign::kNone) return offset;
  for (size_t k = 0; k < n; ++k) {
    double s = 0, c = 0;
    for (size_t r = 0; r < rows; ++r) {
      Eigen::Quaterniond q;
      if (!truth.scored[r] || !estimateAt(est, n, r, k, &q)) continue;
      const double h = headingOf(q, truthAt(truth, r));
      if (align == HeadingAlign::kFirst) {
        s = std::sin(h);
        c = std::cos(h);
        break;
      }
      s += std::sin(h);
      c += std::cos(h);
    }
    offset[k] = (s == 0 && c == 0) ? 0.0 : std::atan2(s, c);
    out[k].heading_offset_deg = offset[k] / kDeg;
  }
  return offset;
}

}  // namespace

std::vector<TruthScore> scoreAgainstTruth(const std::vector<ReplaySample>& samples, const std::vector<ImuQuaternion>& est,
                                          const std::vector<std::string>& names, const ReplayTruth& truth,
                                          HeadingAlign align, CsvWriter* errors) {
  const size_t n = names.size(), rows = samples.size();
  if (truth.q.size() != rows || est.size() != rows * n)
    throw std::logic_error("scoreAgainstTruth: " + std::to_string(truth.q.size()) + " truth rows for " +
                           std::to_string(rows) + " samples");
  std::vector<TruthScore> out(n);
  for (size_t k = 0; k < n; ++k) out[k].name = names[k];
  const std::vector<double> offset = headingOffsets(est, n, rows, truth, align, out);
  std::vector<double> tilt2(n, 0), head2(n, 0), total2(n, 0);
  for (size_t r = 0; r < rows; ++r) {
    if (!truth.scored[r]) continue;
    const Eigen::Quaterniond qt = truthAt(truth, r);
    if (errors) errors->field(samples[r].t, 6);
    for (size_t k = 0; k < n; ++k) {
      Eigen::Quaterniond q;
      TruthScore& s = out[k];
      if (!estimateAt(est, n, r, k, &q)) {
        ++s.nan_count;
        if (errors) {
          errors->empty();
          if (align != HeadingAlign::kNone) errors->empty(), errors->empty();
        }
        continue;
      }
      const double tilt = tiltError(q, qt) / kDeg;
      tilt2[k] += tilt * tilt;
      s.tilt_max_deg = s.samples == 0 ? tilt : std::max(s.tilt_max_deg, tilt);
      ++s.samples;
      if (errors) errors->field(tilt, 4);
      if (align != HeadingAlign::kNone) {
        const Eigen::Quaterniond qa = Eigen::Quaterniond(Eigen::AngleAxisd(-offset[k], Eigen::Vector3d::UnitZ())) * q.normalized();
        const double h = std::remainder(headingOf(qa, qt), 2 * kPi) / kDeg;
        const double tot = totalError(qa, qt) / kDeg;
        head2[k] += h * h;
        total2[k] += tot * tot;
        if (errors) errors->field(h, 4), errors->field(tot, 4);
      }
    }
    if (errors) errors->endRow();
  }
  for (size_t k = 0; k < n; ++k) {
    TruthScore& s = out[k];
    if (s.samples == 0) continue;
    const double m = static_cast<double>(s.samples);
    s.tilt_rms_deg = std::sqrt(tilt2[k] / m);
    s.heading_rms_deg = std::sqrt(head2[k] / m);
    s.total_rms_deg = std::sqrt(total2[k] / m);
  }
  return out;
}

std::string truthMetricsJson(const std::string& input, double rate_hz, size_t rows, const ReplayTruth& truth,
                             HeadingAlign align, const std::vector<TruthScore>& scores) {
  nlohmann::ordered_json j;
  auto r = [](double v) -> nlohmann::ordered_json {
    if (!std::isfinite(v)) return nullptr;
    return std::round(v * 1e6) / 1e6;
  };
  j["input"] = input;
  j["rate_hz"] = rate_hz;
  j["rows"] = rows;
  j["scored_rows"] = truth.scored_rows;
  j["truth_nan_rows"] = truth.nan_rows;
  j["mask_column"] = truth.mask_column.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(truth.mask_column);
  j["masked_rows"] = truth.masked_rows;
  j["heading_align"] = headingAlignName(align);
  j["estimators"] = nlohmann::ordered_json::object();
  for (const auto& s : scores) {
    nlohmann::ordered_json o;
    o["tilt_rms_deg"] = r(s.tilt_rms_deg);
    o["tilt_max_deg"] = r(s.tilt_max_deg);
    if (align != HeadingAlign::kNone) {
      o["heading_rms_deg"] = r(s.heading_rms_deg);
      o["total_rms_deg"] = r(s.total_rms_deg);
      o["heading_offset_deg"] = r(s.heading_offset_deg);
    }
    o["nan_count"] = s.nan_count;
    o["samples"] = s.samples;
    if (s.samples == 0)
      o["not_scored"] = truth.scored_rows == 0 ? "no row with a truth inside the mask" : "no finite estimate";
    j["estimators"][s.name] = o;
  }
  return j.dump(2) + "\n";
}

}  // namespace imubench
