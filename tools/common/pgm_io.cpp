#include "pgm_io.hpp"

#include "atomic_file.hpp"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <system_error>
#include <filesystem>
#include <unistd.h>

namespace mrt::tools {
namespace {

// Header tokens are separated by whitespace and '#' comments running to the
// end of the line (Netpbm rules).
bool skip_space_and_comments(std::istream& in) {
  for (;;) {
    int c = in.peek();
    if (c == EOF) return false;
    if (c == '#') {
      while (c != EOF && c != '\n' && c != '\r') c = in.get();
    } else if (std::isspace(c)) {
      in.get();
    } else {
      return true;
    }
  }
}

// Reads a decimal number of at most 9 digits, so it can't overflow an int.
bool read_header_number(std::istream& in, const char* what, long& value, std::string& error) {
  if (!skip_space_and_comments(in)) {
    error = std::string("header ends before ") + what;
    return false;
  }
  int c = in.peek();
  if (c == '-' || c == '+') {
    error = std::string(what) + " must be a plain positive number";
    return false;
  }
  if (!std::isdigit(c)) {
    error = std::string("expected ") + what + ", found byte 0x" + [&] {
      char b[8];
      std::snprintf(b, sizeof b, "%02x", c & 0xff);
      return std::string(b);
    }();
    return false;
  }
  value = 0;
  int digits = 0;
  while (std::isdigit(in.peek())) {
    if (++digits > 9) {
      error = std::string(what) + " is absurdly large";
      return false;
    }
    value = value * 10 + (in.get() - '0');
  }
  return true;
}

}  // namespace

bool read_pgm(const std::string& path, GrayImage& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open for reading";
    return false;
  }
  auto fail = [&](const std::string& why) {
    error = path + ": " + why;
    return false;
  };
  char magic[2] = {0, 0};
  in.read(magic, 2);
  if (in.gcount() != 2 || magic[0] != 'P') return fail("not a PGM file (no 'P5' magic)");
  if (magic[1] == '2') return fail("ASCII PGM (P2) is not supported, only binary P5");
  if (magic[1] != '5') {
    // The byte comes from the file: never put a newline or control byte into
    // the one-line message.
    const unsigned char m = static_cast<unsigned char>(magic[1]);
    char shown[8];
    if (std::isprint(m))
      std::snprintf(shown, sizeof shown, "P%c", m);
    else
      std::snprintf(shown, sizeof shown, "P\\x%02x", m);
    return fail(std::string("not a binary PGM (magic '") + shown + "')");
  }
  if (!std::isspace(in.peek()) && in.peek() != '#') return fail("no whitespace after 'P5'");

  long w = 0, h = 0, maxval = 0;
  std::string why;
  if (!read_header_number(in, "width", w, why)) return fail(why);
  if (!read_header_number(in, "height", h, why)) return fail(why);
  if (!read_header_number(in, "maxval", maxval, why)) return fail(why);
  if (w <= 0 || h <= 0) return fail("zero width or height");
  if (w > kMaxPgmSide || h > kMaxPgmSide)
    return fail("size " + std::to_string(w) + "x" + std::to_string(h) + " exceeds the limit of " +
                std::to_string(kMaxPgmSide) + " per side");
  if (maxval > 255) return fail("maxval " + std::to_string(maxval) + ": 16-bit PGM is not supported (only maxval 255)");
  if (maxval != 255) return fail("maxval " + std::to_string(maxval) + " is not supported (only 255)");
  // Exactly one whitespace byte separates the header from the raster.
  int sep = in.get();
  if (sep == EOF || !std::isspace(sep)) return fail("no whitespace between header and pixel data");

  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  GrayImage img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  // Check the remaining length before allocating: a small corrupt file with a
  // large header must fail fast, not allocate and then fail.
  std::streampos data_start = in.tellg();
  in.seekg(0, std::ios::end);
  std::streampos end = in.tellg();
  if (data_start < 0 || end < 0) return fail("cannot determine file size");
  const auto avail = static_cast<unsigned long long>(end - data_start);
  if (avail < n)
    return fail("truncated: pixel data has " + std::to_string(avail) + " of " + std::to_string(n) +
                " bytes");
  in.seekg(data_start);
  img.pixels.resize(n);
  in.read(reinterpret_cast<char*>(img.pixels.data()), static_cast<std::streamsize>(n));
  if (static_cast<size_t>(in.gcount()) != n) return fail("read error in pixel data");
  out = std::move(img);
  return true;
}

bool write_pgm(const std::string& path, const uint8_t* data, int w, int h, size_t stride,
               std::string& error) {
  if (!data) {
    error = path + ": no pixel data";
    return false;
  }
  if (w <= 0 || h <= 0 || w > kMaxPgmSide || h > kMaxPgmSide) {
    error = path + ": bad size " + std::to_string(w) + "x" + std::to_string(h);
    return false;
  }
  if (stride < static_cast<size_t>(w)) {
    error = path + ": stride " + std::to_string(stride) + " is smaller than width " + std::to_string(w);
    return false;
  }
  return write_file_atomically(
      path,
      [&](std::ostream& out) {
        out << "P5\n" << w << ' ' << h << "\n255\n";
        for (int y = 0; y < h; ++y)
          out.write(reinterpret_cast<const char*>(data + static_cast<size_t>(y) * stride), w);
        return bool(out);
      },
      error);
}

}  // namespace mrt::tools
