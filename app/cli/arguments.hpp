// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A small command-line parser: positional arguments and --name value / --name=value options.
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace headway::cli {

/// Bad usage: the message is shown with exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Arguments {
 public:
  /// `value_options` take a value; `flags` do not. Unknown options are a UsageError.
  Arguments(const std::vector<std::string>& args, const std::set<std::string>& value_options,
            const std::set<std::string>& flags);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> get(const std::string& name) const;
  /// A finite number, or a UsageError naming the option.
  std::optional<double> number(const std::string& name) const;
  /// "a,b" as two finite numbers.
  std::optional<std::pair<double, double>> pair(const std::string& name) const;
  /// "a,b,c" as finite numbers.
  std::optional<std::vector<double>> list(const std::string& name) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
};

/// Parses "1.5" fully as a finite double, or throws UsageError with `what` in the message.
double parse_finite(const std::string& text, const std::string& what);

}  // namespace headway::cli
