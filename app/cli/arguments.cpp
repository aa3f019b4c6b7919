// SPDX-License-Identifier: GPL-3.0-or-later
#include "arguments.hpp"

#include <charconv>
#include <cmath>

namespace headway::cli {

namespace {
// Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string here.
std::string option_message(const std::string& name, const char* what) {
  std::string m = "option --";
  m += name;
  m += what;
  return m;
}
}  // namespace

Arguments::Arguments(const std::vector<std::string>& args, const std::set<std::string>& value_options,
                     const std::set<std::string>& flags) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0 || a == "--") {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    bool has_value = false;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_value = true;
    }
    if (flags.count(name)) {
      if (has_value) throw UsageError(option_message(name, " takes no value"));
      values_[name] = "1";
    } else if (value_options.count(name)) {
      if (!has_value) {
        if (i + 1 >= args.size()) throw UsageError(option_message(name, " needs a value"));
        value = args[++i];
      }
      values_[name] = value;
    } else {
      throw UsageError("unknown " + option_message(name, ""));
    }
  }
}

std::optional<std::string> Arguments::get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

double parse_finite(const std::string& text, const std::string& what) {
  double v = 0.0;
  const char* first = text.data();
  if (!text.empty() && text[0] == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
    throw UsageError(what + ": not a number: '" + text + "'");
  }
  if (!std::isfinite(v)) throw UsageError(what + ": must be finite, got '" + text + "'");
  return v;
}

std::optional<double> Arguments::number(const std::string& name) const {
  const auto v = get(name);
  if (!v) return std::nullopt;
  return parse_finite(*v, "--" + name);
}

std::optional<std::vector<double>> Arguments::list(const std::string& name) const {
  const auto v = get(name);
  if (!v) return std::nullopt;
  std::vector<double> out;
  std::size_t pos = 0;
  while (pos <= v->size()) {
    const std::size_t comma = v->find(',', pos);
    const std::string item = v->substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    if (!item.empty()) out.push_back(parse_finite(item, "--" + name));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

std::optional<std::pair<double, double>> Arguments::pair(const std::string& name) const {
  const auto l = list(name);
  if (!l) return std::nullopt;
  if (l->size() != 2) throw UsageError("--" + name + " needs two numbers 'a,b'");
  return std::make_pair((*l)[0], (*l)[1]);
}

}  // namespace headway::cli
