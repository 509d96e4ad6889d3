// mrt-publish (the replay side of --publish): pose lines in, SSL-Vision
// packets out to 127.0.0.1, decoded by protoc rather than by our own code.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "live_test_util.hpp"
#include "ssl_text.hpp"

using namespace live_test;

TEST_CASE("mrt-publish: pose lines become SSL-Vision packets that protoc decodes", "[publish]") {
  LoopbackReceiver rx(5);
  const int fd = rx.fd;

  TempDir tmp;
  {
    std::ofstream in(tmp / "poses.jsonl");
    in << R"({"frame": 7, "source": "000007.pgm", "robots": [{"id": 5, "x": 1124.5, "y": 1000.25, "heading": 1.5, "confidence": 0.875, "color": "red"}, {"id": 70, "x": 24.0, "y": 2024.0, "heading": -3.0, "confidence": 0.5, "color": "blue"}], "flags": 0, "ms": 1.0})"
       << "\n"
       << R"({"frame": 8, "source": "000008.pgm", "robots": []})" << "\n"
       << R"({"frame": 9, "source": "000009.pgm", "robots": [{"id": -1, "x": 1030.0, "y": 1020.0, "heading": null, "confidence": 0.25, "color": "red"}]})"
       << "\n";
  }
  Child pub({env_or_die("MRT_PUBLISH_BIN"), "--publish",
             rx.target(), "--publish-scale", "4",
             "--publish-camera-id", "3"},
            tmp / "out.txt", tmp / "err.txt", tmp / "poses.jsonl");
  REQUIRE(pub.wait(30) == 0);
  std::vector<uint8_t> buf(65536);
  std::vector<SslFrame> frames;
  for (int i = 0; i < 3; ++i) {
    const ssize_t got = ::recv(fd, buf.data(), buf.size(), 0);
    REQUIRE(got > 0);
    frames.push_back(decode_with_protoc({buf.begin(), buf.begin() + got}, tmp / "pkt.bin"));
  }

  const SslFrame& f = frames[0];
  CHECK(f.frame_number == 7);
  CHECK(f.camera_id == 3);
  CHECK(f.t_capture > 1.5e9);  // seconds since 1970, like SSL-Vision's
  CHECK(f.t_sent >= f.t_capture);
  REQUIRE(f.robots.size() == 2);
  const SslRobot& yellow = f.robots[0];
  CHECK(yellow.team == "robots_yellow");
  CHECK(yellow.robot_id == 5);
  CHECK(yellow.confidence == Approx(0.875));
  CHECK(yellow.x == Approx(402.0));   // (1124.5 - 1024) * 4
  CHECK(yellow.y == Approx(95.0));    // -(1000.25 - 1024) * 4: field y is up
  CHECK(yellow.orientation == Approx(-1.5));
  CHECK(yellow.pixel_x == Approx(1124.5));
  CHECK(yellow.pixel_y == Approx(1000.25));
  const SslRobot& blue = f.robots[1];
  CHECK(blue.team == "robots_blue");
  CHECK(blue.robot_id == 6);  // 70 = blue ring, barcode 6
  CHECK(blue.x == Approx(-4000.0));
  CHECK(blue.y == Approx(-4000.0));
  CHECK(frames[1].frame_number == 8);
  CHECK(frames[1].robots.empty());
  // A robot whose ID and heading were not read goes out without either
  // (both optional in SSL-Vision's proto), not as robot_id 4294967295 and
  // orientation 0.
  CHECK(frames[2].frame_number == 9);
  REQUIRE(frames[2].robots.size() == 1);
  const SslRobot& unread = frames[2].robots[0];
  CHECK_FALSE(unread.has_robot_id);
  CHECK_FALSE(unread.has_orientation);
  CHECK(unread.x == Approx(24.0));   // (1030 - 1024) * 4
  CHECK(unread.y == Approx(16.0));   // -(1020 - 1024) * 4
}

TEST_CASE("mrt-publish: a line that is not a pose line stops it with the line number",
          "[publish]") {
  TempDir tmp;
  {
    std::ofstream in(tmp / "bad.jsonl");
    in << R"({"frame": 0, "robots": []})" << "\n" << "not json\n";
  }
  Child pub({env_or_die("MRT_PUBLISH_BIN"), "--publish", "127.0.0.1:9"}, tmp / "out.txt",
            tmp / "err.txt", tmp / "bad.jsonl");
  CHECK(pub.wait(30) == 1);
  CHECK_THAT(read_text(tmp / "err.txt"), Catch::Contains("stdin line 2"));
}

TEST_CASE("mrt-replay --publish: one SSL-Vision packet per frame, with the printed poses",
          "[publish][replay]") {
  // Four 1024 x 1024 frames send four packets of about 16 robots each:
  // well inside the default socket buffer, so none is lost before recv.
  LoopbackReceiver rx(30);
  const int fd = rx.fd;

  TempDir tmp;
  const std::string data = std::string(env_or_die("MRT_TESTDATA")) + "/small16";
  Child replay({env_or_die("MRT_REPLAY_BIN"), "--quiet", "--publish",
                rx.target(), "--publish-scale", "2", data},
               tmp / "out.jsonl", tmp / "err.txt");
  REQUIRE(replay.wait(120) == 0);
  const std::vector<nlohmann::json> lines = json_lines(tmp / "out.jsonl");
  REQUIRE(lines.size() == 4);
  std::vector<uint8_t> buf(65536);
  for (int i = 0; i < 4; ++i) {
    const ssize_t got = ::recv(fd, buf.data(), buf.size(), 0);
    REQUIRE(got > 0);
    const SslFrame f = decode_with_protoc({buf.begin(), buf.begin() + got}, tmp / "pkt.bin");
    CHECK(f.frame_number == uint32_t(i));
    const auto& robots = lines[size_t(i)]["robots"];
    REQUIRE(f.robots.size() == robots.size());
    REQUIRE(!robots.empty());
    // The packet's first robot is the line's first: same id, pixel position
    // and millimetres about the arena centre (512, 512).
    CHECK(f.robots[0].robot_id == robots[0]["id"].get<int>() % 64);
    CHECK(f.robots[0].pixel_x == Approx(robots[0]["x"].get<double>()).margin(1e-3));
    CHECK(f.robots[0].x == Approx((robots[0]["x"].get<double>() - 512) * 2).margin(1e-2));
    CHECK(f.robots[0].y == Approx(-(robots[0]["y"].get<double>() - 512) * 2).margin(1e-2));
  }
}

namespace {

// The numbers protoc printed after each "key: " in its text form, in order.
std::vector<double> values_of(const std::string& text, const std::string& key) {
  std::vector<double> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const size_t b = line.find_first_not_of(' ');
    if (b != std::string::npos && line.compare(b, key.size() + 2, key + ": ") == 0)
      out.push_back(std::strtod(line.c_str() + b + key.size() + 2, nullptr));
  }
  return out;
}

}  // namespace

TEST_CASE("mrt-replay --publish-tracked: one TrackerWrapperPacket per frame, with the printed tracks",
          "[publish][replay]") {
  LoopbackReceiver rx(30);
  TempDir tmp;
  const std::string data = std::string(env_or_die("MRT_TESTDATA")) + "/seq16";
  // 3.846 mm per px: the 10 cm marker of R = 13 px.
  Child replay({env_or_die("MRT_REPLAY_BIN"), "--quiet", "--track", "--radius", "13", "--publish-tracked",
                rx.target(), "--publish-scale", "3.846", data},
               tmp / "out.jsonl", tmp / "err.txt");
  INFO(read_text(tmp / "err.txt"));
  REQUIRE(replay.wait(120) == 0);
  const std::vector<nlohmann::json> lines = json_lines(tmp / "out.jsonl");
  REQUIRE(lines.size() == 30);
  std::vector<uint8_t> buf(65536);
  std::string uuid;
  for (size_t i = 0; i < lines.size(); ++i) {
    INFO("frame " << i);
    const ssize_t got = ::recv(rx.fd, buf.data(), buf.size(), 0);
    REQUIRE(got > 0);
    const std::string text = decode_tracked_with_protoc({buf.begin(), buf.begin() + got}, tmp / "pkt.bin");
    CHECK(text.find("source_name: \"mrt\"") != std::string::npos);
    const size_t u = text.find("uuid: \"");
    REQUIRE(u != std::string::npos);
    const std::string this_uuid = text.substr(u + 7, 36);
    if (uuid.empty()) uuid = this_uuid;
    CHECK(this_uuid == uuid);  // one source, one UUID for the run
    REQUIRE(values_of(text, "frame_number") == std::vector<double>{double(i)});
    // Tracks with an ID and a heading, in the line's order (the format
    // requires both).
    std::vector<nlohmann::json> sent;
    for (const auto& t : lines[i]["tracks"])
      if (t["id"].get<int>() >= 0 && !t["heading"].is_null()) sent.push_back(t);
    REQUIRE(!sent.empty());
    const std::vector<double> ids = values_of(text, "id"), xs = values_of(text, "x"), ys = values_of(text, "y");
    REQUIRE(ids.size() == sent.size());
    // x, y come in pairs: pos then vel, per robot. Metres about the arena
    // centre (384, 384), y up.
    REQUIRE(xs.size() == 2 * sent.size());
    const double m = 3.846e-3;
    CHECK(ids[0] == sent[0]["id"].get<int>() % 64);
    CHECK(xs[0] == Approx((sent[0]["x"].get<double>() - 384) * m).margin(1e-5));
    CHECK(ys[0] == Approx(-(sent[0]["y"].get<double>() - 384) * m).margin(1e-5));
    CHECK(xs[1] == Approx(sent[0]["vx"].get<double>() * m).margin(1e-4));
    CHECK(ys[1] == Approx(-sent[0]["vy"].get<double>() * m).margin(1e-4));
  }
}

TEST_CASE("mrt-replay --publish-tracked needs --track", "[publish][replay]") {
  TempDir tmp;
  Child replay({env_or_die("MRT_REPLAY_BIN"), "--publish-tracked", "127.0.0.1:9", "x"}, tmp / "out.jsonl",
               tmp / "err.txt");
  CHECK(replay.wait(30) == 2);
  CHECK(read_text(tmp / "err.txt").find("--publish-tracked needs --track") != std::string::npos);
}

TEST_CASE("mrt-replay --calibration --publish: one packet per camera at field poses, and the rig's geometry",
          "[publish][replay][field]") {
  LoopbackReceiver rx(30);
  TempDir tmp;
  const std::string rig4 = std::string(env_or_die("MRT_TESTDATA")) + "/rig4";
  Child replay({env_or_die("MRT_REPLAY_BIN"), "--quiet", "--publish", rx.target(), "--calibration",
                rig4 + "/rig.yaml", "--tiles", rig4 + "/cam0", rig4 + "/cam1", rig4 + "/cam2", rig4 + "/cam3"},
               tmp / "out.jsonl", tmp / "err.txt");
  REQUIRE(replay.wait(120) == 0);
  const std::vector<nlohmann::json> lines = json_lines(tmp / "out.jsonl");
  REQUIRE(lines.size() == 2);
  // Each frame: its four cameras' packets, each robot in the one of the
  // camera it is reported from; the geometry packet before the first.
  std::vector<uint8_t> buf(65536);
  int geometry = 0;
  std::vector<std::vector<SslFrame>> per_frame(2);
  for (int got_packets = 0; got_packets < 8;) {
    const ssize_t got = ::recv(rx.fd, buf.data(), buf.size(), 0);
    REQUIRE(got > 0);
    const std::vector<uint8_t> packet(buf.begin(), buf.begin() + got);
    const std::string text = decode_wrapper_text_with_protoc(packet, tmp / "pkt.bin");
    if (text.find("geometry {") != std::string::npos) {
      CHECK(got_packets == 0);  // before the first detection
      CHECK(text.find("calib {") != std::string::npos);
      ++geometry;
      continue;
    }
    const SslFrame f = decode_with_protoc(packet, tmp / "pkt.bin");
    REQUIRE(f.frame_number < 2);
    per_frame[f.frame_number].push_back(f);
    ++got_packets;
  }
  CHECK(geometry >= 1);
  for (size_t i = 0; i < 2; ++i) {
    REQUIRE(per_frame[i].size() == 4);
    const auto& robots = lines[i]["robots"];
    size_t sent = 0;
    for (const SslFrame& f : per_frame[i]) {
      for (const SslRobot& r : f.robots) {
        ++sent;
        // The line's robot at that field position, reported from this camera.
        bool found = false;
        for (const auto& l : robots) {
          if (l["id"].get<int>() % 64 != r.robot_id) continue;
          if (std::fabs(l["field"]["x"].get<double>() - r.x) > 0.01 || std::fabs(l["field"]["y"].get<double>() - r.y) > 0.01)
            continue;
          found = true;
          CHECK(l["camera"].get<int>() == f.camera_id);
          CHECK(r.pixel_x == Approx(l["x"].get<double>()).margin(1e-3));
          CHECK(r.orientation == Approx(l["field"]["heading"].get<double>()).margin(1e-3));
        }
        CHECK(found);
      }
    }
    CHECK(sent == robots.size());  // each robot once over the four packets
  }
}
