// The marker as the camera sees it: how dark (0 white .. 1 black) each disc
// pixel should be for a given heading and ID, blurred as this marker is,
// compared with the pixels. Heading fits and validity checks are built on
// the sums this gives.
#ifndef MRT_DECODE_MARKER_TEMPLATE_HPP
#define MRT_DECODE_MARKER_TEMPLATE_HPP

#include <vector>

#include "decode/blur_model.hpp"
#include "decode/disc_pixels.hpp"
#include "decode/marker_frame.hpp"

namespace mrt {
namespace decode {

// What the template draws in the barcode block: nothing known yet (the
// block is left out of every comparison), or each cell's darkness (0 white
// .. 1 black): an ID's bits, or the darkness a read found, which lets the
// heading be refined before the ID is certain.
struct MarkerInk {
  bool known = false;
  float cell[6] = {0, 0, 0, 0, 0, 0};

  static MarkerInk pentagon_only() { return {}; }
  static MarkerInk of_id(int id) {
    MarkerInk ink;
    ink.known = id >= 0 && id <= 63;
    for (int b = 0; b < 6; ++b) ink.cell[b] = ink.known && ((id >> b) & 1) ? 1.0f : 0.0f;
    return ink;
  }
  static MarkerInk of_cells(const double darkness[6]) {
    MarkerInk ink;
    ink.known = true;
    for (int b = 0; b < 6; ++b) ink.cell[b] = static_cast<float>(darkness[b] < 0 ? 0 : darkness[b] > 1 ? 1 : darkness[b]);
    return ink;
  }
};

// The blur a template is drawn with, in the marker's fitted frame.
struct TemplateBlur {
  double soft_edge = 0.8;              // half-width of the edges' linear ramp, px
  double motion_x = 0, motion_y = 0;   // the motion smear as a vector, px (0: none)
  int shifts = 1;                      // positions the smear is averaged over
};

// The template blur of a marker with `blur`, read in `frame`.
TemplateBlur template_blur(const BlurEstimate& blur, const MarkerFrame& frame);

// Sums over the disc pixels of the model darkness t (0 white .. 1 black)
// of the marker with `ink` at `heading` (marker frame), blurred by `blur`,
// and of the seen darkness s = (white - value) / span - 1/2, over the
// pixels used (the barcode block is left out when the ink is not known).
// Without `stats` only w and match are summed (what a heading search needs).
struct TemplateSums {
  double w = 0;      // pixels used
  double match = 0;  // (2t - 1) s
  double t = 0, tt = 0, s = 0, ss = 0, ts = 0;
};

TemplateSums template_sums(const DiscPixels& px, double radius, double heading, const MarkerInk& ink,
                           const TemplateBlur& blur, bool stats);

// The same with the heading given by its cosine and sine (a search over
// fixed headings takes them from a table instead of a sincos per call).
TemplateSums template_sums(const DiscPixels& px, double radius, double cos_heading, double sin_heading,
                           const MarkerInk& ink, const TemplateBlur& blur, bool stats);

// The same at `headings` headings at once, into out[0 .. headings): what
// does not depend on the heading is set up once (a coarse search over
// fixed headings on a few dozen pixels spent a third of its time there).
void template_sums(const DiscPixels& px, double radius, const double* cos_headings, const double* sin_headings,
                   int headings, const MarkerInk& ink, const TemplateBlur& blur, bool stats, TemplateSums* out);

}  // namespace decode
}  // namespace mrt

#endif
