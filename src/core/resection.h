// Where the view is against a node's spot, from the landmarks the node shares with a
// neighbour: the two nodes' views, their relative pose taken from the edge between them (the
// departure bearing and the frame rotation, the spacing as the unit of length), triangulate
// the shared landmarks in the node's frame; the view's bearings to them then fix its rotation
// and position (a resection). Two views alone, bearings only, fix neither: in the plane every
// two rays meet, and only the landmarks' sides of the way (homingCone's sectors) are known.
#pragma once

#include <cstdint>
#include <vector>

#include "features.h"
#include "rig_model.h"

namespace bodynav::core {

struct Resection {
  bool valid = false;
  double gamma_deg = 0;      // the view's rotation against the node's frame (as relativeRotation)
  double direction_deg = 0;  // body frame: the way to the node's spot
  double distance = 0;       // to the spot, in the spacing of the two nodes
  int landmarks = 0;         // the view's matches with a triangulated landmark (or a far one)
  int inliers = 0;           // ... those within the inlier gate at the pose found
  int near_inliers = 0;      // ... of them, landmarks with a position (not only a direction)
};

struct ResectionParams {
  double gamma0_deg = 0;             // the search's middle
  double range_deg = 180;            // rotations gamma0 ± range are tried
  double step_deg = 2;               // ... in steps of this, then refined round the best
  double inlier_deg = 3;             // a landmark's bearing within this of the pose's
  double min_triangulation_deg = 2;  // rays meeting at less than this: a direction only
  int pairs = 40;                    // landmark pairs tried per rotation
  uint64_t seed = 1;
};

// node_to_neighbour: matches of the node's features (a) with the neighbour's (b).
// neighbour_bearing_deg: the neighbour's spot from the node's, in the node's frame;
// neighbour_rotation_deg: yaw(neighbour) − yaw(node).
// now_to_node: matches of the view's features (a) with the node's (b).
Resection resect(const RigModel& rig, const FeatureSet& now, const FeatureSet& node,
                 const FeatureSet& neighbour, const std::vector<Match>& now_to_node,
                 const std::vector<Match>& node_to_neighbour, double neighbour_bearing_deg,
                 double neighbour_rotation_deg, const ResectionParams& p = {});

}  // namespace bodynav::core
