// Reading what a student's sketch prints: parseSerialLine on the course's prints, the Arduino IDE 2 Serial Plotter's
// forms and edge cases; SerialTable's columns, cap and CSV; LcdLog's change-only rows.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "app/pipeline/serial_table.h"

using namespace imubench;

namespace {

using Expected = std::vector<std::pair<std::string, double>>;

// Exact labels and values (NaN matches NaN).
void expectValues(const std::string& line, const Expected& want) {
  SCOPED_TRACE("line: \"" + line + "\"");
  const std::vector<SerialValue> got = parseSerialLine(line);
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i].label, want[i].first) << "value " << i;
    if (std::isnan(want[i].second)) {
      EXPECT_TRUE(std::isnan(got[i].value)) << "value " << i << ": " << got[i].value;
    } else {
      EXPECT_EQ(got[i].value, want[i].second) << "value " << i;
    }
  }
}

void expectEmpty(const std::string& line) { expectValues(line, {}); }

std::string csv(const SerialTable& t) {
  std::ostringstream os;
  t.writeCsv(os);
  return os.str();
}

std::string csv(const LcdLog& l) {
  std::ostringstream os;
  l.writeCsv(os);
  return os.str();
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

}  // namespace

// ---- The required examples ----

TEST(ParseSerialLine, CourseFormWithBarsAndDegrees) {
  expectValues(" | ROULIS Acc = 45.0° | TANGAGE Acc = -3.2°", {{"ROULIS Acc", 45.0}, {"TANGAGE Acc", -3.2}});
}

TEST(ParseSerialLine, CourseFormWithSpacedDashesAndSpacedUnits) {
  expectValues(" - X_raw = 161 - X_réel = 10.78 °/s - X_calc = 11.27 °/s",
               {{"X_raw", 161}, {"X_réel", 10.78}, {"X_calc", 11.27}});
}

TEST(ParseSerialLine, PlotterLabelled) {
  expectValues("roulis:1.25,tangage:-0.50,lacet:179.80", {{"roulis", 1.25}, {"tangage", -0.5}, {"lacet", 179.8}});
}

TEST(ParseSerialLine, ColonSpaceIsCourseForm) {
  expectValues("Roll: 12.34 Pitch: 5.67", {{"Roll", 12.34}, {"Pitch", 5.67}});
}

TEST(ParseSerialLine, PlotterUnlabelled) { expectValues("12.5 7.25", {{"value 1", 12.5}, {"value 2", 7.25}}); }

TEST(ParseSerialLine, CourseProgramWithoutSpaces) {
  expectValues("X_raw=161-X_réel=0.01g", {{"X_raw", 161}, {"X_réel", 0.01}});
}

TEST(ParseSerialLine, HeadingsAndMessagesCarryNoValue) {
  expectEmpty(" -- Accéléromètre : --");
  expectEmpty("Centrale prête à fonctionner ! ");
}

TEST(ParseSerialLine, NegativeValuesAfterSpacedDashes) {
  expectValues("X_raw = -32768 - X_réel = -16.00 g - X_calc = -15.99 g",
               {{"X_raw", -32768}, {"X_réel", -16.0}, {"X_calc", -15.99}});
}

TEST(ParseSerialLine, SemicolonSeparated) { expectValues("a=1;b=2", {{"a", 1}, {"b", 2}}); }

TEST(ParseSerialLine, WordThenTabThenNumberIsNothing) { expectEmpty("t\t1.5"); }

TEST(ParseSerialLine, TrailingWordIgnored) { expectValues("temp: 25.5 C", {{"temp", 25.5}}); }

TEST(ParseSerialLine, SpacedLabelsAfterGluedUnits) {
  expectValues("Angle X: -12.5°  Angle Y: 3.0°", {{"Angle X", -12.5}, {"Angle Y", 3.0}});
}

// ---- Edge cases ----

TEST(ParseSerialLine, EmptyAndSeparatorsOnly) {
  expectEmpty("");
  expectEmpty("\r");
  expectEmpty(" ,\t, ");
  expectEmpty(" | ; , - -- \t");
  expectEmpty("::::");
  expectEmpty("= = =");
}

TEST(ParseSerialLine, EmptyLabelSkipsItsValue) {
  expectEmpty("=5");
  expectEmpty(" | = 5");
  expectValues("=5 Y=3", {{"Y", 3}});
}

TEST(ParseSerialLine, LabelWithoutNumberIsSkipped) {
  expectEmpty("x = ");
  expectEmpty("x =");
  expectEmpty("x = abc");
  expectValues("Mesure : X = 5", {{"X", 5}});
  expectValues("x = | y = 2", {{"y", 2}});
  expectValues("X = info Y = 1", {{"info Y", 1}});  // `inf` is a number only as a whole word
}

TEST(ParseSerialLine, NumberForms) {
  expectValues("X = 1e3", {{"X", 1000}});
  expectValues("X = 2.5E-4", {{"X", 2.5e-4}});
  expectValues("X = .5", {{"X", 0.5}});
  expectValues("X = -.5", {{"X", -0.5}});
  expectValues("X = +2", {{"X", 2}});
  expectValues("X = 1.", {{"X", 1}});
  expectValues("X = 5e", {{"X", 5}});    // `e` without digits is the unit
  expectValues("X = 5e+m", {{"X", 5}});  // so is `e+m`
  expectValues("X = 1.2.3", {{"X", 1.2}});
  expectEmpty("X = .");
  expectEmpty("X = -");
  expectEmpty("X = +.e1");
  expectValues("1e3 .5 -.5 +2", {{"value 1", 1000}, {"value 2", 0.5}, {"value 3", -0.5}, {"value 4", 2}});
}

TEST(ParseSerialLine, HugeAndTinyNumbers) {
  expectValues("X = 123456789012345678901234567890", {{"X", 1.2345678901234568e29}});
  expectValues("X = 1e308", {{"X", 1e308}});
  expectValues("X = 1e400", {{"X", kInf}});
  expectValues("X = -1e400", {{"X", -kInf}});
  expectValues("X = 1e-400", {{"X", 0}});
  expectValues("X = 1e-310", {{"X", 1e-310}});  // subnormal: kept
  expectValues("X = 0.000001e-999999999999999", {{"X", 0}});
  expectValues("X = " + std::string(400, '9'), {{"X", kInf}});
  expectValues("X = 0." + std::string(400, '0') + "1", {{"X", 0}});
  expectValues("X = 4294967295", {{"X", 4294967295.0}});
  EXPECT_TRUE(std::signbit(parseSerialLine("X = -1e-400").at(0).value));
}

TEST(ParseSerialLine, ArduinoSpecialWords) {
  expectValues("X = nan", {{"X", kNaN}});
  expectValues("X = inf", {{"X", kInf}});
  expectValues("X = -inf", {{"X", -kInf}});
  expectValues("X = ovf", {{"X", kNaN}});
  expectValues("X = nan° | Y = ovf g", {{"X", kNaN}, {"Y", kNaN}});
  expectValues("a:nan,b:inf,c:-inf", {{"a", kNaN}, {"b", kInf}, {"c", -kInf}});
  expectValues("nan inf", {{"value 1", kNaN}, {"value 2", kInf}});
  expectEmpty("X = nano");
  expectEmpty("X = inf_");
}

TEST(ParseSerialLine, LabelsWithDigitsAndInnerDashes) {
  expectValues("X1 = 2", {{"X1", 2}});
  expectValues("a-b = 3 ; c2d = 4", {{"a-b", 3}, {"c2d", 4}});
  expectValues("1: 5", {{"1", 5}});
}

TEST(ParseSerialLine, TrailingCarriageReturnDropped) {
  expectValues("a:1,b:2\r", {{"a", 1}, {"b", 2}});
  expectValues("X = 5\r", {{"X", 5}});
  expectValues("1 2\r", {{"value 1", 1}, {"value 2", 2}});
}

TEST(ParseSerialLine, LabelBytesKeptExactly) {
  expectValues("Température°:21.5", {{"Température°", 21.5}});
  expectValues("ÉCART angle = 0.25", {{"ÉCART angle", 0.25}});
  std::string bin = "a\x01\xff";
  expectValues(bin + " = 1", {{bin, 1}});
  expectValues(std::string("x\0y = 2", 7), {{std::string("x\0y", 3), 2}});
}

TEST(ParseSerialLine, PlotterNeedsEveryTokenLabelled) {
  // One token is not label:value, so the line is read in the course form.
  expectValues("a:1 b:2 c", {{"a", 1}, {"b", 2}});
  expectValues("Roll:12.3 Pitch:5.6°", {{"Roll", 12.3}, {"Pitch", 5.6}});
  // Plotter labels keep every byte of the token before its first ':'.
  expectValues("|x:1 =y:2", {{"|x", 1}, {"=y", 2}});
  // A second ':' makes the value side no number: course form.
  expectValues("a:b:1", {{"b", 1}});
  expectValues("t=12:30:05", {{"t", 12}});
}

TEST(ParseSerialLine, OperatorRunsAndSeparators) {
  expectValues("X == 5", {{"X", 5}});
  expectValues("X := 5", {{"X", 5}});
  expectValues("X:\t5", {{"X", 5}});
  expectValues("X = 10,78", {{"X", 10}});  // a decimal comma is a separator
  expectValues("Centrale prête | X = 5", {{"X", 5}});
  expectValues("X = 5 -Y = 3", {{"X", 5}, {"Y", 3}});
  expectValues("X -- = 5", {{"X", 5}});
  expectValues("X=5|Y=6;Z=7,W=8\tV=9", {{"X", 5}, {"Y", 6}, {"Z", 7}, {"W", 8}, {"V", 9}});
  expectValues("X = 5-3", {{"X", 5}});  // `-3` glued to the value is its unit
}

TEST(ParseSerialLine, SpacedUnitWords) {
  expectValues("X = 10.78 °/s Y = 3", {{"X", 10.78}, {"Y", 3}});
  expectValues("H = 40 % T = 21 °C", {{"H", 40}, {"T", 21}});
  expectValues("dt = 250 µs n = 3", {{"dt", 250}, {"n", 3}});
  // The documented limit: a spaced unit word of letters joins the next label unless a separator follows it.
  expectValues("Roll = 12 deg Pitch = 5", {{"Roll", 12}, {"deg Pitch", 5}});
  expectValues("Roll = 12 deg | Pitch = 5", {{"Roll", 12}, {"Pitch", 5}});
  expectValues("Roll = 12deg Pitch = 5", {{"Roll", 12}, {"Pitch", 5}});
}

TEST(ParseSerialLine, DuplicateLabelsAllReturned) { expectValues("a=1;a=2", {{"a", 1}, {"a", 2}}); }

TEST(ParseSerialLine, LongLinesInLinearTime) {
  std::string many;
  while (many.size() < 5000) many += "a=1;";
  EXPECT_EQ(parseSerialLine(many).size(), many.size() / 4);
  std::string plot;
  for (int i = 0; plot.size() < 5000; ++i) plot += "v" + std::to_string(i) + ":" + std::to_string(i) + ",";
  const auto pv = parseSerialLine(plot);
  ASSERT_FALSE(pv.empty());
  EXPECT_EQ(pv.back().label, "v" + std::to_string(pv.size() - 1));

  // Shapes that a quadratic scan would take seconds on at 400 kB.
  const size_t big = 400000;
  const std::vector<std::string> shapes = {
      std::string(big, 'x'),
      std::string(big, '-'),
      std::string(big, ':'),
      std::string(big, ' '),
      std::string(big, '1'),
      std::string(big, 'x') + "=1",
      "x=" + std::string(big, ' ') + "1",
      [&] {
        std::string s;
        while (s.size() < big) s += " - x";
        return s + "=1";
      }(),
      [&] {
        std::string s;
        while (s.size() < big) s += "a:";
        return s;
      }(),
      [&] {
        std::string s;
        while (s.size() < big) s += "1 ";
        return s + "x";
      }(),
  };
  const auto t0 = std::chrono::steady_clock::now();
  for (const std::string& s : shapes) parseSerialLine(s);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(sec, 2.0);
  EXPECT_EQ(parseSerialLine(shapes[5]).size(), 1u);
  EXPECT_EQ(parseSerialLine(shapes[7]).at(0).label, "x");
}

TEST(ParseSerialLine, RandomBytesNeverBreakIt) {
  std::mt19937 rng(7);
  const std::string alphabet = "=:-+.,;| \t\r\neE0123456789abnfiovX_\xc2\xb0";
  for (int i = 0; i < 20000; ++i) {
    std::string s(rng() % 40, ' ');
    for (char& c : s) c = (rng() % 8 == 0) ? static_cast<char>(rng()) : alphabet[rng() % alphabet.size()];
    for (const SerialValue& v : parseSerialLine(s)) EXPECT_FALSE(v.label.empty()) << s;
  }
}

// ---- CSV text cells ----

TEST(CsvTextField, QuotingAndNeutralising) {
  EXPECT_EQ(csvTextField("Roll"), "Roll");
  EXPECT_EQ(csvTextField(""), "");
  EXPECT_EQ(csvTextField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvTextField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvTextField("a\rb"), "\"a\rb\"");
  EXPECT_EQ(csvTextField("a\nb"), "\"a\nb\"");
  EXPECT_EQ(csvTextField("=1+2"), "\"'=1+2\"");
  EXPECT_EQ(csvTextField("+x"), "\"'+x\"");
  EXPECT_EQ(csvTextField("-12.5 deg"), "\"'-12.5 deg\"");
  EXPECT_EQ(csvTextField("@SUM(A1)"), "\"'@SUM(A1)\"");
  EXPECT_EQ(csvTextField("\tx"), "\"'\tx\"");
  EXPECT_EQ(csvTextField("\rx"), "\"'\rx\"");
  EXPECT_EQ(csvTextField("=\"a\",b"), "\"'=\"\"a\"\",b\"");
  EXPECT_EQ(csvTextField("a=b"), "a=b");
  EXPECT_EQ(csvTextField(" -x"), " -x");
}

// ---- SerialTable ----

TEST(SerialTable, ColumnsInOrderOfFirstAppearance) {
  SerialTable t;
  t.addLine(0.1, "b=1");
  t.addLine(0.2, "Centrale prête à fonctionner ! ");
  t.addLine(0.3, "a=2;b=3");
  t.addLine(0.4, "c=4");
  t.addLine(0.5, "");
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"t_s", "b", "a", "c"}));
  EXPECT_EQ(t.lineCount(), 5u);
  EXPECT_EQ(t.valueLines(), 3u);
  ASSERT_EQ(t.rows().size(), 3u);
  EXPECT_EQ(t.rows()[0].cells.size(), 1u);
  EXPECT_EQ(csv(t),
            "t_s,b,a,c\n"
            "0.100000,1,,\n"
            "0.300000,3,2,\n"
            "0.400000,,,4\n");
  EXPECT_EQ(t.value(1, "a"), 2.0);
  EXPECT_EQ(t.value(0, "a"), std::nullopt);
  EXPECT_EQ(t.value(0, "c"), std::nullopt);
  EXPECT_EQ(t.value(9, "b"), std::nullopt);
  EXPECT_EQ(t.value(0, "zz"), std::nullopt);
  EXPECT_EQ(t.series("b"), (std::vector<std::pair<double, double>>{{0.1, 1}, {0.3, 3}}));
  EXPECT_TRUE(t.series("zz").empty());
}

TEST(SerialTable, EmptyTable) {
  SerialTable t;
  EXPECT_EQ(csv(t), "t_s\n");
  t.addLine(1, "nothing here");
  EXPECT_EQ(csv(t), "t_s\n");
  EXPECT_EQ(t.lineCount(), 1u);
  EXPECT_EQ(t.valueLines(), 0u);
}

TEST(SerialTable, CourseLinesToCsv) {
  SerialTable t;
  t.addLine(0.0123456789, " - X_raw = 161 - X_réel = 10.78 °/s - X_calc = 11.27 °/s");
  t.addLine(1.5, "X_raw = -32768 - X_réel = -16.00 g - X_calc = -15.99 g");
  t.addLine(2, " | ROULIS Acc = 45.0° | TANGAGE Acc = -3.2°");
  EXPECT_EQ(csv(t),
            "t_s,X_raw,X_réel,X_calc,ROULIS Acc,TANGAGE Acc\n"
            "0.012346,161,10.78,11.27,,\n"
            "1.500000,-32768,-16,-15.99,,\n"
            "2.000000,,,,45,-3.2\n");
}

TEST(SerialTable, FirstOfADuplicateLabelWins) {
  SerialTable t;
  t.addLine(1, "a=1;a=2;b=3");
  EXPECT_EQ(t.value(0, "a"), 1.0);
  EXPECT_EQ(csv(t), "t_s,a,b\n1.000000,1,3\n");
  EXPECT_EQ(t.droppedLabels(), 0u);
}

TEST(SerialTable, NumberFormats) {
  SerialTable t;
  t.addLine(0, "v = 0.1");
  t.addLine(-0.0000001, "v = -0.00");
  t.addLine(3, "v = nan");
  t.addLine(4, "v = inf");
  t.addLine(5, "v = -1e400");
  t.addLine(6, "v = 1e21");
  t.addLine(7, "v = 0.333333333333333333");
  t.addLine(8, "v = 1e-7");
  t.addLine(9, "v = 123456789.123");
  t.addLine(12345678.9, "v = 4294967040");
  EXPECT_EQ(csv(t),
            "t_s,v\n"
            "0.000000,0.1\n"
            "0.000000,0\n"
            "3.000000,nan\n"
            "4.000000,inf\n"
            "5.000000,-inf\n"
            "6.000000,1e+21\n"
            "7.000000,0.3333333333333333\n"
            "8.000000,1e-07\n"
            "9.000000,123456789.123\n"
            "12345678.900000,4294967040\n");
  const auto s = t.series("v");
  ASSERT_EQ(s.size(), 10u);
  EXPECT_TRUE(std::isnan(s[2].second));
}

TEST(SerialTable, HeaderQuotingAndNeutralising) {
  SerialTable t;
  t.addLine(1, "a\"b = 1 | +SUM = 2 | \rX = 3 | c\nd = 4");
  t.addLine(2, "=a:5 -x:6 @y:7 plain:8");
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"t_s", "a\"b", "+SUM", "\rX", "c\nd", "=a", "-x", "@y", "plain"}));
  EXPECT_EQ(csv(t),
            "t_s,\"a\"\"b\",\"'+SUM\",\"'\rX\",\"c\nd\",\"'=a\",\"'-x\",\"'@y\",plain\n"
            "1.000000,1,2,3,4,,,,\n"
            "2.000000,,,,,5,6,7,8\n");
}

TEST(SerialTable, ColumnCap) {
  SerialTable t;
  std::string line;
  for (int i = 0; i < 70; ++i) line += "L" + std::to_string(i) + "=" + std::to_string(i) + ";";
  t.addLine(1, line);
  EXPECT_EQ(t.columns().size(), SerialTable::kMaxLabels + 1);
  EXPECT_EQ(t.columns().back(), "L63");
  EXPECT_EQ(t.droppedLabels(), 6u);
  t.addLine(2, "L65=1;L0=5");  // L65 has no column; L0 has
  EXPECT_EQ(t.droppedLabels(), 7u);
  EXPECT_EQ(t.value(1, "L0"), 5.0);
  EXPECT_EQ(t.value(1, "L65"), std::nullopt);
  t.addLine(3, "new=1");  // every value dropped: still a row, t_s only
  EXPECT_EQ(t.droppedLabels(), 8u);
  EXPECT_EQ(t.valueLines(), 3u);
  const std::string out = csv(t);
  const size_t last = out.rfind('\n', out.size() - 2);
  EXPECT_EQ(out.substr(last + 1), "3.000000" + std::string(64, ',') + "\n");
  // A flood of distinct labels keeps the columns bounded.
  for (int i = 0; i < 10000; ++i) t.addLine(4, "flood" + std::to_string(i) + "=1");
  EXPECT_EQ(t.columns().size(), SerialTable::kMaxLabels + 1);
  EXPECT_EQ(t.droppedLabels(), 10008u);
}

TEST(SerialTable, SketchLabelTsIsItsOwnColumn) {
  SerialTable t;
  t.addLine(0.5, "t_s = 12");
  EXPECT_EQ(csv(t), "t_s,t_s\n0.500000,12\n");
  EXPECT_EQ(t.value(0, "t_s"), 12.0);
}

TEST(SerialTable, PlotterLinesMix) {
  SerialTable t;
  t.addLine(0.25, "12.5 7.25");
  t.addLine(0.5, "roulis:1.25,tangage:-0.50,lacet:179.80");
  t.addLine(0.75, "1 2 3");
  EXPECT_EQ(csv(t),
            "t_s,value 1,value 2,roulis,tangage,lacet,value 3\n"
            "0.250000,12.5,7.25,,,,\n"
            "0.500000,,,1.25,-0.5,179.8,\n"
            "0.750000,1,2,,,,3\n");
}

// ---- LcdLog ----

TEST(LcdLog, RowsOnlyOnChange) {
  LcdLog l;
  l.update(0.0, "Roll:  12.3", "Pitch: -4.0", 255, 255, 255);
  l.update(0.1, "Roll:  12.3", "Pitch: -4.0", 255, 255, 255);  // same: no row
  l.update(0.2, "Roll:  12.4", "Pitch: -4.0", 255, 255, 255);  // text
  l.update(0.3, "Roll:  12.4", "Pitch: -4.0", 255, 0, 0);      // colour
  l.update(0.4, "Roll:  12.4", "Pitch: -4.0", 255, 0, 0);
  l.update(0.5, "Roll:  12.4", "Pitch: -4.1", 255, 0, 0);  // second line
  l.update(0.6, "Roll:  12.4", "Pitch: -4.1", 255, 0, 1);  // blue only
  ASSERT_EQ(l.rows().size(), 5u);
  EXPECT_EQ(csv(l),
            "t_s,line0,line1,r,g,b\n"
            "0.000000,Roll:  12.3,Pitch: -4.0,255,255,255\n"
            "0.200000,Roll:  12.4,Pitch: -4.0,255,255,255\n"
            "0.300000,Roll:  12.4,Pitch: -4.0,255,0,0\n"
            "0.500000,Roll:  12.4,Pitch: -4.1,255,0,0\n"
            "0.600000,Roll:  12.4,Pitch: -4.1,255,0,1\n");
}

TEST(LcdLog, TextQuotedAndNeutralised) {
  LcdLog l;
  EXPECT_EQ(csv(l), "t_s,line0,line1,r,g,b\n");
  l.update(1, "R,P=1,2", "say \"ok\"", 0, 128, 0);
  l.update(2, "-12.5 deg", "=HYPERLINK()", 0, 128, 0);
  l.update(3, "", "", 0, 0, 0);
  EXPECT_EQ(csv(l),
            "t_s,line0,line1,r,g,b\n"
            "1.000000,\"R,P=1,2\",\"say \"\"ok\"\"\",0,128,0\n"
            "2.000000,\"'-12.5 deg\",\"'=HYPERLINK()\",0,128,0\n"
            "3.000000,,,0,0,0\n");
}
