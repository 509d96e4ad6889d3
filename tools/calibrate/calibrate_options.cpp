#include "calibrate_options.hpp"

#include <algorithm>
#include <cstdio>

#include "option_help.hpp"

namespace mrt::calibrate {
namespace {

using O = CalibrateOptions;
using Row = tools::OptionRow<O>;

// "CxR" inner corners, 2..64 each way (OpenCV's pattern size).
tools::OptionSpec<O> board_option() {
  return {true, [](const std::string& v, O& o) -> std::string {
            int c = 0, r = 0;
            char tail = 0;
            if (std::sscanf(v.c_str(), "%dx%d%c", &c, &r, &tail) != 2 || c < 2 || r < 2 || c > 64 || r > 64)
              return "expects CxR inner corners, 2..64 each (e.g. 9x6)";
            o.board.cols = c;
            o.board.rows = r;
            o.board_given = true;
            return "";
          }};
}

tools::OptionSpec<O> bayer_option() {
  return {true, [](const std::string& v, O& o) -> std::string {
            if (mrt_bayer_parse(v.c_str(), &o.bayer) != MRT_SUCCESS) return "expects GRBG, RGGB, BGGR or GBRG";
            return "";
          }};
}

const char kCommon[] = "both", kIntrinsics[] = "intrinsics", kExtrinsics[] = "extrinsics";

// Each row with the command it belongs to; the table holds them all, so an
// option of the other command is named as such rather than unknown.
struct CommandRow {
  const char* command;
  Row row;
};

std::vector<CommandRow> command_rows() {
  return {
      {kCommon, tools::help_paragraph<O>("Options of both commands:\n")},
      {kCommon, tools::option_row<O>({"--rig"}, "RIG.yaml", "the rig file to read (required)",
                                     tools::text_option(&O::rig_path, "a file name"))},
      {kCommon, tools::option_row<O>({"--camera"}, "ID", "the camera's id in the rig, {range} (required)",
                                     tools::integer_option(&O::camera, 0, 255, "a camera id"))},
      {kCommon, tools::option_row<O>({"--out"}, "FILE", "the rig file to write [--rig]",
                                     tools::text_option(&O::out_path, "a file name"))},
      {kCommon, tools::option_row<O>({"--bayer"}, "P", "the images' Bayer pattern: GRBG, RGGB, BGGR or GBRG [GRBG]",
                                     bayer_option())},
      {kIntrinsics, tools::help_paragraph<O>("\nintrinsics:\n")},
      {kIntrinsics, tools::option_row<O>({"--board"}, "CxR", "the chessboard's inner corners, 2..64 each (required)",
                                         board_option())},
      {kIntrinsics, tools::option_row<O>({"--square-mm"}, "S", "its squares' side in mm, {range} (required)",
                                         tools::noting_given(&O::square_given,
                                                             tools::part_option(&O::board, tools::ranged_number_option(
                                                                 &BoardGeometry::square_mm, 0.1, 10000,
                                                                 "a side in mm"))))},
      {kIntrinsics, tools::option_row<O>({"--fit-k3"}, "", "fit k3 too (else k1 k2 p1 p2)",
                                         tools::flag_option(&O::fit_k3))},
      {kIntrinsics, tools::option_row<O>({"--marker-height-mm"}, "H",
                                         "the marker plane above the floor, {range} (a new rig file)",
                                         tools::ranged_number_option(&O::marker_height_mm, 0, 1e4, "a height in mm"))},
      {kIntrinsics, tools::option_row<O>({"--marker-radius-mm"}, "R", "the markers' ring radius, {range} (a new rig file)",
                                         tools::ranged_number_option(&O::marker_radius_mm, 1, 1000, "a radius in mm"))},
      {kExtrinsics, tools::help_paragraph<O>("\nextrinsics:\n")},
      {kExtrinsics, tools::option_row<O>({"--robots"}, "KNOWN.json", "robots at known field positions",
                                         tools::text_option(&O::robots_path, "a file name"))},
      {kExtrinsics, tools::option_row<O>({"--image"}, "FRAME.pgm", "the frame the robots are found in (with --robots)",
                                         tools::text_option(&O::image_path, "a file name"))},
      {kExtrinsics, tools::option_row<O>({"--device"}, "SPEC", "the device that finds them [pocl]",
                                         tools::text_option(&O::device, "a device spec"))},
      {kExtrinsics, tools::option_row<O>({"--camera-height-mm"}, "H",
                                         "the camera above the floor, {range} [the camera's pose in the rig]",
                                         tools::ranged_number_option(&O::camera_height_mm, 1, 1e6, "a height in mm"))},
      {kExtrinsics, tools::option_row<O>({"--points"}, "POINTS.json", "floor points with their pixels",
                                         tools::text_option(&O::points_path, "a file name"))},
  };
}

std::vector<Row> rows_of(const std::vector<CommandRow>& rows) {
  std::vector<Row> out;
  for (const CommandRow& r : rows) out.push_back(r.row);
  return out;
}

// The command each option belongs to, by every spelling.
const char* command_of(const std::vector<CommandRow>& rows, const std::string& name) {
  for (const CommandRow& r : rows)
    if (std::find(r.row.names.begin(), r.row.names.end(), name) != r.row.names.end()) return r.command;
  return kCommon;
}

tools::ParseOutcome fail(std::string& error, std::string why) {
  error = std::move(why);
  return tools::ParseOutcome::kError;
}

}  // namespace

tools::ParseOutcome parse_calibrate_options(const std::vector<std::string>& args, CalibrateOptions& out,
                                            std::string& error) {
  if (args.empty()) return fail(error, "no command (intrinsics or extrinsics)");
  const std::string& first = args.front();
  if (first == "-h" || first == "--help") return tools::ParseOutcome::kHelp;
  if (first == "--version") return tools::ParseOutcome::kVersion;
  if (first != kIntrinsics && first != kExtrinsics)
    return fail(error, "unknown command '" + first + "' (intrinsics or extrinsics)");
  out.command = first;
  const bool intrinsics = out.command == kIntrinsics;
  const std::vector<CommandRow> rows = command_rows();
  std::vector<std::string> inputs;
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  const tools::ParseOutcome outcome =
      tools::parse_with_table(rest, tools::table_of(rows_of(rows), &O::given), out, inputs, error);
  if (outcome != tools::ParseOutcome::kRun) return outcome;
  for (const std::string& name : out.given) {
    const std::string command = command_of(rows, name);
    if (command != kCommon && command != out.command)
      return fail(error, name + ": not an option of " + out.command);
  }
  if (intrinsics) {
    out.images = inputs;
  } else if (!inputs.empty()) {
    return fail(error, "unexpected argument '" + inputs.front() + "'");
  }
  if (out.rig_path.empty()) return fail(error, "--rig FILE is required");
  if (out.camera < 0) return fail(error, "--camera ID is required");
  if (out.out_path.empty()) out.out_path = out.rig_path;
  if (intrinsics) {
    if (!out.board_given) return fail(error, "--board CxR is required");
    if (!out.square_given) return fail(error, "--square-mm S is required");
    if (out.images.empty()) return fail(error, "no chessboard images given");
  } else {
    if (out.robots_path.empty() == out.points_path.empty())
      return fail(error, "extrinsics needs one of --robots or --points");
    if (!out.robots_path.empty() && out.image_path.empty()) return fail(error, "--robots needs --image FRAME.pgm");
    if (!out.points_path.empty() && !out.image_path.empty())
      return fail(error, "--image goes with --robots, not --points");
  }
  return tools::ParseOutcome::kRun;
}

std::string calibrate_help_text() {
  return "usage: mrt-calibrate intrinsics --rig RIG.yaml --camera ID --board CxR --square-mm S\n"
         "                     [--bayer P] [--fit-k3] [--marker-height-mm H --marker-radius-mm R]\n"
         "                     [--out FILE] IMAGE|FOLDER...\n"
         "       mrt-calibrate extrinsics --rig RIG.yaml --camera ID\n"
         "                     (--robots KNOWN.json --image FRAME.pgm [--bayer P] [--device SPEC]\n"
         "                      [--camera-height-mm H] | --points POINTS.json) [--out FILE]\n"
         "\n"
         "intrinsics: the camera's matrix and distortion (k1 k2 p1 p2, k3 with --fit-k3)\n"
         "  from chessboard images: raw Bayer PGM (demosaiced with --bayer, default GRBG)\n"
         "  or PNG; a FOLDER gives its .pgm and .png files. --board CxR counts the inner\n"
         "  corners. Prints the reprojection RMS and warns where the corners cover the\n"
         "  image poorly. A new rig file needs --marker-height-mm and --marker-radius-mm.\n"
         "extrinsics: the camera's field pose (rvec, tvec; shared/MARKER.md's field frame)\n"
         "  from its intrinsics in the rig and either\n"
         "  --robots: robots standing at known positions, a JSON list [{\"id\": 5, \"x\": mm,\n"
         "    \"y\": mm}, ...] or a truth file with \"field\" per robot; libmrt finds them in\n"
         "    --image by their IDs (ring radius from the intrinsics and the camera height:\n"
         "    --camera-height-mm, else the camera's pose in the rig), their centres on the\n"
         "    marker plane (the rig's marker_height_mm); or\n"
         "  --points: floor points [{\"pixel\": [u, v], \"field\": [x, y(, z)]}, ...] (z = 0).\n"
         "  Prints the residual in px (reprojected) and mm (back-projected onto the plane).\n"
         "The rig file is read from --rig and written to --out (default: --rig), this\n"
         "camera's entry replaced and the others kept.\n"
         "\n" +
         tools::help_with_version_of(rows_of(command_rows())) +
         "\n"
         "Exit status: 0 on success; 2, with one line, on bad input or when a calibration\n"
         "finds too little (too few views, robots or points).\n";
}

}  // namespace mrt::calibrate
