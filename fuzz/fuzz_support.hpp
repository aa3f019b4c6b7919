// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared by the fuzz targets: what counts as a finding, and files for the readers that take a path.
//
// A parser may reject any input, but only with headway::InputError (the "file:line: error: what"
// the user sees). Any other exception escapes the target, libFuzzer reports it as a crash (an
// uncaught exception aborts), and so does every sanitizer report, hang (-timeout) or leak.
// A broken promise of a target (a file written back that reads differently) is a FuzzFinding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unistd.h>
#include <vector>

#include "headway/base/diagnostics.hpp"

namespace headway::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A target's own check failed (not a parser's rejection of bad input).
class FuzzFinding : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Runs `parse`; InputError is the expected rejection of bad input, everything else escapes.
template <class F>
void expect_only_input_errors(F&& parse) {
  try {
    parse();
  } catch (const InputError& e) {
    // A rejection must say what is wrong.
    if (std::string_view(e.what()).empty()) throw FuzzFinding("an InputError without a message");
  }
}

/// A folder of this process, emptied and refilled for every input.
class ScratchFolder {
 public:
  ScratchFolder() {
    dir_ = std::filesystem::temp_directory_path() / ("headway-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  const std::filesystem::path& path() const { return dir_; }
  void clear() {
    for (const auto& e : std::filesystem::directory_iterator(dir_)) std::filesystem::remove_all(e.path());
  }
  std::string write(const std::string& name, std::string_view content) const {
    const std::string p = (dir_ / name).string();
    std::FILE* f = std::fopen(p.c_str(), "wb");
    if (!f) throw std::runtime_error(p + ": cannot write the fuzzer's scratch file");
    if (!content.empty() && std::fwrite(content.data(), 1, content.size(), f) != content.size()) {
      std::fclose(f);
      throw std::runtime_error(p + ": cannot write the fuzzer's scratch file");
    }
    std::fclose(f);
    return p;
  }

 private:
  std::filesystem::path dir_;
};

/// The input cut into the files of a folder recording: parts separated by a form feed ('\f'),
/// the k-th part becoming names[k]; an empty or missing part leaves that file out.
inline void write_folder_parts(const ScratchFolder& folder, std::string_view input,
                               const std::vector<std::string>& names) {
  std::size_t k = 0;
  while (k < names.size()) {
    const std::size_t cut = input.find('\f');
    const std::string_view part = input.substr(0, cut);
    if (!part.empty()) folder.write(names[k], part);
    ++k;
    if (cut == std::string_view::npos) break;
    input.remove_prefix(cut + 1);
  }
}

}  // namespace headway::fuzz
