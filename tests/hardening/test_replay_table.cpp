// The built mrt-replay on every broken input, one row per case: the exit
// status, one "mrt-replay: error:" line naming the culprit, nothing on
// stdout, no output file left behind, and no hang (each run is under
// timeout(1), which would exit 124).
#include <catch2/catch.hpp>
#include <opencv2/core.hpp>

#include <functional>

#include "bad_files.hpp"
#include "replay/replay_test_util.hpp"

using namespace replay_test;
using hardening::pgm;

namespace {

RunResult run_bounded(const std::vector<std::string>& args) {
  std::vector<std::string> full = {"--device", test_device()};
  full.insert(full.end(), args.begin(), args.end());
  const char* bin = std::getenv("MRT_REPLAY_BIN");
  RunResult r;
  if (!bin) return r;
  TempDir io;
  std::string cmd = "timeout -k 5 120 " + shell_quote(bin);
  for (const std::string& a : full) cmd += " " + shell_quote(a);
  cmd += " >" + shell_quote(io / "out") + " 2>" + shell_quote(io / "err") + " </dev/null";
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(io / "out");
  r.err = read_file(io / "err");
  return r;
}

// The frame of shared/testdata that every "good first frame" row starts with.
std::string good_frame() { return read_file(testdata("small16/000000.pgm")); }

struct Row {
  const char* name;
  // Makes the inputs under the folder and returns the arguments after them.
  std::function<std::vector<std::string>(const TempDir&)> setup;
  int exit_code;
  const char* message_part;
};

std::vector<std::string> folder_with(const TempDir& d, const std::vector<std::pair<std::string, std::string>>& files) {
  fs::create_directories(d / "in");
  for (const auto& f : files) write_file(d / ("in/" + f.first), f.second);
  return {d / "in"};
}

}  // namespace

TEST_CASE("mrt-replay: one row per broken input", "[hardening][replay]") {
  REQUIRE(std::getenv("MRT_REPLAY_BIN"));
  const std::string png16 = hardening::png_of(cv::Mat(64, 64, CV_16UC1, cv::Scalar(900)));
  cv::Mat noise(64, 64, CV_8UC1);
  cv::randu(noise, 0, 255);
  const std::string png8 = hardening::png_of(noise);
  const Row rows[] = {
      {"empty PGM", [](const TempDir& d) { return folder_with(d, {{"000000.pgm", ""}}); }, 1, "000000.pgm"},
      {"truncated PGM",
       [](const TempDir& d) { return folder_with(d, {{"000000.pgm", good_frame().substr(0, 5000)}}); }, 1,
       "truncated"},
      {"garbage PGM", [](const TempDir& d) { return folder_with(d, {{"a.pgm", std::string(999, '\x7f')}}); }, 1,
       "no 'P5' magic"},
      {"16-bit PGM", [](const TempDir& d) { return folder_with(d, {{"a.pgm", pgm(64, 64, 65535, 8192)}}); }, 1,
       "16-bit"},
      {"huge-header PGM", [](const TempDir& d) { return folder_with(d, {{"a.pgm", pgm(32768, 32768, 255, 64)}}); },
       1, "truncated"},
      {"negative-size PGM", [](const TempDir& d) { return folder_with(d, {{"a.pgm", "P5\n-4 4\n255\n"}}); }, 1,
       "plain positive"},
      {"odd-sized PGM", [](const TempDir& d) { return folder_with(d, {{"a.pgm", pgm(65, 64, 255, 65 * 64)}}); }, 1,
       "even"},
      {"PGM over the tracker's limit",
       [](const TempDir& d) { return folder_with(d, {{"a.pgm", pgm(20000, 2, 255, 40000)}}); }, 1, "16384"},
      {"empty PNG", [](const TempDir& d) { return folder_with(d, {{"a.png", ""}}); }, 1, "a.png"},
      {"garbage PNG", [](const TempDir& d) { return folder_with(d, {{"a.png", std::string(999, 'Z')}}); }, 1,
       "not a readable PNG"},
      {"truncated PNG", [&](const TempDir& d) { return folder_with(d, {{"a.png", png8.substr(0, png8.size() / 2)}}); }, 1,
       "truncated"},
      {"16-bit PNG", [&](const TempDir& d) { return folder_with(d, {{"a.png", png16}}); }, 1, "8-bit single-channel"},
      {"huge-header PNG",
       [](const TempDir& d) { return folder_with(d, {{"a.png", hardening::png_claiming(32768, 32768)}}); }, 1,
       "too little image data"},
      {"negative-size PNG",
       [](const TempDir& d) { return folder_with(d, {{"a.png", hardening::png_claiming(0xfffffff0u, 64)}}); }, 1,
       "is outside"},
      {"bad second frame after a good one",
       [](const TempDir& d) {
         return folder_with(d, {{"000000.pgm", good_frame()}, {"000001.pgm", good_frame().substr(0, 9000)}});
       },
       1, "000001.pgm"},
      {"unreadable video",
       [](const TempDir& d) {
         write_file(d / "session.mkv", std::string(50000, '\x21'));
         return std::vector<std::string>{d / "session.mkv"};
       },
       1, "session.mkv"},
      {"folder with no frames", [](const TempDir& d) { return folder_with(d, {{"notes.txt", "x"}}); }, 1,
       "no .pgm or .png frames"},
      {"truth that does not parse",
       [](const TempDir& d) {
         fs::create_directories(d / "truth");
         write_file(d / "truth/000000.json", "{\"width\": 1024, \"robots\": [");
         auto in = folder_with(d, {{"000000.pgm", good_frame()}});
         in.insert(in.begin(), {"--truth", d / "truth", "--truth-json", d / "score.json"});
         return in;
       },
       1, "000000.json"},
      {"truth folder that is a file",
       [](const TempDir& d) {
         write_file(d / "truth", "x");
         auto in = folder_with(d, {{"000000.pgm", good_frame()}});
         in.insert(in.begin(), {"--truth", d / "truth"});
         return in;
       },
       1, "--truth needs a folder"},
      {"tiles of different sizes",
       [](const TempDir& d) {
         for (int c = 0; c < 4; ++c) {
           fs::create_directories(d / ("c" + std::to_string(c)));
           write_file(d / ("c" + std::to_string(c) + "/000000.pgm"), pgm(c == 3 ? 66 : 64, 64, 255, 66 * 64));
         }
         return std::vector<std::string>{"--tiles", d / "c0", d / "c1", d / "c2", d / "c3"};
       },
       1, "camera 3"},
      {"option value NaN", [](const TempDir& d) { return std::vector<std::string>{"--radius", "nan", d / "in"}; }, 2,
       "--radius"},
      {"option value huge",
       [](const TempDir& d) { return std::vector<std::string>{"--threads", "99999999999999999999", d / "in"}; }, 2,
       "--threads"},
  };
  for (const Row& row : rows) {
    INFO("row: " << row.name);
    TempDir d;
    std::vector<std::string> args = row.setup(d);
    const std::string output = d / "poses.json";
    // --quiet: a slow (sanitized) run would otherwise add progress lines.
    args.insert(args.begin(), {"--quiet", "--output", output});
    RunResult r = run_bounded(args);
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == row.exit_code);
    CHECK(r.out.empty());
    CHECK(lines_of(r.err).size() == 1);
    CHECK_THAT(r.err, Catch::StartsWith("mrt-replay: error: ") && Catch::Contains(row.message_part));
    // No pose file, and no temporary one that could be taken for it.
    CHECK_FALSE(fs::exists(output));
    for (const auto& e : fs::directory_iterator(d.str()))
      CHECK(e.path().filename().string().find("poses") == std::string::npos);
    CHECK_FALSE(fs::exists(d / "score.json"));
  }
}
