// Automatic white balance per region of the arena frame. Each camera of a
// rig has its own white balance, often tens of per cent off: its rings'
// hue and saturation leave the configured HSV ranges, and its grey floor
// takes the ring colour. The tracker measures channel gains (R, G, B
// relative to G) per region of a grid over the frame (2 x 2: the camera
// tiles) from the raw mosaic, and both the segment kernel and the decoder
// read the ring colour through them.
#ifndef MRT_DECODE_WHITE_BALANCE_HPP
#define MRT_DECODE_WHITE_BALANCE_HPP

#include <cstdint>
#include <vector>

#include "decode/image.hpp"

#include "decode/mosaic_source.hpp"
#include "mrt/mrt.h"

namespace mrt {
namespace decode {

// Gains in fixed point, kGainOne = 1.0, as the segment kernel takes them
// (kernels/segment.cl, MRT_WB_*): a balanced channel is (c g + one / 2) >>
// shift, clipped at 255.
constexpr int kGainShift = 8;
constexpr int kGainOne = 1 << kGainShift;
constexpr int kGainFieldBits = 10;
// The gains a region may get: a camera further off than 2x (or a frame
// with no neutral pixels) is not corrected beyond it.
constexpr int kGainMin = kGainOne / 2, kGainMax = kGainOne * 2;
static_assert(kGainMax < (1 << kGainFieldBits), "a gain must fit its packed field");

// Region sides are multiples of this many full-resolution pixels, so that
// every work-item of the segment kernel (at most 64 x 64 pixels: 16 lanes
// x 2 step by 8 rows x 2 on CPUs) lies in one region.
constexpr int kRegionAlignPx = 64;

static_assert(MRT_WHITE_BALANCE_MAX_REGIONS <= 64, "the gains table stays a few hundred bytes");

struct ChannelGains {
  int r = kGainOne, g = kGainOne, b = kGainOne;

  bool identity() const { return r == kGainOne && g == kGainOne && b == kGainOne; }
  // R | G << 10 | B << 20: one entry of the kernel's gains table.
  uint32_t packed() const {
    return uint32_t(r) | uint32_t(g) << kGainFieldBits | uint32_t(b) << (2 * kGainFieldBits);
  }
  int of_channel(int channel) const { return channel == 0 ? r : (channel == 1 ? g : b); }
};

// A cols x rows grid over a width x height frame, its regions
// region_width x region_height pixels (the last row and column take the
// rest of the frame).
struct RegionGrid {
  int cols = 1, rows = 1;
  int region_width = kRegionAlignPx, region_height = kRegionAlignPx;
  int width = 0, height = 0;

  int count() const { return cols * rows; }
  // The region of pixel (x, y); coordinates outside the frame take the
  // nearest region.
  int region_of(int x, int y) const;
  // The pixel span [x0, x1) x [y0, y1) of region i, inside the frame.
  Rect bounds(int i) const;
};

// cols x rows regions of about width / cols x height / rows pixels, their
// sides rounded up to kRegionAlignPx (so a 2048 frame's 2 x 2 regions are
// exactly its 1024 x 1024 camera tiles).
RegionGrid make_region_grid(int width, int height, int cols, int rows);

struct WhiteBalance {
  RegionGrid grid;
  std::vector<ChannelGains> gains;  // one per region, row-major

  bool identity() const;
  // The kernel's gains table, one packed entry per region.
  std::vector<uint32_t> packed() const;
  // How many regions have gains other than 1.
  int corrected_regions() const;
};

// Grey-world gains of each region, measured on the raw mosaic: the median
// of G/R and of G/B over the region's unclipped, not too dark 2 x 2 Bayer
// cells (sampled every few cells). The arena floor, lines and marker discs
// are neutral and cover most of a region, the coloured rings and robots
// little, so the median is the camera's tint whatever the rings do: a
// camera whose rings are not found at all is corrected on its first frame.
// Gains within kDeadband of 1 are taken as 1: the HSV ranges tolerate them,
// and a balanced camera keeps exactly its uncorrected result.
// Measured afresh on every frame, with no state carried between frames, so
// a frame's poses do not depend on which frames (or which of mrt-replay's
// in-flight trackers) came before. The white discs of found markers would
// measure the tint too, but a boosted channel clips on them (235 x 1.3),
// and they would tie each frame to the last one's results.
std::vector<ChannelGains> grey_world_gains(const MosaicSource& src, mrt_bayer bayer, const RegionGrid& grid);

// Balances a raw crop whose top-left pixel is frame pixel (x0, y0), even,
// with the frame's pattern `bayer`: each site times its colour's gain of the
// region it lies in (clipped at 255). Does nothing where wb is identity.
void apply_white_balance(Image& raw, int x0, int y0, mrt_bayer bayer, const WhiteBalance& wb);

}  // namespace decode
}  // namespace mrt

#endif
