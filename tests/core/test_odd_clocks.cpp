// SPDX-License-Identifier: GPL-3.0-or-later
// A dataset's odd clocks and files: a clock that jumps by a year, a logger paused for hours, time
// running back, many gaps, a file cut off mid-line. Each is analysed with a warning naming the
// file (and the line where the reader sees it), or refused with an error that does; memory stays
// bounded by the file's size whatever its timestamps say.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cstdio>
#include <string>
#include <string_view>

#include "headway/io/read_recording.hpp"
#include "headway/io/text_scan.hpp"
#include "headway/pipeline/analysis.hpp"
#include "sanitized_build.hpp"
#include "test_support.hpp"

using namespace headway;
using headway::test::read_file;

namespace {

const std::string kWalk = std::string(HEADWAY_SOURCE_DIR) + "/sample_data/rectangle-3rd-floor/walk.txt";

// ASan's quarantine keeps freed memory for a while: its builds get a looser bound, which still
// catches a grid over the year (gigabytes).
constexpr long kSlackMb = headway::test::kSanitizedBuild ? 1500 : 0;

long max_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

// The IPIN log with `shift_s` added to both timestamps of every record from the first one at or
// after `from_s` (comments kept as they are).
std::string shifted_after(const std::string& log, double from_s, double shift_s) {
  std::string out;
  out.reserve(log.size() + log.size() / 8);
  LineCursor lines(log);
  std::string_view line;
  char buf[64];
  while (lines.next(line)) {
    const std::size_t a = line.find(';'), b = a == std::string_view::npos ? a : line.find(';', a + 1),
                      c = b == std::string_view::npos ? b : line.find(';', b + 1);
    if (line.starts_with("%") || c == std::string_view::npos) {
      out.append(line).push_back('\n');
      continue;
    }
    const double app_s = std::stod(std::string(line.substr(a + 1, b - a - 1)));
    const double sensor_s = std::stod(std::string(line.substr(b + 1, c - b - 1)));
    if (app_s < from_s) {
      out.append(line).push_back('\n');
      continue;
    }
    std::snprintf(buf, sizeof buf, "%.4f;%.4f", app_s + shift_s, sensor_s + shift_s);
    out.append(line.substr(0, a + 1)).append(buf).append(line.substr(c)).push_back('\n');
  }
  return out;
}

bool has_warning(const std::vector<Diagnostic>& warnings, std::string_view text) {
  for (const Diagnostic& d : warnings) {
    if (d.message.find(text) != std::string::npos) return true;
  }
  return false;
}

std::string all_warnings(const Analysis& a) {
  std::string s;
  for (const Diagnostic& d : a.recording().warnings) s += d.to_string() + '\n';
  for (const Diagnostic& d : a.pdr().warnings) s += d.to_string() + '\n';
  return s;
}

}  // namespace

TEST(OddClocks, AClockJumpOfAYearKeepsTheLongerPartInBoundedMemory) {
  const std::string log = read_file(kWalk);
  const Recording whole = read_ipin_log(log, "whole.txt");
  const double end_s = whole.accel.back().t_s;
  const long before_mb = max_rss_mb();
  const Recording jumped = read_ipin_log(shifted_after(log, 0.7 * end_s, 365.0 * 86400.0), "jumped.txt");
  const Analysis a = analyse(jumped, {});
  EXPECT_LT(max_rss_mb() - before_mb, 200 + kSlackMb) << "the grid spans the year";
  EXPECT_TRUE(has_warning(a.pdr().warnings, "the analysis keeps the longest")) << all_warnings(a);
  EXPECT_TRUE(has_warning(jumped.warnings, "clock jumps forward")) << all_warnings(a);
  // The reader names the line where the clock jumped.
  bool line_named = false;
  for (const Diagnostic& d : jumped.warnings) line_named = line_named || (d.line > 0 && d.file == "jumped.txt");
  EXPECT_TRUE(line_named);
  // The part kept is the first 70 %: about 70 % of the whole walk's steps.
  const Analysis full = analyse(whole, {});
  const double ratio = static_cast<double>(a.pdr().steps.size()) / static_cast<double>(full.pdr().steps.size());
  EXPECT_NEAR(ratio, 0.7, 0.08);
}

TEST(OddClocks, ALoggerPausedForHoursIsSplitThere) {
  const std::string log = read_file(kWalk);
  const double end_s = read_ipin_log(log, "whole.txt").accel.back().t_s;
  const Recording paused = read_ipin_log(shifted_after(log, 0.25 * end_s, 3.0 * 3600.0), "paused.txt");
  const Analysis a = analyse(paused, {});
  EXPECT_TRUE(has_warning(a.pdr().warnings, "cut the recording into 2 stretches")) << all_warnings(a);
  // The pause is reported as the split it is, not as a gap interpolated across.
  EXPECT_FALSE(has_warning(a.pdr().warnings, "interpolated across")) << all_warnings(a);
  // The longer part, after the pause, is analysed: its steps end after the pause.
  ASSERT_FALSE(a.pdr().steps.empty());
  EXPECT_GT(a.pdr().steps.front().t_s, 3.0 * 3600.0);
}

TEST(OddClocks, AGapShorterThanTheLongestIsInterpolatedAcross) {
  const std::string log = read_file(kWalk);
  const double end_s = read_ipin_log(log, "whole.txt").accel.back().t_s;
  const Recording gap = read_ipin_log(shifted_after(log, 0.5 * end_s, 60.0), "gap.txt");
  const Analysis a = analyse(gap, {});
  EXPECT_FALSE(has_warning(a.pdr().warnings, "stretches")) << all_warnings(a);
  EXPECT_TRUE(has_warning(a.pdr().warnings, "values are interpolated across it")) << all_warnings(a);
  // With the longest gap set below it, the same file is split.
  AnalysisOptions o;
  o.pdr.longest_gap_s = 30.0;
  EXPECT_TRUE(has_warning(analyse(gap, o).pdr().warnings, "stretches"));
}

TEST(OddClocks, TimeRunningBackIsAnErrorNamingFileAndLine) {
  const std::string log = read_file(kWalk);
  const double end_s = read_ipin_log(log, "whole.txt").accel.back().t_s;
  try {
    read_ipin_log(shifted_after(log, 0.5 * end_s, -5.0), "back.txt");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("back.txt:"), std::string::npos) << what;
    EXPECT_NE(what.find("timestamp goes backwards by 4.99"), std::string::npos) << what;
    EXPECT_GT(e.diagnostic().line, 0u) << what;
  }
}

TEST(OddClocks, ManyGapsThatLeaveMostTimeEmptyAreRefusedNotAllocated) {
  // A second of samples at 100 Hz every 200 s for a day: each gap is under the longest bridged
  // (300 s), but a grid over the day would be 200 times the file.
  std::string csv = "t_s,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z\n";
  char line[96];
  for (int burst = 0; burst < 432; ++burst) {
    for (int k = 0; k < 100; ++k) {
      std::snprintf(line, sizeof line, "%.2f,0.01,0.02,9.81,0,0,0\n", burst * 200.0 + k * 0.01);
      csv += line;
    }
  }
  const Recording rec = read_plain_csv(csv, "bursts.csv");
  const long before_mb = max_rss_mb();
  try {
    analyse(rec, {});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bursts.csv"), std::string::npos) << what;
    EXPECT_NE(what.find("leave most of that time without samples"), std::string::npos) << what;
  }
  EXPECT_LT(max_rss_mb() - before_mb, 100 + kSlackMb);
}

TEST(OddClocks, AFileCutOffMidLineIsReadWithAWarningNamingTheLine) {
  const std::string log = read_file(kWalk);
  // Cut inside a record's numbers (a logger that died while writing): the record is left out.
  const std::size_t cut = log.find("ACCE;", log.size() / 2) + 12;
  const Recording rec = read_ipin_log(log.substr(0, cut), "cut.txt");
  ASSERT_FALSE(rec.warnings.empty());
  bool named = false;
  for (const Diagnostic& d : rec.warnings) named = named || (d.file == "cut.txt" && d.line > 0);
  EXPECT_TRUE(named);
  // Cut inside the last number: the record parses, and the reader says the file may be cut there.
  const std::size_t in_number = log.find("MAGN;", log.size() / 2);
  const std::size_t end_of_record = log.find('\n', in_number);
  const Recording rec2 = read_ipin_log(log.substr(0, end_of_record - 6), "cut2.txt");
  EXPECT_TRUE(has_warning(rec2.warnings, "no line end")) << rec2.warnings.size();
  EXPECT_FALSE(analyse(rec2, {}).pdr().steps.empty());
}
