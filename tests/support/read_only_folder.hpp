// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A folder nobody can write to, holding files written before it was locked: mode 0555, or, for
// root (whom the mode does not stop), a small tmpfs remounted read-only. Unlocked and unmounted at
// the end. ok() is false when neither works (then the test skips).
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace headway::test {

class ReadOnlyFolder {
 public:
  explicit ReadOnlyFolder(std::string path) : path_(std::move(path)) {
    std::filesystem::create_directories(path_);
    if (::geteuid() == 0) {
      mounted_ = shell("mount -t tmpfs -o size=1m tmpfs '" + path_ + "'");
    }
  }
  ReadOnlyFolder(const ReadOnlyFolder&) = delete;
  ReadOnlyFolder& operator=(const ReadOnlyFolder&) = delete;
  ~ReadOnlyFolder() {
    if (mounted_) shell("umount '" + path_ + "'");
    ::chmod(path_.c_str(), 0755);
  }
  const std::string& path() const { return path_; }
  /// Locks the folder; false when writes would still succeed.
  bool lock() {
    if (mounted_) shell("mount -o remount,ro '" + path_ + "'");
    else ::chmod(path_.c_str(), 0555);
    return ::access(path_.c_str(), W_OK) != 0;
  }

 private:
  static bool shell(const std::string& command) { return std::system((command + " 2>/dev/null").c_str()) == 0; }
  std::string path_;
  bool mounted_ = false;
};

}  // namespace headway::test
