// mrt-clc: builds mrt's kernels offline and writes program binaries that
// mrt_context_create accepts in place of a device spec, each with the record
// (FILE.mrtmeta) that lets the library refuse a binary of other sources or
// for another device. Also writes the record of an .aocx that aoc built, and
// prints the -D values of the streaming FPGA form (docs/fpga.md). With
// --stream it builds the streaming form emulated for PoCL (a binary on which
// mrt_tracker_create runs the streaming pipeline), or records an .aocx with
// the streaming form's sizes.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "api/params.hpp"
#include "cl/device_select.hpp"
#include "cl/kernel_sources.hpp"
#include "cl/program_binary.hpp"
#include "cl/runtime.hpp"
#include "cl/stream_defines.hpp"
#include "clc/clc_options.hpp"
#include "common/tool_exit.hpp"

namespace {

int usage_error(const std::string &why) {
  std::fprintf(stderr, "mrt-clc: error: %s (see mrt-clc --help)\n", why.c_str());
  return 2;
}

mrt::cl::BinaryRecord record_for(cl_device_id device, const std::vector<unsigned char> &binary,
                                 const std::string &options) {
  mrt::cl::BinaryRecord r;
  r.source_hash = mrt::kernels::kSourceHash;
  r.binary_hash = mrt::cl::fnv1a64(binary.data(), binary.size());
  r.identity = mrt::cl::identity_of(device);
  r.options = options;
  return r;
}

}  // namespace

int main(int argc, char **argv) {
  mrt::clc::ClcOptions o;
  std::string error;
  const mrt::tools::ParseOutcome outcome =
      mrt::clc::parse_clc_options(std::vector<std::string>(argv + 1, argv + argc), o, error);
  if (auto status = mrt::tools::exit_before_run(outcome, "mrt-clc", mrt::clc::clc_help_text, error)) return *status;
  const std::string &device = o.device, &out = o.out, &record = o.record;
  const bool list = o.list, stream = o.stream_defines, stream_build = o.stream_build;
  const mrt_params &p = o.params;
  const int streams = o.streams;
  std::string extra = o.define_options();
  try {
    if (stream_build) {
      std::string why;
      if (mrt::validate_params(p, why) != MRT_SUCCESS) return usage_error(why);
      const mrt::detect::DetectionConfig cfg = mrt::detection_config(p);
      // The emulated form for a build here; the channel form's sizes for the
      // record of an .aocx, which aoc built without MRT_STREAM_EMULATE.
      const std::string defs =
          out.empty() ? mrt::cl::stream_defines(cfg, streams) : mrt::cl::emulated_stream_options(cfg, streams);
      extra = extra.empty() ? defs : defs + " " + extra;
    }

    if (list) {
      std::printf("%s", mrt::cl::describe_devices(mrt::cl::list_devices()).c_str());
      return 0;
    }
    if (stream) {
      std::string why;
      if (mrt::validate_params(p, why) != MRT_SUCCESS) return usage_error(why);
      std::printf("%s\n", mrt::cl::stream_defines(mrt::detection_config(p), streams).c_str());
      return 0;
    }
    if (!record.empty()) {
      std::vector<unsigned char> bin;
      if (!mrt::cl::read_file(record, bin) || bin.empty()) {
        std::fprintf(stderr, "mrt-clc: cannot read '%s'\n", record.c_str());
        return 1;
      }
      const mrt::cl::DeviceEntry e = mrt::cl::select_device(device);
      const std::string options =
          mrt::cl::Runtime::program_options(mrt::cl::tuning_for_device(e.device), extra);
      const std::string text = mrt::cl::format_record(record_for(e.device, bin, options));
      mrt::cl::write_file_atomically(mrt::cl::record_path(record), text.data(), text.size());
      std::printf("%s", text.c_str());
      return 0;
    }
    // A real build, not a copy of whatever the program cache holds.
    setenv("MRT_PROGRAM_CACHE", "off", 1);
    auto rt = mrt::cl::Runtime::create(device.c_str(), extra);
    const std::vector<unsigned char> bin = mrt::cl::program_binary(rt->program());
    const mrt::cl::BinaryRecord r = record_for(rt->device(), bin, rt->build_options());
    mrt::cl::save_binary(out, bin, r);
    std::printf("%s: %zu bytes for %s\n%s", out.c_str(), bin.size(), rt->device_name().c_str(),
                mrt::cl::format_record(r).c_str());
    return 0;
  } catch (const std::invalid_argument &e) {
    return usage_error(e.what());
  } catch (const std::exception &e) {
    std::fprintf(stderr, "mrt-clc: %s\n", e.what());
    return 1;
  }
}
