// Thresholds of the field mapping and the overlap fusion (issue 12), named
// once: the lens inverse, which camera sightings are one robot, and how much
// a sighting near its image border counts.
#pragma once

namespace mrt::field {

struct FieldConfig {
  // The lens inverse (undistort, Newton's method) stops after this many
  // steps or once a step moves the normalised point less than this (1e-12
  // of the focal length is far below a pixel's 1e-3 at any lens mrt handles).
  int undistort_max_iterations = 20;
  double undistort_tolerance = 1e-12;
  // Two sightings from different cameras closer than this many marker radii
  // on the marker plane are one robot: two robots' centres are at least two
  // radii apart (their rings would overlap), and with a calibration good to
  // a few millimetres the same robot seen twice lands well within it.
  double merge_distance_radii = 0.5;
  // A sighting's weight in the fusion grows with its ring's distance from
  // the image border: 0 where the ring touches the border (a cut ring fits
  // off-centre), full from this many ring radii of margin on.
  double full_weight_margin_radii = 1.0;
  // The least weight, so that a robot only one camera sees, cut by its
  // border, is still reported from that camera.
  double min_weight = 1e-3;
};

}  // namespace mrt::field
