#include "frame_source.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <system_error>

#include "common/pgm_io.hpp"

namespace fs = std::filesystem;

namespace mrt::replay {
std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

namespace {

uint32_t be32(const uint8_t* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

uint32_t png_crc(const uint8_t* p, size_t n) {
  uint32_t c = 0xffffffffu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}

// Checks a PNG's chunk structure and header before OpenCV decodes it: libpng
// prints its own "libpng error:" lines to stderr on a broken file (OpenCV
// installs no error handler), which would break the tool's one-line error,
// and it would allocate the header's claimed size before finding the data
// missing. "" when the file may be decoded, else why not.
std::string png_structure_error(const std::vector<uint8_t>& b) {
  static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 8 || std::memcmp(b.data(), kSignature, 8) != 0) return "no PNG signature";
  size_t at = 8;
  bool header = false;
  uint64_t raw_bytes = 0, idat_bytes = 0;
  while (at + 12 <= b.size()) {
    const uint32_t len = be32(&b[at]);
    if (len > b.size() - at - 12) return "truncated (a chunk runs past the end of the file)";
    const uint8_t* type = &b[at + 4];
    if (png_crc(type, size_t(len) + 4) != be32(type + 4 + len)) return "corrupt (chunk checksum mismatch)";
    if (!header) {
      if (std::memcmp(type, "IHDR", 4) != 0 || len != 13) return "corrupt (no IHDR chunk first)";
      const uint32_t w = be32(type + 4), h = be32(type + 8);
      const int depth = type[12], colour = type[13];
      if (w == 0 || h == 0 || w > uint32_t(tools::kMaxPgmSide) || h > uint32_t(tools::kMaxPgmSide))
        return "size " + std::to_string(w) + "x" + std::to_string(h) + " is outside 1.." +
               std::to_string(tools::kMaxPgmSide) + " per side";
      // What IMREAD_UNCHANGED turns into one 8-bit channel: grey of <= 8 bits.
      if (colour != 0 || depth > 8)
        return "a Bayer mosaic must be an 8-bit single-channel image (this PNG has colour type " +
               std::to_string(colour) + ", " + std::to_string(depth) + " bits per sample)";
      raw_bytes = uint64_t(h) * (1 + (uint64_t(w) * depth + 7) / 8);
      header = true;
    }
    if (std::memcmp(type, "IDAT", 4) == 0) idat_bytes += len;
    if (std::memcmp(type, "IEND", 4) == 0) {
      // Deflate packs at most ~1032:1, so less data than that cannot hold
      // the image the header claims.
      if (idat_bytes * 1032 + 64 < raw_bytes) return "truncated (too little image data for its size)";
      return "";
    }
    at += size_t(len) + 12;
  }
  return "truncated (no IEND chunk)";
}

class ImageListSource : public FrameSource {
 public:
  explicit ImageListSource(std::vector<std::string> files) : files_(std::move(files)) {}

  ReadStatus next(std::string& name, Mosaic& image, std::string& error) override {
    if (next_ >= files_.size()) return ReadStatus::kEnd;
    const std::string& path = files_[next_++];
    if (!read_mosaic_image(path, image, error)) return ReadStatus::kError;
    name = fs::path(path).filename().string();
    return ReadStatus::kFrame;
  }

  std::optional<size_t> frame_count() const override { return files_.size() - next_; }

 private:
  std::vector<std::string> files_;
  size_t next_ = 0;
};

class VideoSource : public FrameSource {
 public:
  VideoSource(std::string path, cv::VideoCapture capture)
      : path_(std::move(path)),
        label_(fs::path(path_).filename().string()),
        capture_(std::move(capture)) {
    double n = capture_.get(cv::CAP_PROP_FRAME_COUNT);
    if (n > 0) estimated_total_ = static_cast<size_t>(n);
  }

  ReadStatus next(std::string& name, Mosaic& image, std::string& error) override {
    cv::Mat m;
    if (!capture_.read(m) || m.empty()) return ReadStatus::kEnd;
    if (m.depth() != CV_8U) {
      error = path_ + ": frame " + std::to_string(index_) +
              " is not 8-bit; record the mosaics with -pix_fmt gray";
      return ReadStatus::kError;
    }
    // FFmpeg may hand gray video back as BGR with three equal channels:
    // any one of them is the mosaic, unchanged.
    cv::Mat gray;
    if (m.channels() == 1) {
      gray = m;
    } else {
      cv::extractChannel(m, gray, 0);
    }
    image.width = gray.cols;
    image.height = gray.rows;
    image.pixels.resize(static_cast<size_t>(gray.cols) * gray.rows);
    for (int y = 0; y < gray.rows; ++y)
      std::copy_n(gray.ptr<uint8_t>(y), gray.cols,
                  image.pixels.data() + static_cast<size_t>(y) * gray.cols);
    char num[16];
    std::snprintf(num, sizeof num, "%06zu", index_);
    // The basename is the frame number, so score.py and --truth find
    // NNNNNN.json for a video made from NNNNNN.pgm files.
    name = label_ + "/" + num;
    ++index_;
    return ReadStatus::kFrame;
  }

  std::optional<size_t> frame_count() const override {
    if (!estimated_total_) return std::nullopt;
    return *estimated_total_ > index_ ? *estimated_total_ - index_ : 0;
  }

 private:
  std::string path_, label_;
  cv::VideoCapture capture_;
  size_t index_ = 0;
  std::optional<size_t> estimated_total_;
};

class ConcatSource : public FrameSource {
 public:
  explicit ConcatSource(std::vector<std::unique_ptr<FrameSource>> parts)
      : parts_(std::move(parts)) {}

  ReadStatus next(std::string& name, Mosaic& image, std::string& error) override {
    while (current_ < parts_.size()) {
      ReadStatus s = parts_[current_]->next(name, image, error);
      if (s != ReadStatus::kEnd) return s;
      ++current_;
    }
    return ReadStatus::kEnd;
  }

  std::optional<size_t> frame_count() const override {
    size_t total = 0;
    for (size_t i = current_; i < parts_.size(); ++i) {
      auto n = parts_[i]->frame_count();
      if (!n) return std::nullopt;
      total += *n;
    }
    return total;
  }

 private:
  std::vector<std::unique_ptr<FrameSource>> parts_;
  size_t current_ = 0;
};

std::unique_ptr<FrameSource> open_video(const std::string& path, std::string& error) {
  cv::VideoCapture cap;
  // FFmpeg only: it decodes FFV1 losslessly, and the other backends
  // (GStreamer, image sequences) would print their own failures to stderr.
  try {
    if (!cap.open(path, cv::CAP_FFMPEG) || !cap.isOpened()) {
      error = path + ": not a .pgm/.png image and not a video OpenCV's FFmpeg can read";
      return nullptr;
    }
  } catch (const cv::Exception& e) {
    error = path + ": cannot open video: " + e.what();
    return nullptr;
  }
  // Ask for the decoded planes as they are: a mosaic must not be colour
  // converted. Where the backend ignores this, gray video comes back as BGR
  // with three equal channels, and next() takes one of them.
  cap.set(cv::CAP_PROP_CONVERT_RGB, 0);
  return std::make_unique<VideoSource>(path, std::move(cap));
}

}  // namespace

int Frame::arena_width() const {
  if (parts.empty()) return 0;
  return tiled() ? 2 * parts[0].width : parts[0].width;
}

int Frame::arena_height() const {
  if (parts.empty()) return 0;
  return tiled() ? 2 * parts[0].height : parts[0].height;
}

bool is_image_file_name(const std::string& path) {
  std::string ext = lower_extension(path);
  return ext == ".pgm" || ext == ".png";
}

bool read_mosaic_image(const std::string& path, Mosaic& out, std::string& error) {
  if (lower_extension(path) == ".pgm") {
    tools::GrayImage img;
    if (!tools::read_pgm(path, img, error)) return false;
    out.width = img.width;
    out.height = img.height;
    out.pixels = std::move(img.pixels);
    return true;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code ec;
    error = path + (fs::exists(path, ec) ? ": cannot open for reading" : ": no such file");
    return false;
  }
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (std::string why = png_structure_error(bytes); !why.empty()) {
    error = path + ": not a readable PNG image: " + why;
    return false;
  }
  cv::Mat m = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  if (m.empty()) {
    error = path + ": not a readable PNG image";
    return false;
  }
  if (m.depth() != CV_8U || m.channels() != 1) {
    error = path + ": a Bayer mosaic must be an 8-bit single-channel image (this one has " +
            std::to_string(m.channels()) + " channel(s) of " + std::to_string(8 * m.elemSize1()) +
            " bits)";
    return false;
  }
  out.width = m.cols;
  out.height = m.rows;
  out.pixels.assign(m.data, m.data + static_cast<size_t>(m.cols) * m.rows);
  return true;
}

std::unique_ptr<FrameSource> open_input(const std::string& path, std::string& error) {
  std::error_code ec;
  fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    error = path + ": no such file or folder";
    return nullptr;
  }
  if (fs::is_directory(st)) {
    std::vector<std::string> files;
    fs::directory_iterator it(path, ec), end;
    if (ec) {
      error = path + ": cannot list folder: " + ec.message();
      return nullptr;
    }
    for (; it != end; it.increment(ec)) {
      if (ec) {
        error = path + ": cannot list folder: " + ec.message();
        return nullptr;
      }
      if (is_image_file_name(it->path().string()) && !fs::is_directory(it->status()))
        files.push_back(it->path().string());
    }
    if (files.empty()) {
      error = path + ": folder holds no .pgm or .png frames";
      return nullptr;
    }
    // Sorted by file name: recorders number frames with zero padding.
    std::sort(files.begin(), files.end(), [](const std::string& a, const std::string& b) {
      return fs::path(a).filename().string() < fs::path(b).filename().string();
    });
    return std::make_unique<ImageListSource>(std::move(files));
  }
  if (is_image_file_name(path))
    return std::make_unique<ImageListSource>(std::vector<std::string>{path});
  return open_video(path, error);
}

std::unique_ptr<FrameSource> concat_sources(std::vector<std::unique_ptr<FrameSource>> parts) {
  return std::make_unique<ConcatSource>(std::move(parts));
}

}  // namespace mrt::replay
