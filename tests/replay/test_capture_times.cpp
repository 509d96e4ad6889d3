// The capture times of an mrt-live recording (DIR/frames.jsonl) that
// mrt-replay --track times its frames by.
#include <catch2/catch.hpp>

#include "capture_times.hpp"
#include "replay_test_util.hpp"

using namespace mrt::replay;
using namespace replay_test;

TEST_CASE("capture times: the newest camera's host_ns of each frame, found from DIR/camN", "[replay][capture]") {
  TempDir dir;
  fs::create_directories(dir / "cam0");
  std::string error;
  // No frames.jsonl: not a recording, the caller uses --fps.
  CHECK_FALSE(CaptureTimes::of_inputs({dir / "cam0"}, error));
  CHECK(error.empty());
  write_file(dir / "frames.jsonl",
             "{\"frame\": 0, \"source\": \"000000.pgm\", \"cameras\": [{\"host_ns\": 1000000000}, null, "
             "{\"host_ns\": 1002000000}]}\n"
             "\n"
             "{\"frame\": 1, \"source\": \"000001.pgm\", \"cameras\": [{\"host_ns\": 1035000000}]}\n");
  const auto times = CaptureTimes::of_inputs({dir / "cam0", dir / "cam1"}, error);
  INFO(error);
  REQUIRE(times);
  CHECK(times->size() == 2);
  CHECK(*times->seconds("000000.pgm") == Approx(1.002));
  CHECK(*times->seconds("000001.pgm") == Approx(1.035));
  CHECK_FALSE(times->seconds("000002.pgm"));
  // A file input (a video) is no recording folder.
  write_file(dir / "cam0/x.pgm", "");
  CHECK_FALSE(CaptureTimes::of_inputs({dir / "cam0/x.pgm"}, error));
}

TEST_CASE("capture times: a broken frames.jsonl is an error naming its line", "[replay][capture]") {
  TempDir dir;
  struct Case {
    const char *text, *says;
  } cases[] = {
      {"{\"source\": \"a.pgm\", \"cameras\": [{\"host_ns\": 5}]}\nnot json\n", ":2: not a JSON object"},
      {"{\"cameras\": [{\"host_ns\": 5}]}\n", ":1: no \"source\""},
      {"{\"source\": \"a.pgm\", \"cameras\": [null]}\n", ":1: no camera with a \"host_ns\""},
      {"{\"source\": \"a.pgm\", \"cameras\": [{\"host_ns\": -5}]}\n", ":1: no camera with a \"host_ns\""},
  };
  for (const Case &c : cases) {
    INFO(c.text);
    write_file(dir / "frames.jsonl", c.text);
    std::string error;
    CHECK_FALSE(CaptureTimes::read(dir / "frames.jsonl", error));
    CHECK_THAT(error, Catch::Contains(c.says));
  }
  std::string error;
  CHECK_FALSE(CaptureTimes::read(dir / "missing.jsonl", error));
  CHECK_THAT(error, Catch::Contains("cannot read"));
}
