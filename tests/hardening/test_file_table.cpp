// Every image file the tools read, broken in every way the issue names: one
// row per case, each with one clear message, in bounded time and memory.
#include <chrono>
#include <string>

#include <catch2/catch.hpp>

#include "bad_files.hpp"
#include "common/pgm_io.hpp"
#include "frame_source.hpp"
#include "hardening_util.hpp"
#include "replay/replay_test_util.hpp"

using namespace replay_test;
using hardening::pgm;

namespace {

struct FileRow {
  const char* name;
  const char* file_name;
  std::string bytes;
  const char* message_part;  // "" = must be read successfully
};

// Reads through the replay tool's reader (PGM via pgm_io, PNG via OpenCV),
// the path every frame of mrt-replay takes.
void check_row(const TempDir& d, const FileRow& row) {
  INFO("row: " << row.name);
  const std::string path = d / row.file_name;
  write_file(path, row.bytes);
  mrt::replay::Mosaic m;
  m.width = -7;
  std::string error;
  const size_t rss0 = hardening::rss_bytes();
  const auto t0 = std::chrono::steady_clock::now();
  const bool ok = mrt::replay::read_mosaic_image(path, m, error);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO("error: " << error);
  CHECK(s < 5.0);
  // A lying header must not make the reader hold its claimed size.
  CHECK(hardening::rss_bytes() < rss0 + (64u << 20));
  if (*row.message_part == '\0') {
    CHECK(ok);
    CHECK(m.pixels.size() == size_t(m.width) * size_t(m.height));
    return;
  }
  CHECK_FALSE(ok);
  CHECK(m.width == -7);  // untouched
  CHECK(error.find(row.file_name) != std::string::npos);
  CHECK(error.find(row.message_part) != std::string::npos);
  CHECK(error.find('\n') == std::string::npos);
}

}  // namespace

TEST_CASE("PGM files: one row per broken header or raster", "[hardening][files]") {
  TempDir d;
  const FileRow rows[] = {
      {"valid", "ok.pgm", pgm(64, 32, 255, 64 * 32), ""},
      {"trailing bytes are ignored", "extra.pgm", pgm(64, 32, 255, 64 * 32 + 100), ""},
      {"empty", "empty.pgm", "", "no 'P5' magic"},
      {"magic only", "magic.pgm", "P5", "no whitespace after 'P5'"},
      {"header cut after width", "cut.pgm", "P5\n64 ", "header ends before height"},
      {"truncated raster", "trunc.pgm", pgm(64, 32, 255, 64 * 31), "truncated"},
      {"no raster", "noraster.pgm", pgm(64, 32, 255, 0), "truncated"},
      {"garbage", "garbage.pgm", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), "no 'P5' magic"},
      {"binary garbage after magic", "bin.pgm", std::string("P5\n\x01\x02\x03", 6), "expected width"},
      {"16-bit", "deep.pgm", pgm(64, 32, 65535, 64 * 32 * 2), "16-bit"},
      {"maxval 0", "max0.pgm", pgm(64, 32, 0, 64 * 32), "maxval 0"},
      {"maxval 100", "max100.pgm", pgm(64, 32, 100, 64 * 32), "only 255"},
      {"huge header, tiny file", "huge.pgm", pgm(32768, 32768, 255, 16), "truncated"},
      {"over the side limit", "side.pgm", pgm(40000, 8, 255, 16), "exceeds the limit"},
      {"ten-digit width", "digits.pgm", "P5\n9999999999 8\n255\n", "absurdly large"},
      {"negative width", "neg.pgm", "P5\n-64 32\n255\n" + std::string(2048, 'x'), "plain positive"},
      {"negative height", "negh.pgm", "P5\n64 -32\n255\n", "plain positive"},
      {"zero height", "zero.pgm", pgm(64, 0, 255, 0), "zero width or height"},
      {"ASCII P2", "ascii.pgm", "P2\n2 2\n255\n1 2 3 4\n", "P2"},
      {"colour P6", "colour.pgm", "P6\n2 2\n255\n" + std::string(12, 'x'), "magic 'P6'"},
      {"comment never ends", "comment.pgm", "P5\n# " + std::string(100000, 'c'), "header ends before width"},
      {"no separator before raster", "nosep.pgm", "P5 2 2 255", "no whitespace between header"},
  };
  for (const FileRow& row : rows) check_row(d, row);
}

TEST_CASE("PNG files: one row per broken or unsupported image", "[hardening][files]") {
  TempDir d;
  const std::string good = hardening::png_of(cv::Mat(32, 64, CV_8UC1, cv::Scalar(90)));
  const FileRow rows[] = {
      {"valid", "ok.png", good, ""},
      {"empty", "empty.png", "", "no PNG signature"},
      {"truncated", "trunc.png", good.substr(0, good.size() / 2), "truncated"},
      {"signature only", "sig.png", good.substr(0, 8), "truncated"},
      {"garbage", "garbage.png", std::string(4096, '\x5a'), "no PNG signature"},
      {"a PGM named .png", "pgm.png", pgm(8, 8, 255, 64), "no PNG signature"},
      {"16-bit grey", "deep.png", hardening::png_of(cv::Mat(32, 64, CV_16UC1, cv::Scalar(4000))),
       "16 bits per sample"},
      {"colour", "colour.png", hardening::png_of(cv::Mat(32, 64, CV_8UC3, cv::Scalar(1, 2, 3))),
       "8-bit single-channel"},
      {"bad checksum", "crc.png", [&] { std::string b = good; b[30] ^= 1; return b; }(), "checksum"},
      {"huge header, tiny data", "huge.png", hardening::png_claiming(32768, 32768), "too little image data"},
      {"header over the side limit", "side.png", hardening::png_claiming(100000, 8), "100000x8 is outside"},
      {"negative width", "neg.png", hardening::png_claiming(0x80000040u, 64), "is outside"},
      {"zero height", "zero.png", hardening::png_claiming(64, 0), "64x0 is outside"},
  };
  for (const FileRow& row : rows) check_row(d, row);
}
