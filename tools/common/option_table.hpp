// The option tables of the command-line tools: each option name maps to
// whether it takes a value and a handler that stores it or says what it
// expects. The common kinds of option are made here, once for every tool.
#pragma once

#include <functional>
#include <string>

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

}  // namespace mrt::tools
