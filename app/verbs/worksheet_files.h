// The files of one student's worksheet and of its key (imubench worksheet, worksheet.h): what the student receives
// holds the tables' context and blank answer cells only; the key holds the same cells with the run's values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/config/scenario.h"
#include "app/outputs/course_tables.h"
#include "app/pipeline/simulate.h"
#include "app/verbs/worksheet.h"

namespace imubench {

struct StudentSheet {
  std::string name;
  uint64_t seed;
  const Scenario& s;
  const std::vector<CourseTableData>& tables;
  const std::vector<AnswerCell>& cells;
  const SimStats& stats;
};

// A CSV field (RFC 4180: quoted when it holds a comma, a quote or a line break).
std::string csvCell(const std::string& text);
// A key value as key.csv writes it: the table's decimals, a point.
std::string keyNumber(double v, int decimals);

// key.csv and key.xlsx into the student's run directory (key/NAME/).
void writeKeyFiles(const std::string& run_dir, const StudentSheet& sh);
// worksheet.csv, worksheet.xlsx, worksheet.html, measurements.csv (from the run's imu.csv) and measurements.png into
// students/NAME/ (`video`: its video.mp4 is there).
void writeStudentFiles(const std::string& dir, const std::string& run_dir, const StudentSheet& sh, bool video);

}  // namespace imubench
