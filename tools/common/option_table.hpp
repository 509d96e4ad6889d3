// The option tables of the command-line tools: each option name maps to
// whether it takes a value and a handler that stores it or says what it
// expects. The common kinds of option are made here, once for every tool.
#pragma once

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <optional>
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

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

// ---------------------------------------------------------------------------
// Documented options: one list per tool gives both the table that
// parse_with_table reads and the --help text, so a spelling, its check and
// its help line cannot drift apart.
// ---------------------------------------------------------------------------

namespace mrt::tools {

// "%.15g": 100000000 rather than 1e+08, 0.1 rather than 0.100000.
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

// `text` with every "{range}" replaced by `range`.
inline std::string with_range(std::string text, const std::string &range) {
  static const std::string kPlaceholder = "{range}";
  for (size_t at = text.find(kPlaceholder); at != std::string::npos;
       at = text.find(kPlaceholder, at + range.size()))
    text.replace(at, kPlaceholder.size(), range);
  return text;
}

// A spec together with the range it checks, for the help line.
template <class Options>
struct RangedSpec {
  OptionSpec<Options> spec;
  std::string range;  // "" when the option takes no number
};

// A whole number in `range` (strict, as parse_int: "16x", "1e3" and "" are
// refused) stored in `field`; else `expects`, its "{range}" filled in.
template <class Options, class T>
RangedSpec<Options> integer_in(T Options::*field, NumberRange range, const std::string &expects) {
  const std::string why = with_range(expects, range.text());
  return {{true,
           [=](const std::string &v, Options &o) -> std::string {
             long n;
             if (!parse_int(v, LONG_MIN, LONG_MAX, n) || !range.contains(static_cast<double>(n)))
               return why;
             o.*field = static_cast<T>(n);
             return "";
           }},
          range.text()};
}

// A finite real number in `range` (strict, as parse_float) stored in `field`.
template <class Options, class T>
RangedSpec<Options> real_in(T Options::*field, NumberRange range, const std::string &expects) {
  const std::string why = with_range(expects, range.text());
  return {{true,
           [=](const std::string &v, Options &o) -> std::string {
             double x;
             if (!parse_float(v, range.lo, range.hi, x) || !range.contains(x)) return why;
             o.*field = static_cast<T>(x);
             return "";
           }},
          range.text()};
}

// One of a few words, each storing its value in `field`; else "expects 'a',
// 'b' or 'c'", made from the same words.
template <class Options, class T>
OptionSpec<Options> choice_option(T Options::*field, std::vector<std::pair<std::string, T>> choices) {
  std::string expects = "expects ";
  for (size_t i = 0; i < choices.size(); ++i)
    expects += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + ("'" + choices[i].first + "'");
  return {true, [field, choices, expects](const std::string &v, Options &o) -> std::string {
            for (const auto &[word, value] : choices)
              if (v == word) {
                o.*field = value;
                return "";
              }
            return expects;
          }};
}

// A switch that stores `value` in `field` (--no-downscale: 0).
template <class Options, class T>
OptionSpec<Options> set_option(T Options::*field, typename std::common_type<T>::type value) {
  return {false, [field, value](const std::string &, Options &o) -> std::string {
            o.*field = value;
            return "";
          }};
}

// `spec`, written for a part of the options (an Inner held in `member`),
// made to work on the whole Outer.
template <class Outer, class Inner>
OptionSpec<Outer> nested_spec(Inner Outer::*member, OptionSpec<Inner> spec) {
  return {spec.takes_value, [member, handle = std::move(spec.handle)](const std::string &v, Outer &o) {
            return handle(v, o.*member);
          }};
}

// The same for a spec that checks a range.
template <class Outer, class Inner>
RangedSpec<Outer> nested_spec(Inner Outer::*member, RangedSpec<Inner> ranged) {
  return {nested_spec(member, std::move(ranged.spec)), std::move(ranged.range)};
}

// An error of parse_with_table that calls an option starting with
// `family` unknown (one this build leaves out, as --publish* without
// protobuf-c) reworded to "NAME: why"; other errors stay as they are.
inline void explain_missing_family(std::string &error, const std::string &family, const std::string &why) {
  const std::string unknown = "unknown option '";
  if (error.rfind(unknown + family, 0) != 0 || error.back() != '\'') return;
  error = error.substr(unknown.size(), error.size() - unknown.size() - 1) + ": " + why;
}

// One option as the help lists it.
template <class Options>
struct HelpedOption {
  std::string name;        // "--radius"
  std::string value_name;  // "R"; "" for a switch
  // Lines separated by '\n'; "{range}" stands for `range`. "" keeps the
  // option out of the listing (a text block describes it, as --publish*).
  std::string help;
  OptionSpec<Options> spec;
  std::string range;                 // what the spec accepts, from the numbers it checks
  std::vector<std::string> aliases;  // other spellings, the same handler (listed as "also")
};

// The options of a tool, in the order --help lists them, with section
// headings and free text between them.
template <class Options>
class OptionList {
 public:
  // Help text printed as it is (a section heading, a note, another unit's
  // help block).
  void text(std::string block) { items_.push_back({std::move(block), {}}); }

  void add(HelpedOption<Options> option) {
    Item item;
    item.option = std::move(option);
    items_.push_back(std::move(item));
  }
  void add(std::string name, std::string value_name, OptionSpec<Options> spec, std::string help,
           std::vector<std::string> aliases = {}) {
    add({std::move(name), std::move(value_name), std::move(help), std::move(spec), "", std::move(aliases)});
  }
  void add(std::string name, std::string value_name, RangedSpec<Options> ranged, std::string help,
           std::vector<std::string> aliases = {}) {
    add({std::move(name), std::move(value_name), std::move(help), std::move(ranged.spec),
         std::move(ranged.range), std::move(aliases)});
  }
  // A switch.
  void add_switch(std::string name, OptionSpec<Options> spec, std::string help) {
    add({std::move(name), "", std::move(help), std::move(spec), "", {}});
  }

  // Every option of `part` (a list written for the Inner held in `member`),
  // in its order, texts included.
  template <class Inner>
  void add_nested(Inner Options::*member, const OptionList<Inner> &part) {
    for (const auto &item : part.items()) {
      if (!item.option) {
        text(item.block);
        continue;
      }
      const HelpedOption<Inner> &o = *item.option;
      add({o.name, o.value_name, o.help, nested_spec(member, o.spec), o.range, o.aliases});
    }
  }

  // The table for parse_with_table: every name and alias.
  std::map<std::string, OptionSpec<Options>> table() const {
    std::map<std::string, OptionSpec<Options>> t;
    for (const auto &item : items_)
      if (item.option) {
        t[item.option->name] = item.option->spec;
        for (const auto &alias : item.option->aliases) t[alias] = item.option->spec;
      }
    return t;
  }

  // The listing: "  --name VALUE" then its help from column 24 (or two
  // spaces on when the name is longer), later lines indented to 24, the
  // range where the help says "{range}".
  std::string help_text() const {
    constexpr size_t kHelpColumn = 24;
    std::string out;
    for (const auto &item : items_) {
      if (!item.option) {
        out += item.block;
        continue;
      }
      const HelpedOption<Options> &o = *item.option;
      if (o.help.empty()) continue;
      std::string help = with_range(o.help, o.range);
      if (!o.aliases.empty()) {
        help += "\n(also";
        for (const auto &alias : o.aliases) help += " " + alias;
        help += ")";
      }
      std::string head = "  " + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
      head += head.size() + 1 < kHelpColumn ? std::string(kHelpColumn - head.size(), ' ') : "  ";
      out += head;
      size_t start = 0;
      for (size_t nl = help.find('\n'); ; nl = help.find('\n', start)) {
        out += help.substr(start, nl == std::string::npos ? std::string::npos : nl - start) + "\n";
        if (nl == std::string::npos) break;
        start = nl + 1;
        out += std::string(kHelpColumn, ' ');
      }
    }
    return out;
  }

  struct Item {
    std::string block;                            // when !option
    std::optional<HelpedOption<Options>> option;
  };
  const std::vector<Item> &items() const { return items_; }

 private:
  std::vector<Item> items_;
};

}  // namespace mrt::tools
