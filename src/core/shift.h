// Robust horizontal shift between two views from matched features: a histogram vote over the
// per-match horizontal offsets (dx = x_b − x_a), then a sub-pixel refinement (mean of the offsets
// inside the winning peak). Mismatches spread over the histogram and do not move the estimate;
// this is Bearnav's heading estimator, and the same vote serves the rotation between two views
// (via a camera's pixel-to-bearing model: rotation ≈ −k_deg_per_px · shift_px).
//
// Sign: shift_px > 0 means the content moved right in b relative to a.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "features.h"

namespace bodynav::core {

struct ShiftParams {
  float bin_px = 10.0f;  // histogram bin width (pixels)
  // Only offsets within ±max_abs_dx take part (the search range).
  float max_abs_dx = std::numeric_limits<float>::infinity();
  // Matches whose vertical offset |y_b − y_a| exceeds this are ignored (a forward-looking camera
  // on a level path sees the same place at about the same height). Infinity = no restriction.
  float max_abs_dy = std::numeric_limits<float>::infinity();
  // The refinement averages the offsets within ±refine_px of the peak's centre (0 = bin_px).
  float refine_px = 0.0f;
  int min_votes = 3;  // fewer votes in the peak = not valid
  int camera = -1;    // ≥ 0: only matches on this camera (in both sets); −1: any camera, but a
                      // match counts only when both features are on the same camera
};

struct ShiftEstimate {
  double shift_px = 0;  // positive = b's content is right of a's
  int votes = 0;        // offsets inside the refinement window around the peak
  int used = 0;         // matches that passed the camera / dy / range filters
  // In [0, 1]: (offsets in the densest bin − offsets in the densest other bin clear of the peak)
  // / used. Near 0 for unrelated views (the votes spread out evenly), near 1 when almost every
  // match agrees on one offset.
  double confidence = 0;
  bool valid = false;  // votes ≥ min_votes
};

// Matches made for a shift (or rotation) vote rather than for Ψ: each feature of `a` takes its
// nearest neighbour in `b` among the features on the same camera with |y_b − y_a| ≤ max_abs_dy,
// kept only when mutual (that feature's nearest in `a`, within the same band, is this one), with
// an optional ratio test and a distance cap. Across seasons the ratio test of matchFeatures throws
// away most true matches (their descriptors changed, so the best is rarely far ahead of the
// second); the vote rejects the false ones instead.
struct ShiftMatchParams {
  float max_abs_dy = 60.0f;  // pixels; infinity = no band
  float ratio = 1.0f;        // best < ratio · second; ≥ 1 = no ratio test
  float max_distance = std::numeric_limits<float>::infinity();  // Hamming (ORB) or L2 (SIFT)
};
// O(|a|·|b|) distances (fewer with a band); allocates per-call scratch of |b| entries.
void matchForShift(const FeatureSet& a, const FeatureSet& b, const ShiftMatchParams& params,
                   std::vector<Match>& out);

// The shift from matches between `a` and `b` (from matchForShift or matchFeatures).
ShiftEstimate estimateShift(const FeatureSet& a, const FeatureSet& b,
                            const std::vector<Match>& matches, const ShiftParams& params);

// The same vote over plain offsets: pixels, or any other unit with matching params (e.g. degrees
// for per-match bearing differences; the axis is linear, so wrap such angles into one range
// first). `dy` may be empty (no dy filter) or as long as `dx`. Allocates two scratch vectors.
ShiftEstimate voteShift(const std::vector<float>& dx, const std::vector<float>& dy,
                        const ShiftParams& params);

}  // namespace bodynav::core
