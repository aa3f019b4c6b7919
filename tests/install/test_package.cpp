// SPDX-License-Identifier: GPL-3.0-or-later
// The Debian package, unpacked with dpkg -x into a temporary root by the ctest fixture
// install.package_setup: what it holds, what it depends on, and the installed programs at work.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "headway/version.hpp"
#include "test_support.hpp"

using headway::test::read_file;
using headway::test::run_command;
using headway::test::TempDir;

namespace {
namespace fs = std::filesystem;
const std::string kDir = HEADWAY_PACKAGE_TEST_DIR;
const std::string kRoot = kDir + "/root";
const std::string kUsr = kRoot + "/usr";

std::string deb_file() {
  for (const auto& e : fs::directory_iterator(kDir)) {
    if (e.path().extension() == ".deb") return e.path().string();
  }
  return {};
}
// Width and height of a PNG from its IHDR chunk; {0, 0} when not a PNG.
std::pair<int, int> png_size(const std::string& path) {
  const std::string b = read_file(path);
  if (b.size() < 24 || b.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return {0, 0};
  auto be32 = [&](std::size_t i) {
    return (static_cast<unsigned char>(b[i]) << 24) | (static_cast<unsigned char>(b[i + 1]) << 16) |
           (static_cast<unsigned char>(b[i + 2]) << 8) | static_cast<unsigned char>(b[i + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}
}  // namespace

TEST(Package, IsNamedFromTheVersionAndArchitecture) {
  const auto arch = run_command("dpkg --print-architecture");
  ASSERT_EQ(arch.status, 0);
  const std::string expected = std::string("headway_") + headway::kVersion + "_" +
                               arch.output.substr(0, arch.output.find('\n')) + ".deb";
  EXPECT_EQ(fs::path(deb_file()).filename().string(), expected);
}

TEST(Package, DependsOnTheDebianPackagesItLinks) {
  const auto r = run_command("dpkg-deb -f '" + deb_file() + "' Package Version Depends Recommends");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("Package: headway\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(std::string("Version: ") + headway::kVersion + "\n"), std::string::npos) << r.output;
  for (const char* lib : {"libc6 (>=", "libstdc++6 (>=", "libqt6core6", "libqt6gui6", "libqt6widgets6", "libqt6svg6",
                          "libqcustomplot", "libgeographiclib", "libpng16", "libqrencode4"}) {
    EXPECT_NE(r.output.find(lib), std::string::npos) << lib << " missing from\n" << r.output;
  }
}

TEST(Package, InstallsWhereTheDesktopLooks) {
  for (const char* f : {"bin/headway", "bin/headway-cli", "share/applications/headway.desktop",
                        "share/mime/packages/headway.xml", "share/icons/hicolor/scalable/apps/headway.svg",
                        "share/man/man1/headway.1.gz", "share/man/man1/headway-cli.1.gz",
                        "share/bash-completion/completions/headway-cli", "share/doc/headway/copyright",
                        "share/doc/headway/changelog.gz", "share/headway/sessi-4th-floor/project.headway",
                        "share/headway/lessons/1-drift-without-correction/lesson.headway"}) {
    EXPECT_TRUE(fs::is_regular_file(kUsr + "/" + f)) << f;
  }
  for (int size : {16, 32, 48, 64, 128, 256}) {
    const std::string png = kUsr + "/share/icons/hicolor/" + std::to_string(size) + "x" + std::to_string(size) + "/apps/headway.png";
    EXPECT_EQ(png_size(png), std::make_pair(size, size)) << png;
  }
  EXPECT_NE(read_file(kUsr + "/share/mime/packages/headway.xml").find("<glob pattern=\"*.headway\"/>"), std::string::npos);
  EXPECT_NE(read_file(kUsr + "/share/applications/headway.desktop").find("MimeType=application/x-headway-project;"),
            std::string::npos);
  EXPECT_EQ(fs::status(kUsr + "/bin/headway-cli").permissions() & fs::perms::others_exec, fs::perms::others_exec);
  // QCustomPlot is GPL-3.0, so the package is GPL-3.0-or-later, in Debian's machine-readable form.
  EXPECT_NE(read_file(kUsr + "/share/doc/headway/copyright").find("License: GPL-3.0-or-later\n This program is free software"),
            std::string::npos);
}

TEST(Package, InstalledCliPrintsItsVersion) {
  const auto r = run_command("'" + kUsr + "/bin/headway-cli' --version");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, std::string("headway-cli ") + headway::kVersionLine + "\n");
}

TEST(Package, InstalledCliRunsASharedRecording) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir out;
  const auto r = run_command("'" + kUsr + "/bin/headway-cli' run " + data +
                             "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt --out " + out.str());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto s = nlohmann::json::parse(read_file(out.file("summary.json")));
  EXPECT_GT(s["pdr"]["steps"].get<int>(), 100) << s["pdr"].dump();
  EXPECT_EQ(s["headway"]["version"], headway::kVersion);
  EXPECT_EQ(s["headway"]["commit"], headway::kGitCommit);
}

TEST(Package, InstalledCliRunsAnInstalledSample) {
  TempDir out;
  const std::string sample = kUsr + "/share/headway/sessi-4th-floor";
  const auto r = run_command("'" + kUsr + "/bin/headway-cli' run " + sample + "/walk.txt --plan " + sample +
                             "/plan.json --out " + out.str());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("mean position error"), std::string::npos) << r.output;
}

TEST(Package, InstalledGuiOpensAnInstalledLessonAndTakesAScreenshot) {
  TempDir out;
  const auto r = run_command("QT_QPA_PLATFORM=offscreen '" + kUsr + "/bin/headway' --project '" + kUsr +
                             "/share/headway/lessons/1-drift-without-correction/lesson.headway' --screenshot " +
                             out.file("shot.png"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("error"), std::string::npos) << r.output;
  const auto [w, h] = png_size(out.file("shot.png"));
  EXPECT_GT(w, 400);
  EXPECT_GT(h, 300);
}
