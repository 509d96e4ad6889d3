// The 2-D buffers the host decoder works on: an image (rows of bytes or of
// 4-byte quads), a rectangle and a point. They are the few parts of
// OpenCV's Image, Rect and Point2d the decoder used, under the
// same names and meanings, so that libmrt links no OpenCV: the OpenCV
// libraries pull X11, GLX, LAPACK and TBB into every embedding program
// (issue 14). Tests and tools that compare against OpenCV wrap an Image's
// pixels in a Image (tests/decode/cv_view.hpp); nothing here depends on it.
#ifndef MRT_DECODE_IMAGE_HPP
#define MRT_DECODE_IMAGE_HPP

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>

namespace mrt {
namespace decode {

struct Size {
  int width = 0, height = 0;
};

struct Rect {
  int x = 0, y = 0, width = 0, height = 0;
  Rect() = default;
  Rect(int x_, int y_, int w, int h) : x(x_), y(y_), width(w), height(h) {}
  bool empty() const { return width <= 0 || height <= 0; }
  int area() const { return empty() ? 0 : width * height; }
  bool contains(int px, int py) const { return px >= x && py >= y && px < x + width && py < y + height; }
  // The intersection; an empty rectangle (all 0) when they do not meet.
  friend Rect operator&(const Rect& a, const Rect& b) {
    const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
    const int x1 = std::min(a.x + a.width, b.x + b.width), y1 = std::min(a.y + a.height, b.y + b.height);
    if (x1 <= x0 || y1 <= y0) return Rect();
    return Rect(x0, y0, x1 - x0, y1 - y0);
  }
  friend bool operator==(const Rect& a, const Rect& b) {
    return a.x == b.x && a.y == b.y && a.width == b.width && a.height == b.height;
  }
  friend bool operator!=(const Rect& a, const Rect& b) { return !(a == b); }
};

struct Point2d {
  double x = 0, y = 0;
  Point2d() = default;
  Point2d(double x_, double y_) : x(x_), y(y_) {}
  friend Point2d operator+(const Point2d& a, const Point2d& b) { return {a.x + b.x, a.y + b.y}; }
  friend Point2d operator-(const Point2d& a, const Point2d& b) { return {a.x - b.x, a.y - b.y}; }
  friend Point2d operator*(const Point2d& a, double s) { return {a.x * s, a.y * s}; }
  friend Point2d operator*(double s, const Point2d& a) { return {a.x * s, a.y * s}; }
};

// Pixel layouts, by the value OpenCV gives the same layout (kGray8,
// kQuad8), so a view of an Image in a Image takes type() as it is.
enum ImageType : int { kGray8 = 0, kQuad8 = 24 };

// rows x cols pixels of one byte (kGray8) or four (kQuad8), rows `step`
// bytes apart, owned. Move-only: the decoder's crops are reused scratch, and
// a copy would be a hidden 100 kB allocation (copyTo makes one on purpose).
class Image {
 public:
  int rows = 0, cols = 0;
  size_t step = 0;          // bytes per row
  uint8_t* data = nullptr;  // rows * step bytes

  Image() = default;
  Image(int rows_, int cols_, ImageType type) { create(rows_, cols_, type); }
  Image(Size size, ImageType type) { create(size, type); }
  Image(Image&&) = default;
  Image& operator=(Image&&) = default;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  // Reallocates only when the size or type changes; pixels are left as they
  // were (not cleared), as Image::create does.
  void create(int rows_, int cols_, ImageType type) {
    rows_ = std::max(rows_, 0);
    cols_ = std::max(cols_, 0);
    const size_t new_step = size_t(cols_) * bytes_per_pixel(type);
    if (rows_ != rows || cols_ != cols || type != type_ || !buffer_) {
      const size_t bytes = new_step * size_t(rows_);
      if (bytes > capacity_ || !buffer_) {
        buffer_.reset(new uint8_t[bytes ? bytes : 1]);
        capacity_ = bytes;
      }
      data = buffer_.get();
      rows = rows_;
      cols = cols_;
      step = new_step;
      type_ = type;
    }
  }
  void create(Size size, ImageType type) { create(size.height, size.width, type); }

  Size size() const { return Size{cols, rows}; }
  ImageType type() const { return type_; }
  bool empty() const { return rows <= 0 || cols <= 0; }
  size_t elemSize() const { return bytes_per_pixel(type_); }

  template <typename T>
  T* ptr(int y) {
    return reinterpret_cast<T*>(data + size_t(y) * step);
  }
  template <typename T>
  const T* ptr(int y) const {
    return reinterpret_cast<const T*>(data + size_t(y) * step);
  }
  template <typename T>
  T& at(int y, int x) {
    return ptr<T>(y)[x];
  }
  template <typename T>
  const T& at(int y, int x) const {
    return ptr<T>(y)[x];
  }

  // Every byte of every pixel set to `value` (0 clears). Row by row, not in
  // one memset: above a few kB glibc's memset switches to `rep stosb`, which
  // callgrind counts as one instruction per byte, so one call over a
  // decoder's ~20 kB crop read as 20 k instructions a robot in the decode
  // budget (scripts/check-instruction-budget.sh) where row-sized fills are a
  // few vector stores each, on the CPU as in the count.
  void setTo(uint8_t value) {
    if (!data) return;
    for (int y = 0; y < rows; ++y) std::memset(data + size_t(y) * step, value, step);
  }
  void copyTo(Image& out) const {
    out.create(rows, cols, type_);
    if (data) std::memcpy(out.data, data, step * size_t(rows));
  }

 private:
  static size_t bytes_per_pixel(ImageType t) { return t == kQuad8 ? 4 : 1; }

  std::unique_ptr<uint8_t[]> buffer_;
  size_t capacity_ = 0;
  ImageType type_ = kGray8;
};

}  // namespace decode
}  // namespace mrt

#endif
