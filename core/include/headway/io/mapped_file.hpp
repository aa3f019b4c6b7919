// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A file's bytes, mapped read-only instead of copied: the readers parse the mapping in place, and
// hand back the pages they have passed so that a long log never sits in memory whole.
#include <cstddef>
#include <string>
#include <string_view>

namespace headway {

class MappedFile {
 public:
  /// Maps `path` (a regular file; anything else, or a system without mmap, is read into memory
  /// instead). Throws InputError naming the file when it cannot be opened or read.
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view text() const { return {data_, size_}; }
  /// The bytes before `offset` will not be read again: their pages stop counting toward the
  /// process's memory (they are read back from the file should they be touched after all).
  void release_before(std::size_t offset);

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t released_ = 0;  ///< bytes handed back so far, a whole number of pages
  bool mapped_ = false;
  std::string copy_;  ///< the content when the file could not be mapped
};

}  // namespace headway
