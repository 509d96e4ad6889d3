// Heading by template matching: the rotation of the blurred marker model
// (marker_template) that best matches the darkness of the disc pixels.
// First the pentagon alone (barcode masked: its content is not known yet),
// then, once the ID is read, the whole marker, whose barcode cells add edges
// far from the centre.
#ifndef MRT_DECODE_HEADING_FIT_HPP
#define MRT_DECODE_HEADING_FIT_HPP

#include "decode/disc_pixels.hpp"
#include "decode/marker_template.hpp"

namespace mrt {
namespace decode {

struct HeadingFit {
  double heading = 0;  // radians, (-pi, pi], in the marker's fitted frame
  double score = 0;    // match: ~1 for a clean, sharp marker, lower when blurred, <= 0 without one
  bool ok = false;
  // The template's sums at `heading` with their statistics, where the fit
  // ended on a heading it summed them at (its last parabola's vertex): the
  // correlation there needs no sums of its own (correlation_of).
  TemplateSums sums;
  bool has_sums = false;
};

// Coarse search over the full turn, then parabolic refinement, pentagon only.
HeadingFit fit_heading(const DiscPixels& px, double radius, const TemplateBlur& blur);

// Refines `heading` (within a few degrees) with the model of `ink`.
HeadingFit refine_heading(const DiscPixels& px, double radius, double heading, const MarkerInk& ink,
                          const TemplateBlur& blur);

// Match at `heading` of the model with `ink`: ~1 when the pixels are the
// sharp model, 0 for a blank disc.
double marker_match(const DiscPixels& px, double radius, double heading, const MarkerInk& ink,
                    const TemplateBlur& blur);

// marker_correlation's value from sums with statistics (template_sums with
// stats = true).
double correlation_of(const TemplateSums& m);

// Normalised cross-correlation (-1..1) of the model with `ink` at `heading`
// with the disc pixels: the validity measure, independent of the
// black/white levels (a blank or uniformly grey disc scores ~0).
double marker_correlation(const DiscPixels& px, double radius, double heading, const MarkerInk& ink,
                          const TemplateBlur& blur);

}  // namespace decode
}  // namespace mrt

#endif
