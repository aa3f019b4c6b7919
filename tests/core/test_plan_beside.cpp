// SPDX-License-Identifier: GPL-3.0-or-later
// Plans found beside recordings: the MS ILC floor files (beside a trace and in the dataset's own
// layout), an IPIN .cal georeference, nothing.
#include <cmath>
#include <filesystem>
#include <sstream>

#include "headway/base/angles.hpp"
#include "headway/io/csv_table.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/io/text_scan.hpp"
#include "headway/pipeline/analysis.hpp"
#include "headway/plan/georeference_cal.hpp"
#include "headway/plan/plan_beside.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace headway;

namespace {

// walks.csv's MS rows: recording path and the listed directions.
std::vector<std::pair<std::string, std::vector<double>>> ms_walks(const std::string& data) {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  const std::string text = read_text_file(data + "/bench/walks.csv");
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    if (line.find(",msilc2020,") == std::string::npos) continue;
    const std::string rec = line.substr(0, line.find(','));
    const auto q0 = line.find('"'), q1 = line.find('"', q0 + 1);
    std::istringstream d(line.substr(q0 + 1, q1 - q0 - 1));
    std::vector<double> dirs;
    for (double v; d >> v;) dirs.push_back(v);
    out.emplace_back(data + "/bench/" + rec, dirs);
  }
  return out;
}

bool inside(const std::vector<std::pair<double, double>>& ring, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const auto [xi, yi] = ring[i];
    const auto [xj, yj] = ring[j];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

}  // namespace

TEST(PlanBeside, EveryBenchMsTraceGetsItsFloorsOutlinesImageAndDirections) {
  const auto data = test::shared_data_dir();
  if (!data) GTEST_SKIP() << "no shared data";
  const auto walks = ms_walks(*data);
  ASSERT_EQ(walks.size(), 19u);
  for (const auto& [path, listed] : walks) {
    const Recording rec = read_recording(path);
    const PlanBeside found = find_plan_beside(path, rec);
    ASSERT_TRUE(found.plan) << path;
    const Plan& p = *found.plan;
    EXPECT_GT(p.outlines.size(), 50u) << path;
    ASSERT_TRUE(p.image) << path;
    EXPECT_TRUE(fs::path(p.image->path).is_absolute());
    EXPECT_EQ(fs::path(p.image->path).filename(), "floor_image.png");
    EXPECT_NE(found.source.find("MS ILC floor files"), std::string::npos) << found.source;
    EXPECT_EQ(p.up_azimuth_deg, 0.0);  // the waypoints' frame: x east, y north
    // The dominant axis, as walks.csv lists it (the peak of its own histogram modulo 90°), within
    // 1° (site 2's F4, F5, F7 and F8 differ by 0.7°–0.9°).
    const auto d = plan_directions_deg(p);
    ASSERT_EQ(d.size(), 4u) << path;
    ASSERT_EQ(listed.size(), 4u);
    for (double l : listed) {
      double best = 180.0;
      for (double v : d) best = std::min(best, std::abs(angle_diff(v, l)));
      EXPECT_LT(best, 1.0) << path << ": listed " << l << ", found " << d[0];
    }
    // The waypoints (origin: the first one) lie on the floor: inside the floor's outer shape,
    // and inside the image.
    std::size_t on_floor = 0;
    for (const TruthPoint& t : rec.truth) {
      for (const PlanOutline& o : p.outlines) {
        if (inside(o.points_m, t.x_m, t.y_m)) {
          ++on_floor;
          break;
        }
      }
      const double px = p.image->origin_x_px + t.x_m / p.image->metres_per_pixel;
      const double py = p.image->origin_y_px - t.y_m / p.image->metres_per_pixel;
      const auto size = png_size(p.image->path);
      ASSERT_TRUE(size);
      EXPECT_TRUE(px > 0 && py > 0 && px < size->first && py < size->second) << path;
    }
    EXPECT_EQ(on_floor, rec.truth.size()) << path;
  }
}

TEST(PlanBeside, Site1And2AxesAre11Point7And40Degrees) {
  const auto data = test::shared_data_dir();
  if (!data) GTEST_SKIP() << "no shared data";
  for (const auto& [folder, axis] : {std::pair<std::string, double>{"site1-F1", 11.7}, {"site2-B1", 40.0}}) {
    const PlanBeside p = msilc_floor_plan(*data + "/bench/msilc2020/" + folder, {0.0, 0.0});
    ASSERT_TRUE(p.plan);
    EXPECT_NEAR(p.plan->extra_directions_deg.front(), axis, 0.3) << folder;
    EXPECT_NEAR(p.plan->extra_directions_deg[1], axis + 90.0, 0.3);
  }
}

TEST(PlanBeside, TheDatasetsOwnLayoutFindsTheFloorInTheFolderAbove) {
  const auto data = test::shared_data_dir();
  if (!data) GTEST_SKIP() << "no shared data";
  const test::TempDir dir;
  const fs::path floor = fs::path(dir.str()) / "site1" / "F1";
  fs::create_directories(floor / "path_data_files");
  const std::string src = *data + "/bench/msilc2020/site1-F1/";
  for (const char* f : {"geojson_map.json", "floor_image.png", "floor_info.json"}) fs::copy_file(src + f, floor / f);
  const std::string trace = (floor / "path_data_files" / "5dd9e7c29191710006b57061.txt").string();
  fs::copy_file(src + "5dd9e7c29191710006b57061.txt", trace);
  EXPECT_EQ(find_msilc_floor_folder(trace), fs::absolute(floor).lexically_normal().string());
  const Recording rec = read_recording(trace);
  const PlanBeside a = find_plan_beside(trace, rec);
  const PlanBeside b = find_plan_beside(src + "5dd9e7c29191710006b57061.txt", rec);
  ASSERT_TRUE(a.plan && b.plan);
  EXPECT_EQ(a.plan->image->path, (fs::absolute(floor) / "floor_image.png").lexically_normal().string());
  ASSERT_EQ(a.plan->outlines.size(), b.plan->outlines.size());
  EXPECT_EQ(a.plan->outlines[3].points_m, b.plan->outlines[3].points_m);
  EXPECT_EQ(a.plan->extra_directions_deg, b.plan->extra_directions_deg);
  EXPECT_EQ(a.plan->image->origin_x_px, b.plan->image->origin_x_px);
  // A plan.json beside the trace keeps precedence.
  Plan mine;
  mine.extra_directions_deg = {5.0, 95.0};
  write_plan((floor / "path_data_files" / "plan.json").string(), mine);
  const PlanBeside c = find_plan_beside(trace, rec);
  ASSERT_TRUE(c.plan);
  EXPECT_EQ(c.plan->extra_directions_deg, mine.extra_directions_deg);
  EXPECT_NE(c.source.find("plan.json"), std::string::npos);
}

TEST(PlanBeside, AnIpinCalSetsThePlansNorthAndItsAxes) {
  const auto data = test::shared_data_dir();
  if (!data) GTEST_SKIP() << "no shared data";
  const std::string log = *data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt";
  const Recording rec = read_recording(log);
  const PlanBeside found = find_plan_beside(log, rec);
  ASSERT_TRUE(found.plan);
  EXPECT_NEAR(found.plan->up_azimuth_deg, 339.264, 1e-9);
  EXPECT_EQ(plan_directions_deg(*found.plan), (std::vector<double>{0.0, 90.0, 180.0, 270.0}));
  EXPECT_FALSE(found.plan->image);  // Map_Floor_-02.png is not in the shared folder
  ASSERT_FALSE(found.warnings.empty());
  EXPECT_NE(found.warnings.front().message.find("Map_Floor_-02.png"), std::string::npos);
  // In true-north terms the corridors are the data README's 339.264, 69.264, 159.264, 249.264.
  for (double d : plan_directions_deg(*found.plan)) {
    const double world = wrap360(d + found.plan->up_azimuth_deg);
    EXPECT_NEAR(std::fmod(world - 339.264 + 360.0, 90.0), 0.0, 1e-9);
  }
  // The truth's legs run along the plan's axes once in its frame (with the +4° declination the
  // walk is scored the same way as with the listed directions).
  AnalysisOptions o;
  o.plan = found.plan;
  o.pdr.declination_deg = 4.0;
  const Analysis with_plan = analyse(rec, o);
  AnalysisOptions listed;
  listed.directions_deg = std::vector<double>{339.264, 69.264, 159.264, 249.264};
  listed.pdr.declination_deg = 4.0;
  const Analysis with_list = analyse(rec, listed);
  ASSERT_TRUE(with_plan.ghd.position_error_m && with_list.ghd.position_error_m);
  EXPECT_NEAR(with_plan.ghd.position_error_m->mean, with_list.ghd.position_error_m->mean, 1e-6);
  EXPECT_NEAR(with_plan.khd.position_error_m->mean, with_list.khd.position_error_m->mean, 1e-6);
}

TEST(PlanBeside, TheCalPlacesTheFloorImageItNamesByItsCentre) {
  const auto data = test::shared_data_dir();
  if (!data) GTEST_SKIP() << "no shared data";
  const test::TempDir dir;
  const std::string src = *data + "/ipin2023-t3/";
  fs::copy_file(src + "IPIN2023_T3_TrainingTrial22_repetition01.txt", dir.file("walk.txt"));
  fs::copy_file(src + "calib_mapa_Nuremberg.cal", dir.file("calib_mapa_Nuremberg.cal"));
  // A PNG header of 4000 × 3000 pixels is all the placement reads.
  std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + std::string("\0\0\0\x0dIHDR", 8) +
                    std::string("\0\0\x0f\xa0\0\0\x0b\xb8", 8) + std::string(20, '\0');
  test::write_file(dir.file("Map_Floor_-02.png"), png);
  const Recording rec = read_recording(dir.file("walk.txt"));
  const PlanBeside found = find_plan_beside(dir.file("walk.txt"), rec);
  ASSERT_TRUE(found.plan && found.plan->image);
  const FloorImage& im = *found.plan->image;
  EXPECT_EQ(fs::path(im.path).filename(), "Map_Floor_-02.png");
  EXPECT_DOUBLE_EQ(im.metres_per_pixel, 0.01232008);
  EXPECT_EQ(im.rotation_deg, 0.0);
  // The image's centre pixel is at the .cal's latitude/longitude, in the plan frame.
  const double cx = (2000.0 - im.origin_x_px) * im.metres_per_pixel, cy = (im.origin_y_px - 1500.0) * im.metres_per_pixel;
  // East/north of the centre from the WGS-84 radii of curvature at 49.46° N (exact to mm here).
  const double lat = deg_to_rad(*rec.origin_lat_deg), e2 = 0.00669437999014, w = std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
  const double e = deg_to_rad(11.11114911 - *rec.origin_lon_deg) * 6378137.0 / w * std::cos(lat);
  const double n = deg_to_rad(49.46115181 - *rec.origin_lat_deg) * 6378137.0 * (1 - e2) / (w * w * w);
  EXPECT_NEAR(std::hypot(cx, cy), std::hypot(e, n), 0.01);  // a rotation keeps the distance
  const double world_az = wrap360(rad_to_deg(std::atan2(cx, cy)) + found.plan->up_azimuth_deg);
  EXPECT_NEAR(angle_diff(world_az, rad_to_deg(std::atan2(e, n))), 0.0, 0.05);
  // The walk lies on the image (a 49 m × 37 m floor around the centre).
  for (const TruthPoint& t : rec.truth) {
    const double world_e = t.x_m, world_n = t.y_m;
    EXPECT_LT(std::hypot(world_e - e, world_n - n), std::hypot(2000.0, 1500.0) * im.metres_per_pixel);
  }
}

TEST(PlanBeside, BadCalFilesAreClearErrors) {
  EXPECT_THROW(parse_cal("% only comments\n", "x.cal"), InputError);
  try {
    parse_cal("a.png b.png\n0 1\n100 100\n49 49\n11 11\n-20\n0.01 0.01\n", "x.cal");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic().line, 6u);
    EXPECT_NE(std::string(e.what()).find("rotation"), std::string::npos);
  }
  EXPECT_THROW(parse_cal("a.png\n0\n100\n49\n11\n-20\nabc\n", "x.cal"), InputError);
  const auto floors = parse_cal("a.png b.png\n0 -1\n100 100\n49 49\n11 11\n-20 -20\n0.01 0.01\n", "x.cal");
  ASSERT_EQ(floors.size(), 2u);
  EXPECT_EQ(floors[1].image_file, "b.png");
  EXPECT_EQ(floors[1].floor, -1);
  // A broken .cal beside a logfile is a warning: the recording runs without a plan.
  const auto data = test::shared_data_dir();
  if (!data) return;
  const test::TempDir dir;
  fs::copy_file(*data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt", dir.file("walk.txt"));
  test::write_file(dir.file("broken.cal"), "a.png\n0\n");
  const Recording rec = read_recording(dir.file("walk.txt"));
  const PlanBeside found = find_plan_beside(dir.file("walk.txt"), rec);
  EXPECT_FALSE(found.plan);
  ASSERT_EQ(found.warnings.size(), 1u);
  EXPECT_NE(found.warnings[0].file.find("broken.cal"), std::string::npos);
}

TEST(PlanBeside, NothingBesideARecordingIsNoPlan) {
  const test::TempDir dir;
  const std::string walk = HEADWAY_SOURCE_DIR "/sample_data/rectangle-3rd-floor/walk.txt";
  fs::copy_file(walk, dir.file("walk.txt"));
  const Recording rec = read_recording(dir.file("walk.txt"));
  const PlanBeside found = find_plan_beside(dir.file("walk.txt"), rec);
  EXPECT_FALSE(found.plan);
  EXPECT_TRUE(found.source.empty());
  EXPECT_TRUE(found.warnings.empty());
}
