// The option tables of the command-line tools: each option name maps to
// whether it takes a value and a handler that stores it or says what it
// expects. The common kinds of option are made here, once for every tool.
#pragma once

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <optional>
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

#include "parse_outcome.hpp"
#include "strict_number.hpp"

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
// numbers its check uses ("1..100000", "0.5..100", "a|b|c").
template <class Options>
struct RangedOptionSpec : OptionSpec<Options> {
  std::string range;
};

// "%.15g": 100000000 rather than 1e+08, 0.1 rather than 0.100000, a seed's
// 2^40 as 1099511627776.
inline std::string option_number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.15g", v);
  return b;
}

// The numbers an option accepts. The check and the text the help and the
// error show are made from this one value.
struct NumberRange {
  double lo = 0, hi = 0;
  bool lo_excluded = false;  // (lo, hi]: a rate or a scale that must not be 0

  bool contains(double x) const { return (lo_excluded ? x > lo : x >= lo) && x <= hi; }
  std::string text() const {
    if (lo_excluded) return "> " + option_number_text(lo) + " and <= " + option_number_text(hi);
    return option_number_text(lo) + ".." + option_number_text(hi);
  }
};

// "LO..HI" as NumberRange writes it.
inline std::string range_text(double lo, double hi) { return NumberRange{lo, hi}.text(); }

// `text` with every "{range}" replaced by `range`.
inline std::string with_range(std::string text, const std::string &range) {
  static const std::string kPlaceholder = "{range}";
  for (size_t at = text.find(kPlaceholder); at != std::string::npos;
       at = text.find(kPlaceholder, at + range.size()))
    text.replace(at, kPlaceholder.size(), range);
  return text;
}

template <class Options>
RangedOptionSpec<Options> ranged(OptionSpec<Options> spec, std::string range) {
  RangedOptionSpec<Options> r;
  r.takes_value = spec.takes_value;
  r.handle = std::move(spec.handle);
  r.range = std::move(range);
  return r;
}

// A whole number in `range` (strict, as parse_int: "16x", "2.5", "1e3" and
// "" are refused, not truncated) stored in `field`; else `expects`, its
// "{range}" filled in.
template <class Options, class T>
RangedOptionSpec<Options> integer_in(T Options::*field, NumberRange range, const std::string &expects) {
  const std::string why = with_range(expects, range.text());
  return ranged<Options>({true,
                          [=](const std::string &v, Options &o) -> std::string {
                            long n;
                            if (!parse_int(v, LONG_MIN, LONG_MAX, n) || !range.contains(static_cast<double>(n)))
                              return why;
                            o.*field = static_cast<T>(n);
                            return "";
                          }},
                         range.text());
}

// A finite real number in `range` (strict, as parse_float) stored in `field`.
template <class Options, class T>
RangedOptionSpec<Options> real_in(T Options::*field, NumberRange range, const std::string &expects) {
  const std::string why = with_range(expects, range.text());
  return ranged<Options>({true,
                          [=](const std::string &v, Options &o) -> std::string {
                            double x;
                            if (!parse_float(v, range.lo, range.hi, x) || !range.contains(x)) return why;
                            o.*field = static_cast<T>(x);
                            return "";
                          }},
                         range.text());
}

// The same two with the error "expects <what> in LO..HI".
template <class Options, class T>
RangedOptionSpec<Options> integer_option(T Options::*field, long long lo, long long hi, const char *what) {
  return integer_in(field, NumberRange{static_cast<double>(lo), static_cast<double>(hi)},
                    std::string("expects ") + what + " in {range}");
}
template <class Options, class T>
RangedOptionSpec<Options> ranged_number_option(T Options::*field, double lo, double hi, const char *what) {
  return real_in(field, NumberRange{lo, hi}, std::string("expects ") + what + " in {range}");
}

// One of a few words, each storing its value in `field`; else "expects 'a',
// 'b' or 'c'", made from the same words (the help's range: "a|b|c").
template <class Options, class T>
RangedOptionSpec<Options> choice_option(T Options::*field, std::vector<std::pair<std::string, T>> choices) {
  std::string expects = "expects ", range;
  for (size_t i = 0; i < choices.size(); ++i) {
    expects += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + ("'" + choices[i].first + "'");
    range += (i == 0 ? "" : "|") + choices[i].first;
  }
  return ranged<Options>({true,
                          [field, choices, expects](const std::string &v, Options &o) -> std::string {
                            for (const auto &[word, value] : choices)
                              if (v == word) {
                                o.*field = value;
                                return "";
                              }
                            return expects;
                          }},
                         range);
}

// A switch that stores `value` in `field` (--no-downscale: 0).
template <class Options, class T>
OptionSpec<Options> set_option(T Options::*field, typename std::common_type<T>::type value) {
  return {false, [field, value](const std::string &, Options &o) -> std::string {
            o.*field = value;
            return "";
          }};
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
OptionSpec<Options> part_option(Part Options::*part, const OptionSpec<Part> &spec) {
  return {spec.takes_value, [part, inner = spec.handle](const std::string &v, Options &o) { return inner(v, o.*part); }};
}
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

// An error of parse_with_table that calls an option starting with
// `family` unknown (one this build leaves out, as --publish* without
// protobuf-c) reworded to "NAME: why"; other errors stay as they are.
inline void explain_missing_family(std::string &error, const std::string &family, const std::string &why) {
  const std::string unknown = "unknown option '";
  if (error.rfind(unknown + family, 0) != 0 || error.back() != '\'') return;
  error = error.substr(unknown.size(), error.size() - unknown.size() - 1) + ": " + why;
}

}  // namespace mrt::tools
