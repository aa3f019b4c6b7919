// SPDX-License-Identifier: GPL-3.0-or-later
// Odd but legal input: line ends, byte-order marks, encodings, repeated times, a long
// stillness, extreme plans and a 200 MB line. Each is read, or rejected with a clear message.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <string>

#include "headway/io/heading_steps_csv.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/io/text_scan.hpp"
#include "headway/pipeline/analysis.hpp"
#include "headway/pipeline/project.hpp"
#include "headway/plan/plan.hpp"
#include "headway/plan/plan_import.hpp"
#include "test_support.hpp"

using namespace headway;
using headway::test::read_file;
using headway::test::TempDir;
using headway::test::write_file;

namespace {

const std::string kSample = std::string(HEADWAY_SOURCE_DIR) + "/sample_data/rectangle-3rd-floor";

std::string first_lines(const std::string& text, std::size_t n) {
  std::size_t pos = 0;
  for (std::size_t k = 0; k < n && pos != std::string::npos; ++k) pos = text.find('\n', pos + 1);
  return pos == std::string::npos ? text : text.substr(0, pos + 1);
}

std::string with_crlf(const std::string& text) {
  std::string out;
  out.reserve(text.size() * 11 / 10);
  for (char c : text) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

std::string as_utf16le(const std::string& ascii, bool bom) {
  std::string out = bom ? std::string("\xFF\xFE", 2) : std::string();
  for (char c : ascii) {
    out += c;
    out += '\0';
  }
  return out;
}

void expect_same(const Recording& a, const Recording& b) {
  ASSERT_EQ(a.accel.size(), b.accel.size());
  ASSERT_EQ(a.gyro.size(), b.gyro.size());
  ASSERT_EQ(a.mag.size(), b.mag.size());
  ASSERT_EQ(a.truth.size(), b.truth.size());
  for (std::size_t i = 0; i < a.accel.size(); ++i) {
    ASSERT_EQ(a.accel[i].t_s, b.accel[i].t_s);
    ASSERT_EQ(a.accel[i].z, b.accel[i].z);
  }
}

std::string headway_csv(double seconds, double rate_hz) {
  std::string csv = "t_s,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z,mag_x,mag_y,mag_z\n";
  const auto n = static_cast<std::size_t>(seconds * rate_hz);
  csv.reserve(n * 60);
  char line[160];
  for (std::size_t i = 0; i < n; ++i) {
    // A phone lying still: gravity and a little sensor noise, no step.
    const double noise = 0.01 * std::sin(0.37 * static_cast<double>(i));
    std::snprintf(line, sizeof line, "%.3f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,20,0,-40\n", static_cast<double>(i) / rate_hz,
                  noise, 0.02 - noise, 9.81 + noise, 0.001 * noise, -0.001 * noise, 0.0005);
    csv += line;
  }
  return csv;
}

std::string expect_input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

long max_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

}  // namespace

TEST(OddInput, CrlfLineEndsReadAsLf) {
  const std::string walk = first_lines(read_file(kSample + "/walk.txt"), 20000);
  expect_same(read_ipin_log(walk, "lf.txt"), read_ipin_log(with_crlf(walk), "crlf.txt"));
  const std::string csv = headway_csv(5.0, 50.0);
  expect_same(read_plain_csv(csv, "lf.csv"), read_plain_csv(with_crlf(csv), "crlf.csv"));
  const std::string plan = read_file(kSample + "/plan.json");
  EXPECT_EQ(plan_to_json(plan_from_json(with_crlf(plan), "crlf.json")), plan_to_json(plan_from_json(plan, "lf.json")));
  const auto steps = read_heading_steps_csv(with_crlf("heading_deg,gyro_z_sum_deg\n10,0\n11,1\n"), "s.csv");
  EXPECT_EQ(steps.heading_deg.size(), 2u);
}

TEST(OddInput, CrlfInAMicrosoftTrace) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  const std::string trace = first_lines(read_file(data + "/msilc2020-site1-f1/5dda0214c5b77e0006b17406.txt"), 20000);
  expect_same(read_msilc_trace(trace, "lf.txt"), read_msilc_trace(with_crlf(trace), "crlf.txt"));
}

TEST(OddInput, AUtf8ByteOrderMarkIsSkipped) {
  const std::string bom = "\xEF\xBB\xBF";
  const std::string walk = first_lines(read_file(kSample + "/walk.txt"), 20000);
  expect_same(read_ipin_log(walk, "a.txt"), read_ipin_log(bom + walk, "bom.txt"));
  const std::string csv = headway_csv(5.0, 50.0);
  expect_same(read_plain_csv(csv, "a.csv"), read_plain_csv(bom + csv, "bom.csv"));
  const std::string plan = read_file(kSample + "/plan.json");
  EXPECT_EQ(plan_from_json(bom + plan, "bom.json").corridors.size(), plan_from_json(plan, "a.json").corridors.size());
  const std::string project = read_file(kSample + "/project.headway");
  EXPECT_EQ(project_from_json(bom + project, "bom.headway").recording_path, project_from_json(project, "a").recording_path);
  // The detector sees through it too.
  TempDir dir;
  EXPECT_EQ(detect_recording_format(write_file(dir.file("bom.txt"), bom + walk)), RecordingFormat::ipin);
  EXPECT_EQ(detect_recording_format(write_file(dir.file("bom.csv"), bom + csv)), RecordingFormat::plain_csv);
}

TEST(OddInput, Utf16IsAClearErrorNamingTheEncoding) {
  const std::string walk = first_lines(read_file(kSample + "/walk.txt"), 50);
  const std::string csv = headway_csv(1.0, 50.0);
  TempDir dir;
  for (bool bom : {true, false}) {
    const std::string what = bom ? " (with a BOM)" : " (without a BOM)";
    const std::string file = write_file(dir.file("walk16.txt"), as_utf16le(walk, bom));
    std::string e = expect_input_error([&] { read_recording(file); });
    EXPECT_NE(e.find("UTF-16 little-endian"), std::string::npos) << e << what;
    EXPECT_NE(e.find("walk16.txt:1: error"), std::string::npos) << e << what;
    EXPECT_NE(e.find("UTF-8"), std::string::npos) << e << what;
    e = expect_input_error([&] { read_ipin_log(as_utf16le(walk, bom), "w.txt"); });
    EXPECT_NE(e.find("UTF-16"), std::string::npos) << e << what;
    e = expect_input_error([&] { read_plain_csv(as_utf16le(csv, bom), "w.csv"); });
    EXPECT_NE(e.find("UTF-16"), std::string::npos) << e << what;
    e = expect_input_error([&] { read_recording(write_file(dir.file("w16.csv"), as_utf16le(csv, bom)), RecordingFormat::plain_csv); });
    EXPECT_NE(e.find("UTF-16"), std::string::npos) << e << what;
    e = expect_input_error([&] { plan_from_json(as_utf16le(read_file(kSample + "/plan.json"), bom), "p.json"); });
    EXPECT_NE(e.find("UTF-16"), std::string::npos) << e << what;
    e = expect_input_error([&] { project_from_json(as_utf16le(read_file(kSample + "/project.headway"), bom), "p.headway"); });
    EXPECT_NE(e.find("UTF-16"), std::string::npos) << e << what;
    e = expect_input_error([&] { import_geojson_plan(as_utf16le(R"({"type":"FeatureCollection","features":[]})", bom), "f.json"); });
    EXPECT_NE(e.find("UTF-16"), std::string::npos) << e << what;
  }
  std::string big_endian = "\xFE\xFF";
  for (char c : walk) big_endian += std::string{'\0', c};
  const std::string e = expect_input_error([&] { read_ipin_log(big_endian, "be.txt"); });
  EXPECT_NE(e.find("UTF-16 big-endian"), std::string::npos) << e;
}

TEST(OddInput, DuplicateTimestampsAreRead) {
  // Every sensor line twice: the same time, the same values (a logger that repeats its last sample).
  const std::string walk = first_lines(read_file(kSample + "/walk.txt"), 20000);
  std::string twice;
  std::size_t pos = 0;
  while (pos < walk.size()) {
    const std::size_t end = walk.find('\n', pos);
    const std::string line = walk.substr(pos, end - pos + 1);
    twice += line;
    if (line.starts_with("ACCE;") || line.starts_with("GYRO;")) twice += line;
    pos = end + 1;
  }
  const Recording once = read_ipin_log(walk, "once.txt");
  const Recording doubled = read_ipin_log(twice, "twice.txt");
  EXPECT_EQ(doubled.accel.size(), 2 * once.accel.size());
  for (std::size_t i = 1; i < doubled.accel.size(); ++i) ASSERT_GE(doubled.accel[i].t_s, doubled.accel[i - 1].t_s);
  // The analysis runs on it and still counts about the same steps.
  const Analysis a = analyse(once, {}), b = analyse(doubled, {});
  EXPECT_NEAR(static_cast<double>(b.pdr().steps.size()), static_cast<double>(a.pdr().steps.size()),
              0.1 * static_cast<double>(a.pdr().steps.size()) + 2.0);
  // Headway CSV rows with the same time.
  std::string csv = "t_s,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z\n";
  for (int k = 0; k < 100; ++k) csv += std::to_string(k / 2 * 0.02) + ",0,0,9.8,0,0,0\n";
  EXPECT_EQ(read_plain_csv(csv, "dup.csv").accel.size(), 100u);
}

TEST(OddInput, AnHourOfStandingStillHasNoStepsAndSaysSo) {
  const auto start = std::chrono::steady_clock::now();
  const Recording rec = read_plain_csv(headway_csv(3600.0, 50.0), "still.csv");
  AnalysisOptions o;
  o.directions_deg = std::vector<double>{0.0, 90.0, 180.0, 270.0};
  const Analysis a = analyse(rec, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(a.pdr().steps.empty());
  bool said = false;
  for (const auto& w : a.pdr().warnings) {
    said = said || (w.message.find("no steps detected in 3600.0 s") != std::string::npos);
  }
  EXPECT_TRUE(said) << "no clear message about the missing steps";
  EXPECT_LT(seconds, 120.0);
}

TEST(OddInput, AZeroLengthCorridorIsAClearError) {
  const std::string plan = R"({"format": "headway-plan", "corridors": [
      {"name": "hall", "from_m": [0, 0], "to_m": [10, 0]},
      {"name": "dot", "from_m": [3, 4], "to_m": [3, 4]}]})";
  const std::string e = expect_input_error([&] { plan_from_json(plan, "dot.json"); });
  EXPECT_NE(e.find("dot.json"), std::string::npos) << e;
  EXPECT_NE(e.find("corridors[1] has zero length"), std::string::npos) << e;
}

namespace {
Plan plan_of_corridors(int count) {
  Plan p;
  p.name = "big";
  for (int k = 0; k < count; ++k) {
    Corridor c;
    c.name = "c" + std::to_string(k);
    c.x0_m = k;
    c.x1_m = k + 1.0 + (k % 7);
    c.y1_m = (k % 13) - 6.0;
    p.corridors.push_back(c);
  }
  return p;
}
template <class F>
double seconds_of(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

TEST(OddInput, APlanOfAHundredThousandCorridors) {
  // Linear, not quadratic: ten times the corridors may cost ten times the time, not a hundred. The
  // ratio, not a bound in seconds, so that a sanitizer build on a loaded machine passes as a release
  // build does (speed itself is measured in bench/).
  const Plan small = plan_of_corridors(10000), p = plan_of_corridors(100000);
  Plan back;
  std::vector<double> directions;
  const double small_s = seconds_of([&] { plan_directions_deg(plan_from_json(plan_to_json(small), "small.json")); });
  const double big_s = seconds_of([&] {
    back = plan_from_json(plan_to_json(p), "big.json");
    directions = plan_directions_deg(back);
  });
  EXPECT_EQ(back.corridors.size(), 100000u);
  EXPECT_LE(directions.size(), 2u * 7u * 13u);  // only as many distinct directions as shapes
  EXPECT_LT(big_s, 30.0 * std::max(small_s, 1e-3)) << small_s << " s for 10,000, " << big_s << " s for 100,000";
  // The heading methods run with them, in a time that does not grow with the corridors' count
  // beyond their directions' (the same ratio).
  const Recording rec = read_recording(kSample + "/walk.txt");
  AnalysisOptions o;
  o.plan = plan_from_json(plan_to_json(small), "small.json");
  const double small_a = seconds_of([&] { analyse(rec, o); });
  o.plan = back;
  Analysis a;
  const double big_a = seconds_of([&] { a = analyse(rec, o); });
  EXPECT_TRUE(static_cast<bool>(a.methods));
  EXPECT_LT(big_a, 30.0 * std::max(small_a, 1e-3)) << small_a << " s for 10,000, " << big_a << " s for 100,000";
}

TEST(OddInput, A200MegabyteLineIsHandledQuickly) {
  TempDir dir;
  const std::size_t size = 200u << 20;
  const long rss_before = max_rss_mb();
  struct Case {
    const char* name;
    std::string head;
    char fill;
    std::optional<RecordingFormat> format;
  };
  const Case cases[] = {
      {"ipin.txt", "ACCE;0.0;1.0;", '1', std::nullopt},                         // one endless number
      {"ipin-fields.txt", "ACCE;", ';', RecordingFormat::ipin},                 // endless empty fields
      {"header.csv", "t_s,acc_x", ',', RecordingFormat::plain_csv},             // a header of 100 million columns
      {"row.csv", "t_s,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z\n0,", '7', RecordingFormat::plain_csv},
      {"trace.txt", "1574567416699\tTYPE_ACCELEROMETER\t", '\t', RecordingFormat::msilc},
  };
  for (const Case& c : cases) {
    std::string content = c.head;
    content.resize(size, c.fill);
    const std::string path = write_file(dir.file(c.name), content);
    content = {};
    const auto start = std::chrono::steady_clock::now();
    std::string message;
    try {
      read_recording(path, c.format);
      message = "read";
    } catch (const InputError& e) {
      message = e.what();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 60.0) << c.name << ": " << message.substr(0, 200);
    EXPECT_LT(message.size(), 1000u) << c.name << ": the message quotes the line whole";
    EXPECT_NE(message.find(c.name), std::string::npos) << message.substr(0, 200);
    std::filesystem::remove(path);
    std::printf("%s: %.1f s, %s\n", c.name, seconds, message.substr(0, 160).c_str());
  }
  // The file is read into memory once (200 MB); nothing per column or per field on top of that.
  EXPECT_LT(max_rss_mb() - rss_before, 1500) << "peak memory grew by " << max_rss_mb() - rss_before << " MB";
}
