#include "fuse_options.hpp"

#include "field_filter.hpp"

namespace mrt::fuse {
namespace {

using Spec = tools::OptionSpec<FuseOptions>;

Spec target_option(publish::PublishTarget FuseOptions::*field, uint16_t default_port) {
  return {true, [=](const std::string& v, FuseOptions& o) -> std::string {
            if (v.empty()) return "expects ADDR:PORT, ADDR or :PORT";
            std::string error;
            if (!publish::parse_publish_target(v, o.*field, error, default_port)) return error;
            return "";
          }};
}

std::map<std::string, Spec> option_table() {
  std::map<std::string, Spec> t;
  t["--listen"] = target_option(&FuseOptions::listen, 10006);
  t["--interface"] = tools::text_option(&FuseOptions::interface_addr, "an IPv4 address");
  t["--publish-tracked"] = target_option(&FuseOptions::tracked, publish::kTrackedPort);
  t["--no-publish"] = {false, [](const std::string&, FuseOptions& o) -> std::string {
                         o.publish_tracked = false;
                         return "";
                       }};
  t["--json"] = tools::flag_option(&FuseOptions::json);
  t["--match-tolerance-ms"] = tools::number_option(&FuseOptions::match_tolerance_ms, 0.01, 1000, "milliseconds");
  t["--cameras"] = tools::number_option(&FuseOptions::cameras, 1, 64, "a camera count");
  t["--duration"] = tools::number_option(&FuseOptions::duration_s, 0, 1e7, "seconds");
  t["--idle-exit"] = tools::number_option(&FuseOptions::idle_exit_s, 0, 1e7, "seconds");
  t["--merge-radius-mm"] = {true, [](const std::string& v, FuseOptions& o) -> std::string {
                              return tools::number_option(&MergeConfig::merge_radius_mm, 0.1, 10000, "mm")
                                  .handle(v, o.merge);
                            }};
  t["--max-speed"] = {true, [](const std::string& v, FuseOptions& o) -> std::string {
                        return tools::number_option(&mrt_filter_params::max_speed, 1, 1e6, "mm/s").handle(v, o.filter);
                      }};
  t["--coast"] = {true, [](const std::string& v, FuseOptions& o) -> std::string {
                    return tools::number_option(&mrt_filter_params::coast_s, 0.001, 3600, "seconds").handle(v, o.filter);
                  }};
  return t;
}

}  // namespace


tools::ParseOutcome parse_fuse_options(const std::vector<std::string>& args, FuseOptions& out, std::string& error) {
  out.filter = tools::field_filter_defaults();
  std::vector<std::string> inputs;
  const auto outcome = tools::parse_with_table(args, option_table(), out, inputs, error);
  if (outcome == tools::ParseOutcome::kRun && !inputs.empty()) {
    error = "unexpected argument '" + inputs.front() + "' (mrt-fuse takes options only)";
    return tools::ParseOutcome::kError;
  }
  return outcome;
}

std::string fuse_help_text() {
  return "Usage: mrt-fuse [OPTIONS]\n"
         "\n"
         "Listens to SSL-Vision detection packets from any number of hosts (each host's\n"
         "mrt-live publishing its own cameras under distinct camera ids), gathers the\n"
         "cameras' frames of one instant, merges a robot seen by overlapping cameras into\n"
         "one, tracks all robots with libmrt's filter in field mm, and publishes the\n"
         "tracks as SSL TrackerWrapperPackets (metres, m/s).\n"
         "\n"
         "Options:\n"
         "  --listen ADDR:PORT    detection packets to read [224.5.23.2:10006]; a multicast\n"
         "                        group is joined, a unicast address is bound\n"
         "  --interface ADDR      the interface's address to join the group on [any]\n"
         "  --publish-tracked ADDR:PORT  where the tracked packets go [224.5.23.2:10010]\n"
         "  --no-publish          send no tracked packets (with --json)\n"
         "  --json                print each world frame as a JSON line on stdout: its\n"
         "                        cameras' frames, the merged robots and the tracks, in\n"
         "                        field mm and mm/s\n"
         "  --cameras N           cameras of one instant (1..64) [those heard in the last\n"
         "                        second]: a world frame closes as soon as all have reported\n"
         "  --match-tolerance-ms MS  camera frames within MS of a world frame's first are\n"
         "                        of its instant (0.01..1000) [half the measured frame period]\n"
         "  --merge-radius-mm MM  two cameras' robots closer than MM are one (0.1..10000) [25]\n"
         "  --max-speed MM/S      the filter's gate (1..1e6) [2692, i.e. 2.7 m/s]\n"
         "  --coast S             a track unseen this long ends (0.001..3600) [0.5]\n"
         "  --duration S          stop after S seconds (0 = until SIGINT/SIGTERM) [0]\n"
         "  --idle-exit S         stop after S seconds without a packet (0 = never) [0]\n"
         "  -h, --help            this text\n"
         "  --version             the version\n"
         "\n"
         "Exit status: 0 after a clean stop, 1 on a network error, 2 on a bad command line.\n";
}

}  // namespace mrt::fuse
