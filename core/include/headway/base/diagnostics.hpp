// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Diagnostics from reading and processing, reported the way a compiler reports them:
// where (file and line) and what. Errors stop the operation (InputError); warnings are collected
// with the result and shown to the user.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace headway {

enum class Severity { warning, error };

struct Diagnostic {
  Severity severity = Severity::warning;
  std::string file;       ///< path of the file concerned, empty if none
  std::size_t line = 0;   ///< 1-based line number, 0 when not tied to a line
  std::string message;

  /// "file:line: warning: message" (the parts that are known).
  std::string to_string() const;
};

/// Bad input: the operation cannot continue. what() is the formatted diagnostic.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostic d);
  InputError(std::string file, std::size_t line, std::string message);
  const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

/// Collects warnings; repeated warnings of one kind are counted rather than listed thousands of
/// times (the first few are kept with their line numbers).
class DiagnosticSink {
 public:
  void warn(const std::string& file, std::size_t line, const std::string& message,
            const std::string& kind = {});
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  /// Adds "... and N more" summaries for the kinds that were cut short. Call once at the end.
  std::vector<Diagnostic> take();

 private:
  struct KindCount {
    std::string kind;
    std::string file;
    std::size_t count = 0;
  };
  std::vector<Diagnostic> diagnostics_;
  std::vector<KindCount> kinds_;
  static constexpr std::size_t kKeepPerKind = 5;
};

}  // namespace headway
