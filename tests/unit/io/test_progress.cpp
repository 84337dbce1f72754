// ProgressBar: plain mode prints few, ordered lines; interactive mode redraws one line with ETA.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/io/progress.hpp"

namespace sphcut::io {
namespace {

int count(const std::string& s, char c) { return static_cast<int>(std::count(s.begin(), s.end(), c)); }

TEST(ProgressBar, PlainModePrintsAtMostTenLines) {
  std::ostringstream out;
  double t = 0.0;
  {
    ProgressBar bar("cut", out, false, [&] { return t; });
    for (int i = 0; i <= 10000; ++i) {
      t = i * 0.01;
      bar.update(i / 10000.0, "step " + std::to_string(i));
    }
  }  // destructor finishes
  const std::string s = out.str();
  EXPECT_EQ(count(s, '\n'), 10);  // 10 %, ..., 90 % and the final line
  EXPECT_EQ(count(s, '\r'), 0);
  EXPECT_NE(s.find("cut:  50.0% (elapsed 50s, ETA 50s)"), std::string::npos) << s;
  EXPECT_NE(s.find("cut: 100.0% done in 1m40s"), std::string::npos) << s;
}

TEST(ProgressBar, InteractiveModeRedrawsInPlaceWithEtaAndNote) {
  std::ostringstream out;
  double t = 100.0;
  ProgressBar bar("run", out, true, [&] { return t; });
  t = 130.0;
  bar.update(0.25, "Fc 312 N/mm");
  const std::string first = out.str();
  EXPECT_EQ(first.front(), '\r');
  EXPECT_NE(first.find("[########----------------------]  25.0%"), std::string::npos) << first;
  EXPECT_NE(first.find("ETA 1m30s  Fc 312 N/mm"), std::string::npos) << first;
  t = 130.05;
  bar.update(0.26);  // within 0.1 s of the last draw: skipped
  EXPECT_EQ(out.str(), first);
  t = 131.0;
  bar.update(0.3);
  const std::string second = out.str().substr(first.size());
  EXPECT_GE(second.size(), first.size());  // pads over the longer previous line
  bar.finish();
  bar.finish();  // idempotent
  EXPECT_EQ(count(out.str(), '\n'), 1);
  EXPECT_NE(out.str().find("done in 31s"), std::string::npos);
  bar.update(0.5);  // ignored after finish
  EXPECT_EQ(count(out.str(), '\r'), 3);
}

TEST(ProgressBar, AbandonedRunEndsAtItsLastFractionWithTheOutcome) {
  std::ostringstream out;
  double t = 0.0;
  {
    ProgressBar bar("job", out, false, [&] { return t; });
    t = 30.0;
    bar.update(0.42);
    bar.abandon("failed");
    bar.finish();  // no second final line, and never 100 %
  }
  const std::string s = out.str();
  EXPECT_NE(s.find("job:  42.0% failed in 30s"), std::string::npos) << s;
  EXPECT_EQ(s.find("100.0%"), std::string::npos) << s;
  EXPECT_EQ(s.find("done"), std::string::npos) << s;
}

TEST(ProgressBar, FormatsDurations) {
  EXPECT_EQ(ProgressBar::format_duration(4.4), "4s");
  EXPECT_EQ(ProgressBar::format_duration(185), "3m05s");
  EXPECT_EQ(ProgressBar::format_duration(7620), "2h07m");
  EXPECT_EQ(ProgressBar::format_duration(-1), "--");
  EXPECT_EQ(ProgressBar::format_duration(NAN), "--");
}

}  // namespace
}  // namespace sphcut::io
