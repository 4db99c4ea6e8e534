// Where the body stands against a node's spot, from three views: the node's own, a neighbour's
// (the edge between them says where the neighbour's spot lies, up to scale, and how its frame
// is turned) and the view now. Two views of bearings alone bound the way between them only by
// which side each landmark moved to (homingCone's sectors); a third view fixes the landmarks'
// layout up to scale, and the body's place and rotation against it follow from three bearings
// or more (resection). The scale cancels in every direction derived from it, so no distance is
// ever assumed: positions are in units of the edge's length.
#pragma once

#include <cstdint>
#include <vector>

#include "core/features.h"
#include "core/rig_training.h"

namespace bodynav::core {

// A landmark the node's view shares with its neighbour's: the node's feature index and its
// position in the node's frame (the node's spot at the origin, its heading along +x, the
// neighbour's spot at distance 1).
struct EdgeLandmark {
  uint32_t feature = 0;
  double x = 0, y = 0;
};

// Triangulates the matches between a node's view (a) and its neighbour's (b): the neighbour's
// spot at bearing `departure_deg` in the node's frame, its frame turned by `rotation_deg`
// (yaw_neighbour − yaw_node). A landmark is kept where its two rays meet in front of both spots
// at an angle of at least `min_angle_deg`, within `max_range` edge lengths of the node. `out`
// is sorted by feature index (one per feature).
void triangulateEdge(const RigModel& rig, const FeatureSet& node, const FeatureSet& neighbour,
                     const std::vector<Match>& matches, double departure_deg, double rotation_deg,
                     double min_angle_deg, double max_range, std::vector<EdgeLandmark>& out);

struct Resection {
  bool valid = false;
  double x = 0, y = 0;      // the body's place in the node's frame (edge lengths)
  double gamma_deg = 0;     // yaw_now − yaw_node
  int landmarks = 0;        // triangulated landmarks seen now
  int inliers = 0;          // ... whose bearing the pose explains within inlier_deg
  double residual_deg = 0;  // the inliers' median bearing residual
  // Body-frame direction to a point of the node's frame (counter-clockwise positive).
  double directionTo(double px, double py) const;
};

// The body's pose in the node's frame from the bearings now (matches: a = now, b = the node's
// feature) of the triangulated landmarks `lm` (sorted by feature). The rotation is searched
// within `span_deg` of `gamma0_deg` (the tracked or measured rotation), the place solved by
// least squares at each, the best taken by the truncated squared bearing residual (truncated at
// `inlier_deg`), then refined on its inliers. Valid with at least `min_inliers` inliers, half the
// landmarks seen or more, and lines of sight spread enough to fix the place.
Resection resect(const RigModel& rig, const FeatureSet& now, const std::vector<Match>& matches,
                 const std::vector<EdgeLandmark>& lm, double gamma0_deg, double span_deg = 20.0,
                 double inlier_deg = 3.0, int min_inliers = 6);

}  // namespace bodynav::core
