// Reads the 2 x 3 barcode at a known pose. The whole disc is fitted at once
// as the camera saw it: white level, black-white span, pentagon, the six
// cells and the red ring's fringe, all blurred as the marker's own ring says
// (blur_model). Every unknown enters linearly, so one least-squares solve
// gives the marker's own levels and each cell's darkness with its standard
// error; pixels that fit no marker (a cable over it, a glint) are weighted
// out in a few robust rounds. A cell too close to half-dark for its error
// is ambiguous, and then the ID is unknown rather than a guess.
#ifndef MRT_DECODE_BARCODE_READER_HPP
#define MRT_DECODE_BARCODE_READER_HPP

#include <cmath>

#include "decode/disc_pixels.hpp"
#include "decode/marker_template.hpp"

namespace mrt {
namespace decode {

// When a read is trusted. A cell is sure when its fitted darkness is at
// least max(sure_margin, error_sigmas * its standard error) from 1/2; the
// IDs that agree with the sure cells are fitted with binary cells, and the
// best is the read when it fits better than every other candidate (the
// one-cell changes of it included) by min_evidence residual variances.
struct BarcodeDecision {
  double sure_margin = 0.3;
  double error_sigmas = 4.0;
  int max_uncertain_cells = 6;
  double min_evidence = 16.0;
};

// One ID the cells could make, and how much worse it fits than the best
// one, in the evidence's residual variances (0 for the best).
struct IdCandidate {
  int id = -1;
  double behind = 0;
};

struct BarcodeRead {
  int id = -1;                              // 0..63; -1 when the evidence is too weak
  double darkness[6] = {0, 0, 0, 0, 0, 0};  // fitted per cell: ~1 black, ~0 white
  double error[6] = {0, 0, 0, 0, 0, 0};     // standard error of each darkness
  double margin = 0;      // min over cells of |darkness - 1/2|, 0..0.5
  double white = 0, black = 0;              // the marker's own levels, as fitted
  double residual = 0;    // robust RMS of the fit, levels
  double outliers = 0;    // share of pixels weighted out
  double fit_correlation = 0;  // of the pixels with the fitted model, over the pixels used
  int ambiguous_cells = 0;                  // cells not sure from their darkness alone
  double evidence = 0;    // the ID's fit against the next best, residual variances
  // The best-fitting IDs of those compared, best first (candidates[0].id is
  // the best's, read or not). Every ID compared but not listed is at least
  // `unlisted_behind` behind the best: +inf when the list holds them all
  // (the IDs not compared differ from the best in a sure cell). Sixteen: a
  // cable that hides four cells leaves 16 IDs alike, of which the frame's
  // other robots may hold all but one (16 frames of 64 robots: 8 listed,
  // 96.78 % read under 2 px blur, 90.53 % in the moderate mix; 16: 97.07
  // and 90.82 %, none more wrong; 32 gave one more wrong ID under cables).
  static constexpr int kMaxCandidates = 16;
  IdCandidate candidates[kMaxCandidates];
  int num_candidates = 0;
  double unlisted_behind = HUGE_VAL;
  bool ok = false;        // the fit ran (a read, maybe with ambiguous cells)
  // Where the disc crosses a camera edge (DiscPixels::side): each side's
  // values at each Bayer site over the fitted model's, by least squares
  // with the fit's weights (0: not measured, where a side's site had fewer
  // than kMinSideSitePixels), and how many pixels each side had.
  static constexpr int kMinSideSitePixels = 8;
  float side_scale[4][4] = {};
  int side_pixels[4] = {0, 0, 0, 0};
};

// The blur the cells are modelled with.
struct CellBlur {
  double sigma = 0.9;                 // Gaussian, px (a floor of 0.9: see barcode_reader.cpp)
  double motion_x = 0, motion_y = 0;  // motion smear vector in the fitted frame, px
  int shifts = 1;
};

CellBlur cell_blur(const BlurEstimate& blur, const TemplateBlur& tblur);

// `px` around the ring centre in the fitted frame, `radius` = R in px,
// `heading` in radians (fitted frame).
BarcodeRead read_barcode(const DiscPixels& px, double radius, double heading, const CellBlur& blur,
                         const BarcodeDecision& decide);

}  // namespace decode
}  // namespace mrt

#endif
