#include "mrt_publish_options.hpp"

#include <cstdlib>

#include "option_help.hpp"

namespace mrt::publish {
namespace {

using Row = tools::OptionRow<MrtPublishOptions>;

// A unix time after 1970 and before the year 5000: a capture time, not a
// count of seconds from now.
constexpr double kStartAtMax = 1e11;

std::vector<Row> option_rows() {
  using O = MrtPublishOptions;
  std::vector<Row> rows = {tools::help_paragraph<O>("Options:\n")};
  for (Row& r : publish_option_rows(&O::publish, PublishedKinds::kDetectionsOnly)) rows.push_back(r);
  // arv-camera-test's --frequency: the rate the frames come at.
  rows.push_back(tools::option_row<O>(
      {"--pace", "--frequency"}, "FPS",
      "send one line every 1/FPS s (a recording at its camera rate), FPS in {range}, t_capture the time "
      "each is due, instead of as fast as they come with t_capture the time read",
      tools::ranged_number_option(&O::pace_fps, 0.01, 10000, "frames per second")));
  const std::string start_at_range = "0 < T < " + std::to_string(static_cast<long long>(kStartAtMax));
  tools::RangedOptionSpec<O> start_at;
  start_at.takes_value = true;
  start_at.range = start_at_range;
  start_at.handle = [start_at_range](const std::string& v, O& o) -> std::string {
    char* end = nullptr;
    const double t = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size() || !(t > 0 && t < kStartAtMax))
      return "expects a unix time in seconds, " + start_at_range;
    o.start_at = t;
    return "";
  };
  rows.push_back(tools::option_row<O>({"--start-at"}, "T",
                                      "with --pace: the first line's time, unix seconds, {range} [now]",
                                      start_at));
  return rows;
}

}  // namespace

tools::ParseOutcome parse_mrt_publish_options(const std::vector<std::string>& args, MrtPublishOptions& out,
                                              std::string& error) {
  std::vector<std::string> inputs;
  const tools::ParseOutcome outcome = tools::parse_with_table(args, tools::table_of(option_rows()), out, inputs, error);
  if (outcome != tools::ParseOutcome::kRun) return outcome;
  if (!inputs.empty()) {
    error = "unexpected argument '" + inputs.front() + "' (mrt-publish reads its pose lines on stdin)";
    return tools::ParseOutcome::kError;
  }
  if (out.start_at > 0 && out.pace_fps == 0) {
    error = "--start-at needs --pace";
    return tools::ParseOutcome::kError;
  }
  return outcome;
}

std::string mrt_publish_help_text() {
  return "Usage: mrt-replay [options] INPUT | mrt-publish [options]\n"
         "Reads pose JSON lines (shared/MARKER.md, as mrt-replay and mrt-live print\n"
         "them) on stdin and sends each line's robots as one SSL-Vision packet.\n"
         "t_capture is the time the line was read; frame_number is the line's \"frame\".\n"
         "\n" +
         tools::help_with_version_of(option_rows()) +
         "\n"
         "Without --publish-origin, field (0, 0) is pixel 1024,1024 (the centre of\n"
         "the 2048 x 2048 arena of shared/MARKER.md). Exit status: 0 at the end of\n"
         "the input, 1 on a bad line or a send failure, 2 on a bad command line.\n";
}

}  // namespace mrt::publish
