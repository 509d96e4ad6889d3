// Things lying over a marker: a cable across it, a glint on it. Where the
// marker is known to be white (the disc between the pentagon, the barcode
// block and the ring) anything dark is not the marker, and where it is
// known to be black (the pentagon's core) anything bright is not either.
// A cable is straight, so the dark pixels found there give its line, which
// runs on over the barcode cells too: its pixels are left out of the
// heading and barcode fits, and a cell it hides is read from its other
// pixels or stays unknown.
#ifndef MRT_DECODE_OCCLUDER_MASK_HPP
#define MRT_DECODE_OCCLUDER_MASK_HPP

#include <vector>

#include "decode/image.hpp"

#include "decode/disc_pixels.hpp"
#include "decode/marker_frame.hpp"

namespace mrt {
namespace decode {

struct OccluderMask {
  int dark = 0;            // dark pixels where the marker is white
  int bright = 0;          // bright pixels where it is black
  bool line = false;       // the dark ones lie along a line (a cable)
  double line_nx = 0, line_ny = 0, line_offset = 0;  // n . (dx, dy) = offset, fitted frame px
  double half_width = 0;   // px
  int masked = 0;          // pixels whose weight was set to 0
};


// Finds occluders in `px` for a marker of radius R at `heading` (fitted
// frame) whose edges are blurred by about `blur_px` and smeared by
// `motion` (fitted frame px), and sets the weight of their pixels to 0.
// `ring_gaps` are points (fitted frame px) where the ring is broken: a
// cable crossing the ring leaves two runs of gaps on its line, which give
// the line even where the cable hides the pentagon (and so the heading the
// disc's white regions are found from).
//
// The floor around the marker (`floor`; none where its crop is empty): a
// cable runs on beyond the ring, dark on the floor at both ends, where
// nothing of the marker is, so ring gaps in runs of any length, and dark
// crossings of a circle on the floor, give a cable where the floor says
// so (and the floor gives its line to a pixel where the gaps do to two).
struct FloorView {
  const Image* crop = nullptr;  // the crop `px` came from
  Rect valid;                   // its pixels inside the frame
  MarkerFrame frame;            // the marker's frame in it
};
OccluderMask mask_occluders(DiscPixels& px, double radius, double heading, double blur_px,
                            const Point2d& motion, const std::vector<Point2d>& ring_gaps,
                            const FloorView& floor = FloorView());

// A glint is a bright spot that clips at its heart and brightens its
// surroundings: where the disc's white itself does not clip (white_clips
// of DiscPixels), the pixels
// within `halo` px of a clipped one in `raw` (the crop `px` came from) get
// weight 0. Returns how many.
int mask_glints(DiscPixels& px, const Image& raw, double halo);

}  // namespace decode
}  // namespace mrt

#endif
