#include "clc_options.hpp"

#include "option_help.hpp"

namespace mrt::clc {
namespace {

using Row = tools::OptionRow<ClcOptions>;

template <class T>
tools::RangedOptionSpec<ClcOptions> size_option(T mrt_params::*field, long long lo, long long hi,
                                                const char* what) {
  return tools::part_option(&ClcOptions::params, tools::integer_option(field, lo, hi, what));
}

std::vector<Row> option_rows() {
  using O = ClcOptions;
  return {
      tools::help_paragraph<O>("Options:\n"),
      tools::option_row<O>({"--device"}, "SPEC", "the device, as mrt_context_create picks it [the library's choice]",
                           tools::text_option(&O::device, "a device spec")),
      tools::option_row<O>({"-o"}, "FILE", "write the program binary FILE and its record FILE.mrtmeta",
                           tools::text_option(&O::out, "a file name")),
      tools::option_row<O>({"--record"}, "FILE", "write FILE.mrtmeta for a binary built elsewhere",
                           tools::text_option(&O::record, "a file name")),
      tools::option_row<O>({"--define"}, "NAME=VALUE", "an extra -D build option; repeatable",
                           tools::repeated_text_option(&O::defines, "NAME=VALUE")),
      tools::option_row<O>({"--list"}, "", "list the OpenCL devices", tools::flag_option(&O::list)),
      tools::option_row<O>({"--stream-defines"}, "", "print the streaming form's -D values for aoc",
                           tools::flag_option(&O::stream_defines)),
      tools::option_row<O>({"--stream"}, "", "the streaming form (with -o: emulated over buffers; with --record: an .aocx)",
                           tools::flag_option(&O::stream_build)),
      tools::help_paragraph<O>("Sizes (defaults as mrt_params_default):\n"),
      tools::option_row<O>({"--width"}, "W", "frame width in px, {range}",
                           size_option(&mrt_params::width, 2, 65534, "a width in px")),
      tools::option_row<O>({"--height"}, "H", "frame height in px, {range}",
                           size_option(&mrt_params::height, 2, 65534, "a height in px")),
      tools::option_row<O>({"--radius"}, "R", "marker ring radius in px, {range}",
                           tools::part_option(&O::params, tools::ranged_number_option(&mrt_params::radius_px, 2, 200,
                                                                                      "a radius in px"))),
      tools::option_row<O>({"--votes"}, "N", "circle votes, {range}",
                           tools::part_option(&O::params, tools::choice_option<mrt_params, int>(
                                                              &mrt_params::votes, {{"16", 16}, {"32", 32}}))),
      tools::option_row<O>({"--downscale"}, "D", "2x downscale off or on, {range}",
                           tools::part_option(&O::params, tools::choice_option<mrt_params, int>(
                                                              &mrt_params::downscale, {{"0", 0}, {"1", 1}}))),
      tools::option_row<O>({"--streams"}, "S", "parallel pixel streams, {range}",
                           tools::choice_option<O, int>(&O::streams, {{"1", 1}, {"2", 2}, {"4", 4}})),
  };
}

}  // namespace

std::string ClcOptions::define_options() const {
  std::string text;
  for (const std::string& d : defines) text += (text.empty() ? "-D" : " -D") + d;
  return text;
}

tools::ParseOutcome parse_clc_options(const std::vector<std::string>& args, ClcOptions& out, std::string& error) {
  mrt_params_default(&out.params);
  std::vector<std::string> inputs;
  const tools::ParseOutcome outcome = tools::parse_with_table(args, tools::table_of(option_rows()), out, inputs, error);
  if (outcome != tools::ParseOutcome::kRun) return outcome;
  if (!inputs.empty()) {
    error = "unknown argument '" + inputs.front() + "'";
    return tools::ParseOutcome::kError;
  }
  if (int(out.list) + int(out.stream_defines) + int(!out.record.empty()) + int(!out.out.empty()) != 1) {
    error = "give exactly one of -o, --record, --stream-defines, --list";
    return tools::ParseOutcome::kError;
  }
  if (out.stream_build && out.out.empty() && out.record.empty()) {
    error = "--stream goes with -o FILE (emulated form) or --record FILE (an .aocx)";
    return tools::ParseOutcome::kError;
  }
  return outcome;
}

std::string clc_help_text() {
  return "usage: mrt-clc [--device SPEC] [--define NAME=VALUE]... -o FILE\n"
         "         build the kernels for SPEC (as mrt_context_create picks it) and write\n"
         "         the program binary FILE and its record FILE.mrtmeta\n"
         "       mrt-clc --record FILE [--device SPEC] [--define NAME=VALUE]...\n"
         "         write FILE.mrtmeta for a binary built elsewhere (an .aocx from aoc),\n"
         "         naming SPEC's device and driver and these sources\n"
         "       mrt-clc --stream-defines SIZES\n"
         "         print the -D values of the streaming (FPGA) form for aoc\n"
         "       mrt-clc --stream SIZES [--device SPEC] -o FILE\n"
         "         build the streaming form emulated over buffers (-DMRT_STREAM_EMULATE=1,\n"
         "         for PoCL): a tracker on this binary runs the streaming pipeline\n"
         "       mrt-clc --stream SIZES --record FILE.aocx [--device SPEC]\n"
         "         write the record of an .aocx that aoc built with --stream-defines SIZES\n"
         "       SIZES: --width W --height H [--radius R] [--votes 16|32] [--downscale 0|1]\n"
         "              [--streams 1|2|4] (trackers on the binary must use the same width,\n"
         "              radius, votes and downscale)\n"
         "       mrt-clc --list\n"
         "         list the OpenCL devices\n"
         "\n" +
         tools::help_with_version_of(option_rows()) +
         "\n"
         "Exit status: 0 on success, 1 when a build or a file failed, 2 on a bad command line.\n";
}

}  // namespace mrt::clc
