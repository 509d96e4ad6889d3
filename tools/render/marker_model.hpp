// The marker of shared/MARKER.md as a function of marker coordinates
// (units of R; +x forward, +y to the robot's right).
#pragma once

#include <vector>

#include "mrt/mrt.h"

namespace mrt::render {

struct Rgb {
  float r, g, b;
};

enum class MarkerPart { Outside, Ring, Disc, Pentagon, CellBlack, CellWhite };

// Which part covers marker point (u, v) for marker `id` (0..63).
MarkerPart marker_part_at(double u, double v, int id);

// Nominal sRGB colour of a part; Outside has none (returns false).
bool marker_part_colour(MarkerPart part, mrt_color ring, Rgb& out);

// Barcode cell (row 0/1, column 0..2) holding point (u, v), or -1 when the
// point is in no cell. Bit index = 3 * row + column.
int barcode_bit_at(double u, double v);
// Centre of the cell of bit b in marker coordinates.
void barcode_cell_centre(int bit, double& u, double& v);

// Marker coordinates -> image coordinates for a marker at (cx, cy).
void marker_to_image(double cx, double cy, double heading, double radius, double u, double v,
                     double& x, double& y);
void image_to_marker(double cx, double cy, double heading, double radius, double x, double y,
                     double& u, double& v);

// True when every point within `margin` (marker units) of (u, v) lies in the
// same part: a pixel there has that part's colour whatever the blur.
bool marker_point_is_deep(double u, double v, int id, double margin);

}  // namespace mrt::render
