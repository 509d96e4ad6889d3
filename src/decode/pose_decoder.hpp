// Per-cluster robot decoding: the ring's sub-pixel centre, size, shape and
// blur; then, in the ring's fitted frame, the heading from the pentagon and
// the ID from the barcode; and rejection of everything that is not a marker
// (red distractors, clutter). A ring that is found is reported even when
// its marker cannot be read: without an ID, or without a heading.
#ifndef MRT_DECODE_POSE_DECODER_HPP
#define MRT_DECODE_POSE_DECODER_HPP

#include "decode/barcode_reader.hpp"
#include "decode/clustering.hpp"
#include "decode/mosaic_source.hpp"
#include "decode/ring_locator.hpp"
#include "decode/white_balance.hpp"
#include "mrt/mrt.h"

namespace mrt {
namespace decode {

// Every acceptance threshold of the decoder, named once (lengths in units
// of the fitted radius R unless they say px).
struct DecodeThresholds {
  // Ring colour against the channel noise: real rings reach ~150 of 255 in
  // good light, ~30 at 0.4 x exposure under heavy blur.
  double min_ring_level = 12;
  // Share of the rays that must reach the ring inside the frame.
  double min_visible_rays = 3.0 / 8;
  // Share of the visible rays that must find an inlier inner edge: fewer
  // means the "ring" is a partial arc of clutter.
  double min_good_rays = 0.5;
  // How far outside radius_min_px..radius_max_px a fitted radius may lie
  // (a share of the range's ends): the fit's own error, so that rings at
  // the range's ends are not lost to it.
  double radius_tolerance = 0.05;
  // The ring band's half-peak width, R: a printed ring is 0.16 R, blur and
  // motion widen it.
  double min_ring_width = 0.05, max_ring_width = 0.75;
  // RMS of the edge points about the fitted ellipses: R and px.
  double max_residual_r = 0.07, max_residual_px = 0.35;
  // Short over long axis of the ring: tilt and lenses give 0.85 and up, a
  // wide lens's corners less.
  double min_axis_ratio = 0.65;
  // Mean ringness well inside the disc over the ring's: a solid red disc is ~1.
  double max_interior = 0.25;
  // Disc pixels, and the white-black span among them (8-bit levels).
  int min_disc_pixels = 16;
  double min_disc_contrast = 25;
  // The pentagon-only model at the best heading: match and correlation.
  double min_pentagon_score = 0.25, min_pentagon_correlation = 0.6;
  // A heading is reported with a known ID (the whole marker fits it), or
  // without one where the pentagon alone correlates this well: a pentagon
  // half hidden under a cable matches below it at headings tens of degrees
  // off, and the heading is then unknown.
  double min_heading_correlation = 0.75;
  // Correlation of the whole marker (the ID's cells included) with the
  // pixels: clean markers reach >= 0.95 even in noise and blur; below this
  // the cells read are not trusted (the ID becomes unknown).
  double min_marker_correlation = 0.75;
  // A ring with no readable pentagon is still reported (heading NaN) when
  // this share of its visible rays has an inlier edge and its disc has
  // contrast: a robot hidden under a cable is better unknown than lost.
  double min_good_rays_without_pentagon = 0.8;
  // A robot reported with neither heading nor ID stands on its ring alone:
  // the ring's quality (the good rays' share times the edge fit's
  // exp(-(residual / (0.03 R + 0.1))^2)) must reach this. Robots under
  // cables measured 0.8..0.9, those of the harsh mix down to 0.12; an arc
  // of red speckle at the frame's edge, a false robot, 0.035.
  double min_ring_quality_unread = 0.065;
  BarcodeDecision cells;
  // IDs by elimination (id_elimination.hpp), where each ID is on one robot:
  // the ID given must fit about as well as the read's best (behind it by
  // less than elimination_max_behind times the read's needed evidence), and
  // every other free ID behind the given one by elimination_evidence_factor
  // times that evidence. Measured on 4-frame sets of 64 robots (cables 4 px
  // on 30 %, moderate mix, blur 2.0 px): with the read's own bar alone
  // (1 and 1), 5 of 34 IDs given were wrong (cells misread, the true ID not
  // among the close ones: the ID given then fits well behind the best);
  // with these, none of 17.
  double elimination_max_behind = 0.25;
  double elimination_evidence_factor = 2;
  // A read whose ID resolve_id_conflicts gave to another robot (read with
  // twice the evidence) had its best cells wrong: its next
  // ID, now the best free one, fits behind the lost one by at least the
  // read's evidence, so it may lie up to this many times the needed
  // evidence behind. Measured on 16-frame sets of 64 robots, seeds 1 and 7
  // (cables 2 and 4 px, glints, exposure 2.0, the moderate mix, optics-mix):
  // at 1.5, 20 IDs more right and 1 more wrong; at 2, 29 and 2; at 4, 3
  // more wrong in seed 1 alone.
  double elimination_max_behind_after_conflict = 1.5;
  // The evidence an ID needs grows where the marker model describes the
  // pixels less well (lens, glare, dirt, a cable): cells.min_evidence times
  // evidence_outlier_factor when over outlier_share of the pixels fitted no
  // marker, and times evidence_poor_fit_factor when the whole model
  // correlates below poor_fit_correlation.
  double evidence_outlier_factor = 4, outlier_share = 0.05;
  double evidence_poor_fit_factor = 4, poor_fit_correlation = 0.88;
  // A marker across a camera edge (the white balance grid's regions) is
  // read again with each side on its own levels where a side's differ from
  // the side with the most pixels by over side_level_deadband at a Bayer
  // site (cameras' exposure and white balance). An ID of that second read
  // must clear second_read_evidence_factor times the evidence it needs: a
  // second read is a second chance for a misread to pass (overexposed seam
  // robots: one of 27 read again passed the plain bar, with a cell at 0.45,
  // wrongly).
  double side_level_deadband = 0.04;
  double second_read_evidence_factor = 2;
};

struct DecoderConfig {
  float radius_px = 13.0f;    // nominal outer ring radius R at full resolution
  float radius_min_px = 0;    // rings reported: radius_min_px..radius_max_px
  float radius_max_px = 0;    // (0: MRT_RADIUS_RANGE_LOW / _HIGH x radius_px)
  mrt_bayer bayer = MRT_BAYER_GRBG;
  int num_colors = 1;         // 1: red rings only; 2: red and blue
  bool unique_ids = true;     // an ID read on two robots of a frame is a misread (resolve_id_conflicts)
  // The frame's white balance, which each crop is balanced with before its
  // ring colour is read; null: none (gains 1). Must outlive the decoding.
  const WhiteBalance* white_balance = nullptr;
  DecodeThresholds thresholds;

  RadiusRange radii() const;
};

// Where a robot's ID is unknown but its cells narrowed it to a few IDs:
// those IDs (colour offset included) with how far each fits behind the
// best, and the evidence an ID of this read needs, for the frame's
// elimination of the IDs other robots hold (id_elimination.hpp).
struct IdAlternatives {
  IdCandidate ids[BarcodeRead::kMaxCandidates];
  int count = 0;                    // 0: not narrowed (or the ID is known)
  double unlisted_behind = HUGE_VAL;  // every ID not listed fits at least this far behind the best
  double needed_evidence = 0;
};

struct DecodedPose {
  float x = 0, y = 0;  // ring centre, frame px
  float heading = 0;   // radians, (-pi, pi]; NaN when unreadable
  int id = -1;         // 0..63 red, 64..127 blue; -1 unknown
  mrt_color color = MRT_COLOR_RED;
  float confidence = 0;  // 0..1
  float radius = 0;      // fitted R, px
  float id_evidence = 0; // how much better the ID fits than any other, residual variances (0: unknown)
  IdAlternatives alternatives;  // where id is -1 and the cells still narrow it down
  // Set by resolve_id_conflicts (its read ID was taken from it) and by
  // assign_ids_by_elimination (its ID was given so): the frame's counts are
  // counted from these on the robots reported, whatever was dropped after.
  bool id_conflict = false;
  bool id_by_elimination = false;
  // The ID resolve_id_conflicts took from it: another robot's, or (a tie)
  // no one's; never given back by elimination, which would break the tie
  // by chance.
  int lost_id = -1;
};

// What the decoder measured, for reports, tests and tuning; filled as far
// as it got.
struct DecodeDiagnostics {
  mrt_reject_reason reason = MRT_REJECT_OTHER;  // why it returned false
  const char* reject = "";                      // the same in words, more precisely ("" when it did not)
  double x = 0, y = 0;                          // frame px: where the ring was fitted (else the cluster)
  double ring_level = 0, ring_residual = 0, r_inner = 0, r_outer = 0, radius = 0, axis_ratio = 1;
  double interior = 0, blur_sigma = 0, motion = 0;
  int rays_visible = 0, rays_good = 0;
  double black = 0, white = 0;
  double pentagon_score = 0, pentagon_correlation = 0, marker_score = 0, correlation = 0;
  double id_margin = 0, id_evidence = 0, fit_correlation = 0, barcode_residual = 0, barcode_outliers = 0;
  int ambiguous_cells = 0;
};

bool decode_pose(const MosaicSource& src, const DecoderConfig& cfg, const Cluster& cluster,
                 DecodedPose& out);
bool decode_pose(const MosaicSource& src, const DecoderConfig& cfg, const Cluster& cluster,
                 DecodedPose& out, DecodeDiagnostics* diag);

}  // namespace decode
}  // namespace mrt

#endif
