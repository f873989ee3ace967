// The run's in-memory series (app/outputs/decimate.h) and report.html's Markdown (app/outputs/report_html.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "app/outputs/decimate.h"
#include "app/outputs/report_html.h"
#include "sensors/allan.h"

using namespace imubench;

namespace {

// Every point a column gives, in time order (NaN for a broken column).
std::vector<float> pointsOf(const DecimatedSeries& s) {
  std::vector<float> v;
  for (int c = 0; c < s.columns(); ++c) {
    float a, b;
    if (s.points(c, a, b)) {
      v.push_back(a);
      v.push_back(b);
    }
  }
  return v;
}

}  // namespace

TEST(Decimate, KeepsEveryColumnsExtremesInTheirOrder) {
  // A 1 kHz sine with a one-sample spike: 100 columns of 10 s keep the spike and the sine's exact peaks.
  DecimatedSeries s(10, 100);
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < 10000; ++i) {
    const double t = i * 1e-3;
    double v = std::sin(2 * M_PI * 0.5 * t);
    if (i == 4321) v = 7.5;  // one sample in column 43
    s.add(t, v);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_EQ(s.columns(), 100);
  const std::vector<float> p = pointsOf(s);
  ASSERT_EQ(p.size(), 200u);
  EXPECT_FLOAT_EQ(*std::max_element(p.begin(), p.end()), 7.5f);
  EXPECT_NEAR(*std::min_element(p.begin(), p.end()), -1.0, 1e-6);
  double a, b;
  ASSERT_TRUE(s.range(a, b));
  EXPECT_EQ(a, lo);
  EXPECT_EQ(b, hi);
  // A falling column gives its maximum first.
  float first, second;
  ASSERT_TRUE(s.points(12, first, second));  // 1.2-1.3 s: sin(pi t) falls from -0.588 to -0.809
  EXPECT_GT(first, second);
  EXPECT_NEAR(first, std::sin(M_PI * 1.2), 1e-3);
  EXPECT_NEAR(s.columnTime(12, 0), 1.225, 1e-12);
}

TEST(Decimate, MemoryIsFixedWhateverTheLength) {
  // An hour at 1 kHz into 1000 columns: still 2000 points, every column filled.
  DecimatedSeries s(3600, 1000);
  for (long i = 0; i < 3600000; ++i) s.add(i * 1e-3, static_cast<double>(i % 1000));
  const std::vector<float> p = pointsOf(s);
  EXPECT_EQ(p.size(), 2000u);
  EXPECT_FLOAT_EQ(p[0], 0.f);
  EXPECT_FLOAT_EQ(p[1], 999.f);
}

TEST(Decimate, AWrapBreaksTheCurveAndYawUnwraps) {
  AngleSeries pitch(4, 4, false), yaw(4, 4, true);
  // Through +180 once per second: 170, 179, -179 (a wrap: +2 deg), -170.
  const double v[4] = {170, 179, -179, -170};
  for (int k = 0; k < 4; ++k) {
    pitch.add(k + 0.5, v[k]);
    yaw.add(k + 0.5, v[k]);
  }
  float a, b;
  ASSERT_TRUE(pitch.series().points(2, a, b));
  EXPECT_TRUE(std::isnan(a));  // broken where it wraps
  ASSERT_TRUE(yaw.series().points(2, a, b));
  EXPECT_FLOAT_EQ(a, 181.f);  // continuous
  ASSERT_TRUE(yaw.series().points(3, a, b));
  EXPECT_FLOAT_EQ(a, 190.f);
}

TEST(Allan, BoundedAccumulatorIsTheOverlappingEstimator) {
  // White noise of sigma at fs: ADEV(tau) = sigma / sqrt(fs tau). For m <= 16 the accumulator is exactly IEEE 952's
  // overlapping estimator; above, its terms thinned to 16 per cluster length stay within a few percent of it.
  const double fs = 100, sigma = 0.5;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0, sigma);
  const long N = 200000;
  std::vector<double> x[2];
  AllanAccumulator acc(2, N);
  for (long i = 0; i < N; ++i) {
    const double v[2] = {n(rng), 3 + n(rng)};  // a bias changes nothing
    x[0].push_back(v[0]);
    x[1].push_back(v[1]);
    acc.add(v);
  }
  const auto pts = acc.result(fs);
  ASSERT_GT(pts.size(), 30u);
  for (const auto& p : pts) {
    const double tau = p.m / fs;
    for (int c = 0; c < 2; ++c) {
      const double full = allanDeviation(x[c], fs, tau);
      const double tol = p.m <= 16 ? 1e-9 : 0.05;
      EXPECT_NEAR(p.adev[static_cast<size_t>(c)], full, tol * full) << "m " << p.m;
      const double white = sigma / std::sqrt(fs * tau);
      if (p.m <= 2000) {  // enough clusters for a few percent of statistical spread
        EXPECT_NEAR(p.adev[static_cast<size_t>(c)], white, 0.1 * white) << "m " << p.m;
      }
    }
    EXPECT_LE(p.m, N / 9);
  }
}

TEST(ReportHtml, MarkdownTablesHeadingsAndCode) {
  std::string h = markdownToHtml(
      "# T\n\nSome `code` and **bold** [link](a.html).\n\n## Table\n\n| a | b |\n|---|---|\n| 1 | <2> |\n\n"
      "![angles](angles.png)\n\n```\nx < y\n```\n- one\n- two\n\n\\*undefined\\* and <b>raw</b>\n\n<div>block</div>\n");
  h.erase(std::remove(h.begin(), h.end(), '\n'), h.end());  // the library's line breaks between tags
  EXPECT_NE(h.find("<h1>T</h1>"), std::string::npos) << h;
  EXPECT_NE(h.find("<code>code</code>"), std::string::npos);
  EXPECT_NE(h.find("<strong>bold</strong>"), std::string::npos);
  EXPECT_NE(h.find("<a href=\"a.html\">link</a>"), std::string::npos);
  EXPECT_NE(h.find("<tr><th>a</th><th>b</th></tr>"), std::string::npos) << h;
  EXPECT_NE(h.find("<tr><td>1</td><td>&lt;2&gt;</td></tr>"), std::string::npos);
  EXPECT_EQ(h.find("angles.png"), std::string::npos);  // the page draws its own plots
  EXPECT_EQ(h.find("<p></p>"), std::string::npos);     // nor an empty paragraph where the image was
  EXPECT_NE(h.find("<pre><code>x &lt; y</code></pre>"), std::string::npos);
  EXPECT_NE(h.find("<li>two</li>"), std::string::npos);
  // A Markdown escape is read back (no literal backslash on the page); raw HTML is shown as text, never passed on.
  EXPECT_NE(h.find("<p>*undefined* and &lt;b&gt;raw&lt;/b&gt;</p>"), std::string::npos) << h;
  EXPECT_NE(h.find("&lt;div&gt;block&lt;/div&gt;"), std::string::npos) << h;
  EXPECT_EQ(h.find("<b>"), std::string::npos);
  EXPECT_EQ(h.find("<div>"), std::string::npos);
}

// A table cell made by markdownCell from any text comes back as that text in one cell.
TEST(MarkdownHtml, TableCellsKeepPipesAndBackslashes) {
  std::string h = markdownToHtml("| a | b |\n|---|---|\n| " + markdownCell("x|y\\z\nw") + " | 2 |\n");
  h.erase(std::remove(h.begin(), h.end(), '\n'), h.end());
  EXPECT_NE(h.find("<tr><td>x|y\\z w</td><td>2</td></tr>"), std::string::npos) << h;
}

// A link the report's Markdown makes is followed only to a relative path or to http, https, mailto: a scenario
// description "[x](javascript:...)" (any case, whitespace or control characters inside the scheme) is its text.
TEST(MarkdownHtml, LinksOnlyToSafeSchemes) {
  for (const char* bad : {"[x](javascript:document.title='PWNED')", "[x](JaVaScRiPt:alert(1))", "[x]( javascript:alert(1))",
                          "[x](java\tscript:alert(1))", "[x](data:text/html,<script>alert(1)</script>)",
                          "[x](vbscript:msgbox)", "[x](file:///etc/passwd)"}) {
    const std::string h = markdownToHtml(std::string("See ") + bad + "\n");
    EXPECT_EQ(h.find("<a "), std::string::npos) << bad << " -> " << h;
    EXPECT_NE(h.find("See "), std::string::npos) << h;  // the text stays (as the link's text, or as written)
    EXPECT_NE(h.find("x"), std::string::npos) << h;
  }
  for (const char* good : {"[x](video.mp4)", "[x](runs/a/report.html#top)", "[x](https://example.org/a:b)",
                           "[x](http://example.org)", "[x](mailto:teacher@example.org)", "[x](a/b:c.html)"}) {
    const std::string h = markdownToHtml(std::string(good) + "\n");
    EXPECT_NE(h.find("<a href="), std::string::npos) << good << " -> " << h;
  }
}
