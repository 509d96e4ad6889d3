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
#include "common/strict_number.hpp"

namespace {

const char kUsage[] =
    "usage: mrt-clc [--device SPEC] [--define NAME=VALUE]... -o FILE\n"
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
    "              [--streams 1|2|4] (defaults as mrt_params_default; trackers on the\n"
    "              binary must use the same width, radius, votes and downscale)\n"
    "       mrt-clc --list\n"
    "         list the OpenCL devices\n";

int usage_error(const std::string &why) {
  std::fprintf(stderr, "mrt-clc: %s\n%s", why.c_str(), kUsage);
  return 2;
}

long int_arg(const std::string &name, const std::string &text, long lo, long hi) {
  long v = 0;
  if (!mrt::tools::parse_int(text, lo, hi, v))
    throw std::invalid_argument(name + " must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

double float_arg(const std::string &name, const std::string &text, double lo, double hi) {
  double v = 0;
  if (!mrt::tools::parse_float(text, lo, hi, v))
    throw std::invalid_argument(name + " must be a number in " + std::to_string(int(lo)) + ".." + std::to_string(int(hi)));
  return v;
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
  std::string device, out, record, extra;
  bool list = false, stream = false, stream_build = false;
  mrt_params p;
  mrt_params_default(&p);
  int streams = 1;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--device") device = value();
      else if (a == "-o") out = value();
      else if (a == "--record") record = value();
      else if (a == "--define") extra += (extra.empty() ? "-D" : " -D") + value();
      else if (a == "--list") list = true;
      else if (a == "--stream-defines") stream = true;
      else if (a == "--stream") stream_build = true;
      else if (a == "--width") p.width = int(int_arg(a, value(), 2, 65534));
      else if (a == "--height") p.height = int(int_arg(a, value(), 2, 65534));
      else if (a == "--radius") p.radius_px = float(float_arg(a, value(), 2, 200));
      else if (a == "--votes") p.votes = int(int_arg(a, value(), 4, 64));
      else if (a == "--downscale") p.downscale = int(int_arg(a, value(), 0, 1));
      else if (a == "--streams") streams = int(int_arg(a, value(), 1, 4));
      else if (a == "-h" || a == "--help") return std::printf("%s", kUsage), 0;
      else return usage_error("unknown argument '" + a + "'");
    }
    if (int(list) + int(stream) + int(!record.empty()) + int(!out.empty()) != 1)
      return usage_error("give exactly one of -o, --record, --stream-defines, --list");
    if (stream_build && out.empty() && record.empty())
      return usage_error("--stream goes with -o FILE (emulated form) or --record FILE (an .aocx)");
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
