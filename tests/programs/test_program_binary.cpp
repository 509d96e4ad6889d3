// A program binary written by mrt-clc, given to mrt_context_create in place
// of a device spec: it loads and tracks exactly as a source build does, and
// a binary or record that was changed, or that names other sources, another
// device or another driver, is refused with MRT_INVALID_BINARY and a message
// that says which.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "marker_renderer.hpp"
#include "mrt/mrt.h"
#include "programs_fixture.hpp"

using namespace mrt_test;

namespace {

std::vector<mrt_pose> track(mrt_context *ctx, const mrt::render::RenderedFrame &f, mrt_bayer bayer) {
  const mrt_params p = two_colour_params(f, bayer);
  mrt_tracker *t = nullptr;
  REQUIRE(mrt_tracker_create(ctx, &p, &t) == MRT_SUCCESS);
  Tracker tracker(t, mrt_tracker_destroy);
  std::vector<mrt_pose> poses(256);
  size_t n = 0;
  const mrt_status s =
      mrt_track_frame(t, f.mosaic.data(), f.mosaic.size(), poses.data(), poses.size(), &n, nullptr);
  INFO(mrt_last_error());
  REQUIRE(s == MRT_SUCCESS);
  poses.resize(n);
  return poses;
}

// mrt_context_create on a spec that must be refused as MRT_INVALID_BINARY
// with a message containing `why`.
void require_refused(const std::string &spec, const std::string &why) {
  mrt_context *c = nullptr;
  const mrt_status s = mrt_context_create(spec.c_str(), &c);
  const std::string msg = mrt_last_error();
  INFO(msg);
  CHECK(c == nullptr);
  REQUIRE(s == MRT_INVALID_BINARY);
  CHECK(msg.find(why) != std::string::npos);
  CHECK(msg.find(spec) != std::string::npos);
}

// mrt-clc's binary for PoCL, built once per run (sections rerun the case).
const std::string &pocl_binary() {
  static const std::string path = [] {
    const std::string bin = fresh_dir("binary") + "/mrt-pocl.bin";
    REQUIRE(run_mrt_clc("--device pocl -o '" + bin + "'") == 0);
    return bin;
  }();
  return path;
}

void copy_pair(const std::string &from, const std::string &to) {
  write_bytes(to, read_bytes(from));
  write_text(to + ".mrtmeta", read_text(from + ".mrtmeta"));
}

}  // namespace

TEST_CASE("a binary from mrt-clc tracks like a source build and a changed one is refused", "[binary]") {
  const std::string bin = pocl_binary();
  const std::string dir = bin.substr(0, bin.rfind('/'));
  REQUIRE(exists(bin));
  REQUIRE(exists(bin + ".mrtmeta"));

  mrt::render::LayoutSpec l;
  l.width = 512;
  l.height = 384;
  l.robots = 10;
  l.blue_fraction = 0.3;
  l.seed = 11;
  mrt::render::SceneSpec scene = mrt::render::random_scene(l);
  scene.seed = 11;
  const mrt::render::RenderedFrame frame = mrt::render::render_scene(scene);

  SECTION("same poses as a source build") {
    Context from_binary = open_context(bin);
    Context from_source = open_context("pocl");
    CHECK(std::string(mrt_context_device_name(from_binary.get())) ==
          mrt_context_device_name(from_source.get()));
    const auto a = track(from_binary.get(), frame, scene.bayer);
    const auto b = track(from_source.get(), frame, scene.bayer);
    REQUIRE(b.size() >= 8);
    REQUIRE(a.size() == b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      INFO("pose " << i);
      CHECK(a[i].id == b[i].id);
      CHECK(a[i].color == b[i].color);
      CHECK(a[i].x == b[i].x);
      CHECK(a[i].y == b[i].y);
      CHECK(a[i].heading == b[i].heading);
      CHECK(a[i].confidence == b[i].confidence);
    }
  }

  SECTION("a binary of other kernel sources") {
    const std::string t = dir + "/other-source.bin";
    copy_pair(bin, t);
    write_text(t + ".mrtmeta", with_record_value(read_text(t + ".mrtmeta"), "source_hash", "0x0123456789abcdef"));
    require_refused(t, "other kernel sources");
  }
  SECTION("a binary for another device") {
    const std::string t = dir + "/other-device.bin";
    copy_pair(bin, t);
    write_text(t + ".mrtmeta", with_record_value(read_text(t + ".mrtmeta"), "device", "Stratix 10 GX board"));
    require_refused(t, "not among the devices here");
  }
  SECTION("a binary of another driver version") {
    const std::string t = dir + "/other-driver.bin";
    copy_pair(bin, t);
    write_text(t + ".mrtmeta", with_record_value(read_text(t + ".mrtmeta"), "driver", "0.0-old"));
    require_refused(t, "built with driver '0.0-old'");
  }
  SECTION("a binary changed after mrt-clc wrote it") {
    const std::string t = dir + "/changed.bin";
    copy_pair(bin, t);
    auto bytes = read_bytes(t);
    bytes[bytes.size() / 2] ^= 0x5a;
    write_bytes(t, bytes);
    require_refused(t, "do not match its record");
  }
  SECTION("a binary built with other tuning options") {
    const std::string t = dir + "/other-options.bin";
    copy_pair(bin, t);
    write_text(t + ".mrtmeta", with_record_value(read_text(t + ".mrtmeta"), "options", "-cl-std=CL1.2 -DMRT_PIXEL_VEC=4"));
    require_refused(t, "rebuild it with mrt-clc");
  }
  SECTION("a binary without its record, and a malformed record") {
    const std::string t = dir + "/bare.bin";
    write_bytes(t, read_bytes(bin));
    require_refused(t, "no record");
    write_text(t + ".mrtmeta", "mrt-program-binary 1\nsource_hash 12\n");
    require_refused(t, "bad source_hash");
  }
}

TEST_CASE("mrt-clc records a binary built elsewhere and refuses bad arguments", "[binary]") {
  const std::string dir = fresh_dir("record");
  const std::string bin = dir + "/built-elsewhere.bin";
  REQUIRE(run_mrt_clc("--device pocl -o '" + dir + "/source.bin'") == 0);
  // Stands for an .aocx from aoc: only the record is written by --record.
  write_bytes(bin, read_bytes(dir + "/source.bin"));
  REQUIRE(run_mrt_clc("--record '" + bin + "' --device pocl > /dev/null") == 0);
  CHECK(read_text(bin + ".mrtmeta") == read_text(dir + "/source.bin.mrtmeta"));
  Context ctx = open_context(bin);
  CHECK(ctx != nullptr);

  CHECK(run_mrt_clc("--streams 3 --stream-defines --width 64 --height 64 2> /dev/null") == 2);
  CHECK(run_mrt_clc("-o '" + dir + "/x.bin' --list 2> /dev/null") == 2);
  CHECK(run_mrt_clc("--device no-such-device -o '" + dir + "/x.bin' 2> /dev/null") == 1);
  CHECK_FALSE(exists(dir + "/x.bin"));
}
