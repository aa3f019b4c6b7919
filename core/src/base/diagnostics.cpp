// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/base/diagnostics.hpp"

#include <algorithm>

namespace headway {

std::string Diagnostic::to_string() const {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) out += ":" + std::to_string(line);
    out += ": ";
  }
  out += severity == Severity::error ? "error: " : "warning: ";
  out += message;
  return out;
}

InputError::InputError(Diagnostic d) : std::runtime_error(d.to_string()), diagnostic_(std::move(d)) {}

InputError::InputError(std::string file, std::size_t line, std::string message)
    : InputError(Diagnostic{Severity::error, std::move(file), line, std::move(message)}) {}

void DiagnosticSink::warn(const std::string& file, std::size_t line, const std::string& message,
                          const std::string& kind) {
  if (!kind.empty()) {
    auto it = std::find_if(kinds_.begin(), kinds_.end(),
                           [&](const KindCount& k) { return k.kind == kind && k.file == file; });
    if (it == kinds_.end()) {
      kinds_.push_back({kind, file, 0});
      it = kinds_.end() - 1;
    }
    if (++it->count > kKeepPerKind) return;
  }
  diagnostics_.push_back({Severity::warning, file, line, message});
}

std::vector<Diagnostic> DiagnosticSink::take() {
  for (const auto& k : kinds_) {
    if (k.count > kKeepPerKind) {
      diagnostics_.push_back({Severity::warning, k.file, 0,
                              "... and " + std::to_string(k.count - kKeepPerKind) + " more: " + k.kind});
    }
  }
  kinds_.clear();
  return std::move(diagnostics_);
}

}  // namespace headway
