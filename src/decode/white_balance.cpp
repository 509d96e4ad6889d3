#include "decode/white_balance.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace mrt {
namespace decode {

namespace {

// Colour of the four sites of a 2 x 2 block (row by row) per pattern:
// 0 = R, 1 = G, 2 = B.
constexpr int kSiteColours[4][4] = {{1, 0, 2, 1}, {0, 1, 1, 2}, {2, 1, 1, 0}, {1, 2, 0, 1}};

// Grey world: every kSampleColumnCells-th 2 x 2 cell of every
// kSampleRowCells-th row of cells (every 8th pixel of every 32nd row): 4 K
// cells of a 1024 x 1024 camera, whose median ratio is good to well under a
// per cent. Few rows, read along: the time is the mosaic rows fetched from
// memory, about 0.1 ms for a 2048 x 2048 frame.
constexpr int kSampleColumnCells = 4, kSampleRowCells = 16;
// Cells with a channel at or above this are clipped (a white disc with a
// boosted channel), those with one below kDarkLevel mostly noise: neither
// says what the camera's tint is.
constexpr int kClipLevel = 250;
constexpr int kDarkLevel = 12;
// Too few cells measured: the region keeps gains 1.
constexpr int kMinCells = 64;
// Ratios are binned by log2, kBinsPerOctave bins an octave, over kOctaves
// either side of 1 (ratios beyond clip to the end bins; the gains clip to
// kGainMin..kGainMax anyway).
constexpr int kBinsPerOctave = 128;
constexpr int kOctaves = 2;
constexpr int kBins = 2 * kOctaves * kBinsPerOctave + 1;
// Gains within 4 % of 1 stay 1: the default HSV ranges hold rings under
// far more, and sensor noise moves a balanced camera's medians by about a
// per cent.
constexpr double kDeadband = 0.04;

int gain_of_bin(int bin) {
  const double ratio = std::exp2(double(bin - kOctaves * kBinsPerOctave) / kBinsPerOctave);
  if (std::abs(ratio - 1.0) <= kDeadband) return kGainOne;
  return std::clamp(int(std::lround(ratio * kGainOne)), kGainMin, kGainMax);
}

// log2(v / 2) in bins for v = 0..510 (twice a level, so that the mean of
// the two green sites is exact); v = 0 is never read.
const std::array<int, 511>& log_bins() {
  static const std::array<int, 511> table = [] {
    std::array<int, 511> t{};
    for (int v = 1; v < 511; ++v) t[size_t(v)] = int(std::lround(std::log2(v / 2.0) * kBinsPerOctave));
    return t;
  }();
  return table;
}

int median_bin(const std::vector<int>& histogram, int total) {
  int seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += histogram[size_t(b)];
    if (2 * seen >= total) return b;
  }
  return kOctaves * kBinsPerOctave;
}

}  // namespace

int RegionGrid::region_of(int x, int y) const {
  const int col = std::clamp(x / region_width, 0, cols - 1);
  const int row = std::clamp(y / region_height, 0, rows - 1);
  return row * cols + col;
}

Rect RegionGrid::bounds(int i) const {
  const int col = i % cols, row = i / cols;
  const int x0 = col * region_width, y0 = row * region_height;
  const int x1 = col == cols - 1 ? width : std::min(width, x0 + region_width);
  const int y1 = row == rows - 1 ? height : std::min(height, y0 + region_height);
  return Rect(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
}

RegionGrid make_region_grid(int width, int height, int cols, int rows) {
  RegionGrid g;
  g.width = width;
  g.height = height;
  auto side = [](int length, int parts) {
    const int each = (std::max(length, 1) + parts - 1) / parts;
    return (each + kRegionAlignPx - 1) / kRegionAlignPx * kRegionAlignPx;
  };
  g.region_width = side(width, std::max(cols, 1));
  g.region_height = side(height, std::max(rows, 1));
  // Rounding up may leave trailing regions empty: drop them.
  g.cols = std::clamp((width + g.region_width - 1) / g.region_width, 1, std::max(cols, 1));
  g.rows = std::clamp((height + g.region_height - 1) / g.region_height, 1, std::max(rows, 1));
  return g;
}

bool WhiteBalance::identity() const {
  return std::all_of(gains.begin(), gains.end(), [](const ChannelGains& g) { return g.identity(); });
}

std::vector<uint32_t> WhiteBalance::packed() const {
  std::vector<uint32_t> out;
  out.reserve(gains.size());
  for (const ChannelGains& g : gains) out.push_back(g.packed());
  return out;
}

int WhiteBalance::corrected_regions() const {
  return int(std::count_if(gains.begin(), gains.end(), [](const ChannelGains& g) { return !g.identity(); }));
}

namespace {

// One region's red and blue ratio histograms (their bins) and the number
// of cells in them.
struct RatioHistograms {
  std::vector<int> red, blue;
  int cells = 0;
};

// The grey-world cells of one region (`box`) into `h`: each cell's red and
// blue against the mean of its greens, where no channel is dark or clipped.
// Sites 0 TL, 1 TR, 2 BL, 3 BR; the pattern's as template arguments, so
// that a cell's four values stay in registers.
template <int kRed, int kGreen0, int kGreen1, int kBlue>
void add_region_cells(const MosaicSource& src, const Rect& box, RatioHistograms& h) {
  const auto& lg = log_bins();
  auto add_cell = [&](int tl, int tr, int bl, int br) {
    const int v[4] = {tl, tr, bl, br};
    // (Unsigned: one compare for both ends of [kDarkLevel, kClipLevel).)
    const unsigned span = kClipLevel - kDarkLevel;
    if (unsigned(v[0] - kDarkLevel) >= span || unsigned(v[1] - kDarkLevel) >= span ||
        unsigned(v[2] - kDarkLevel) >= span || unsigned(v[3] - kDarkLevel) >= span)
      return;
    // Twice each level: green is the sum of its two sites.
    const int green = lg[size_t(v[kGreen0] + v[kGreen1])] + kOctaves * kBinsPerOctave;
    ++h.red[size_t(std::clamp(green - lg[size_t(2 * v[kRed])], 0, kBins - 1))];
    ++h.blue[size_t(std::clamp(green - lg[size_t(2 * v[kBlue])], 0, kBins - 1))];
    ++h.cells;
  };
  constexpr int step = 2 * kSampleColumnCells;
  // Cells start on even pixels, so their sites have the frame's pattern.
  const int x_first = (box.x + 1) & ~1, y_first = (box.y + 1) & ~1;
  const int x_limit = box.x + box.width;  // a cell's right column lies before it
  for (int y = y_first; y + 1 < box.y + box.height; y += 2 * kSampleRowCells)
    for (int x = x_first; x + 1 < x_limit;) {
      // The row pair read along, a buffer's run at a time (a tiled source's
      // rows end at its tile's edge).
      int run_top = 0, run_bottom = 0;
      const uint8_t* top = src.row_run(y, x, run_top);
      const uint8_t* bottom = src.row_run(y + 1, x, run_bottom);
      const int run = std::min({run_top, run_bottom, x_limit - x});
      if (run < 2) {
        // A cell across the tiles' edge (tiles of an odd width).
        add_cell(src.at(x, y), src.at(x + 1, y), src.at(x, y + 1), src.at(x + 1, y + 1));
        x += step;
        continue;
      }
      const int whole = (run - 2) / step + 1;  // the cells wholly in the run
      for (int k = 0, off = 0; k < whole; ++k, off += step) add_cell(top[off], top[off + 1], bottom[off], bottom[off + 1]);
      x += whole * step;
    }
}

// The `nth` site (0 TL, 1 TR, 2 BL, 3 BR) of `colour` in `pattern`'s 2 x 2
// cell (kSiteColours).
constexpr int site_of(int pattern, int colour, int nth = 0) {
  for (int k = 0; k < 4; ++k)
    if (kSiteColours[pattern][k] == colour && nth-- == 0) return k;
  return -1;
}

template <int kPattern>
void add_pattern_cells(const MosaicSource& src, const Rect& box, RatioHistograms& h) {
  add_region_cells<site_of(kPattern, 0), site_of(kPattern, 1, 0), site_of(kPattern, 1, 1), site_of(kPattern, 2)>(
      src, box, h);
}

}  // namespace

std::vector<ChannelGains> grey_world_gains(const MosaicSource& src, mrt_bayer bayer, const RegionGrid& grid) {
  std::vector<ChannelGains> out(size_t(grid.count()));
  if (src.empty()) return out;
  RatioHistograms h;
  h.red.resize(kBins);
  h.blue.resize(kBins);
  for (int i = 0; i < grid.count(); ++i) {
    const Rect box = grid.bounds(i) & Rect(0, 0, src.width(), src.height());
    std::fill(h.red.begin(), h.red.end(), 0);
    std::fill(h.blue.begin(), h.blue.end(), 0);
    h.cells = 0;
    switch (std::clamp(int(bayer), 0, 3)) {
      case MRT_BAYER_GRBG: add_pattern_cells<MRT_BAYER_GRBG>(src, box, h); break;
      case MRT_BAYER_RGGB: add_pattern_cells<MRT_BAYER_RGGB>(src, box, h); break;
      case MRT_BAYER_BGGR: add_pattern_cells<MRT_BAYER_BGGR>(src, box, h); break;
      default: add_pattern_cells<MRT_BAYER_GBRG>(src, box, h); break;
    }
    if (h.cells < kMinCells) continue;
    out[size_t(i)].r = gain_of_bin(median_bin(h.red, h.cells));
    out[size_t(i)].b = gain_of_bin(median_bin(h.blue, h.cells));
  }
  return out;
}

void apply_white_balance(Image& raw, int x0, int y0, mrt_bayer bayer, const WhiteBalance& wb) {
  if (wb.gains.empty() || wb.identity()) return;
  const int* colours = kSiteColours[std::clamp(int(bayer), 0, 3)];
  const RegionGrid& g = wb.grid;
  for (int r = 0; r < raw.rows; ++r) {
    uint8_t* row = raw.ptr<uint8_t>(r);
    const int y = y0 + r;
    // Runs of one region along the row: the gains of its three sites'
    // colours at the row's two parities.
    int c = 0;
    while (c < raw.cols) {
      const int x = x0 + c;
      const ChannelGains& gains = wb.gains[size_t(g.region_of(x, y))];
      // Left of the frame the first column's region holds; inside, the run
      // ends at the region's right edge (the last column's holds to the end).
      const int col = std::clamp(x / g.region_width, 0, g.cols - 1);
      const int run_end = x < 0 ? std::min(raw.cols, -x0)
                                : (col == g.cols - 1 ? raw.cols : std::min(raw.cols, (col + 1) * g.region_width - x0));
      if (!gains.identity()) {
        const int gain_even = gains.of_channel(colours[2 * (y & 1)]);
        const int gain_odd = gains.of_channel(colours[2 * (y & 1) + 1]);
        for (int k = c; k < run_end; ++k) {
          const int gain = ((x0 + k) & 1) ? gain_odd : gain_even;
          row[k] = uint8_t(std::min(255, (row[k] * gain + kGainOne / 2) >> kGainShift));
        }
      }
      c = std::max(run_end, c + 1);
    }
  }
}

}  // namespace decode
}  // namespace mrt
