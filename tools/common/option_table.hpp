// The option tables of the command-line tools: each option name maps to
// whether it takes a value and a handler that stores it or says what it
// expects. The common kinds of option are made here, once for every tool.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mrt::tools {

// Returns "" when the value was taken, else what the option expects.
template <class Options>
using OptionHandler = std::function<std::string(const std::string &, Options &)>;

template <class Options>
struct OptionSpec {
  bool takes_value;
  OptionHandler<Options> handle;
};

// A non-empty text stored in `field`; an empty one: "expects <what>".
template <class Options>
OptionSpec<Options> text_option(std::string Options::*field, const char *what) {
  return {true, [field, what](const std::string &v, Options &o) -> std::string {
            if (v.empty()) return std::string("expects ") + what;
            o.*field = v;
            return "";
          }};
}

// A switch without a value that sets `field`.
template <class Options>
OptionSpec<Options> flag_option(bool Options::*field) {
  return {false, [field](const std::string &, Options &o) -> std::string {
            o.*field = true;
            return "";
          }};
}

// A number in [lo, hi] stored in `field`, parsed strictly (the whole text).
template <class Options, class T>
OptionSpec<Options> number_option(T Options::*field, double lo, double hi, const char *what) {
  return {true, [=](const std::string &v, Options &o) -> std::string {
            char *end = nullptr;
            const double x = std::strtod(v.c_str(), &end);
            if (v.empty() || end != v.c_str() + v.size() || !(x >= lo && x <= hi))
              return std::string("expects ") + what + " in " + std::to_string(lo) + ".." + std::to_string(hi);
            o.*field = static_cast<T>(x);
            return "";
          }};
}

// The values an option accepts, as its help line prints them: the same
// numbers its check uses ("1..100000", "0.5..100", "GRBG|RGGB|BGGR|GBRG").
template <class Options>
struct RangedOptionSpec : OptionSpec<Options> {
  std::string range;
};

// "LO..HI" with whole numbers written without a point (a seed's 2^40 as
// 1099511627776, not 1.09951e+12), others as %g writes them.
inline std::string range_text(double lo, double hi) {
  auto one = [](double v) {
    char buf[32];
    if (v == std::floor(v) && std::fabs(v) < 1e15)
      std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
    else
      std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  return one(lo) + ".." + one(hi);
}

// A whole number in [lo, hi] stored in `field`: "2.5", "16x" and "" are
// refused, not truncated. Error: "expects <what> in LO..HI".
template <class Options, class T>
RangedOptionSpec<Options> integer_option(T Options::*field, long long lo, long long hi, const char *what) {
  const std::string range = range_text(static_cast<double>(lo), static_cast<double>(hi));
  RangedOptionSpec<Options> s;
  s.takes_value = true;
  s.range = range;
  s.handle = [=](const std::string &v, Options &o) -> std::string {
    char *end = nullptr;
    errno = 0;
    const long long x = std::strtoll(v.c_str(), &end, 10);
    if (v.empty() || end != v.c_str() + v.size() || errno != 0 || x < lo || x > hi)
      return std::string("expects ") + what + " in " + range;
    o.*field = static_cast<T>(x);
    return "";
  };
  return s;
}

// A number in [lo, hi] like number_option, with its range for the help line
// and the error written as range_text writes it ("0.5..100").
template <class Options, class T>
RangedOptionSpec<Options> ranged_number_option(T Options::*field, double lo, double hi, const char *what) {
  const std::string range = range_text(lo, hi);
  RangedOptionSpec<Options> s;
  s.takes_value = true;
  s.range = range;
  s.handle = [=](const std::string &v, Options &o) -> std::string {
    char *end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size() || !(x >= lo && x <= hi))
      return std::string("expects ") + what + " in " + range;
    o.*field = static_cast<T>(x);
    return "";
  };
  return s;
}

// One of a fixed set of words, each standing for a value stored in `field`.
// Error: "expects one of A, B, C".
template <class Options, class T>
RangedOptionSpec<Options> choice_option(T Options::*field, std::vector<std::pair<std::string, T>> choices) {
  std::string range, listed;
  for (const auto &c : choices) {
    range += (range.empty() ? "" : "|") + c.first;
    listed += (listed.empty() ? "" : ", ") + c.first;
  }
  RangedOptionSpec<Options> s;
  s.takes_value = true;
  s.range = range;
  s.handle = [=](const std::string &v, Options &o) -> std::string {
    for (const auto &c : choices)
      if (c.first == v) {
        o.*field = c.second;
        return "";
      }
    return "expects one of " + listed;
  };
  return s;
}

// A text option that may be given again: each value is appended to `field`.
template <class Options>
OptionSpec<Options> repeated_text_option(std::vector<std::string> Options::*field, const char *what) {
  return {true, [field, what](const std::string &v, Options &o) -> std::string {
            if (v.empty()) return std::string("expects ") + what;
            (o.*field).push_back(v);
            return "";
          }};
}

// A comma-separated list, each item read by `parse_item` (which returns ""
// or what is wrong with that item); the list replaces `field`'s contents.
template <class Options, class Item>
OptionSpec<Options> list_option(std::vector<Item> Options::*field,
                                std::function<std::string(const std::string &, Item &)> parse_item,
                                const char *what) {
  return {true, [=](const std::string &v, Options &o) -> std::string {
            std::vector<Item> items;
            size_t start = 0;
            while (!v.empty()) {
              const size_t comma = v.find(',', start);
              const std::string part = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
              Item item{};
              const std::string why = parse_item(part, item);
              if (!why.empty()) return why;
              items.push_back(item);
              if (comma == std::string::npos) break;
              start = comma + 1;
            }
            if (items.empty()) return std::string("expects ") + what;
            o.*field = std::move(items);
            return "";
          }};
}

// An option of one part of the options (the filter's parameters inside a
// tool's, say): `spec` is made for the part, `part` says where it lives.
template <class Options, class Part>
RangedOptionSpec<Options> part_option(Part Options::*part, const RangedOptionSpec<Part> &spec) {
  RangedOptionSpec<Options> s;
  s.takes_value = spec.takes_value;
  s.range = spec.range;
  s.handle = [part, inner = spec.handle](const std::string &v, Options &o) { return inner(v, o.*part); };
  return s;
}

// `spec`, and also sets `given` when the option is on the command line (a
// default that depends on whether the user chose a value, as mrt-bench's
// --quick keeps an explicit --reps).
template <class Options>
RangedOptionSpec<Options> noting_given(bool Options::*given, const RangedOptionSpec<Options> &spec) {
  RangedOptionSpec<Options> s = spec;
  s.handle = [given, inner = spec.handle](const std::string &v, Options &o) {
    std::string why = inner(v, o);
    if (why.empty()) o.*given = true;
    return why;
  };
  return s;
}

enum class ParseOutcome { kRun, kHelp, kVersion, kError };

// The command-line loop every table-driven tool shares: `--name value`,
// `--name=value`, switches, `-h`/`--help`, `--version`, `--` ending the
// options; other words go to `inputs`. kError with `error` naming the
// option and what it expects.
template <class Options>
ParseOutcome parse_with_table(const std::vector<std::string> &args,
                              const std::map<std::string, OptionSpec<Options>> &table, Options &options,
                              std::vector<std::string> &inputs, std::string &error) {
  bool options_done = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string &arg = args[i];
    if (options_done || arg.size() < 2 || arg[0] != '-') {
      inputs.push_back(arg);
      continue;
    }
    if (arg == "--") {
      options_done = true;
      continue;
    }
    if (arg == "-h" || arg == "--help") return ParseOutcome::kHelp;
    if (arg == "--version") return ParseOutcome::kVersion;
    std::string name = arg, value;
    bool inline_value = false;
    if (size_t eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
      inline_value = true;
    }
    auto it = table.find(name);
    if (it == table.end()) {
      error = "unknown option '" + name + "'";
      return ParseOutcome::kError;
    }
    if (it->second.takes_value && !inline_value) {
      if (i + 1 >= args.size()) {
        error = name + " needs a value";
        return ParseOutcome::kError;
      }
      value = args[++i];
    } else if (!it->second.takes_value && inline_value) {
      error = name + " takes no value";
      return ParseOutcome::kError;
    }
    const std::string why = it->second.handle(value, options);
    if (!why.empty()) {
      error = name + " '" + value + "': " + why;
      return ParseOutcome::kError;
    }
  }
  return ParseOutcome::kRun;
}

}  // namespace mrt::tools
