// The option tables of the command-line tools: each option name maps to
// whether it takes a value and a handler that stores it or says what it
// expects. The common kinds of option are made here, once for every tool.
#pragma once

#include <cstdlib>
#include <functional>
#include <map>
#include <string>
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
