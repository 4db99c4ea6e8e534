// Tuning of the navigator (config/*.yaml). Plain data: the core reads it, src/app loads and
// validates the file. Capacities here are fixed at init; the per-frame path never grows them.
#pragma once

#include <cstddef>
#include <string>

namespace bodynav::core {

struct Tuning {
  struct Loop {
    double rate_hz = 10;  // bounded frame rate
  } loop;
  struct Features {
    std::string type = "orb";  // orb | sift
    size_t per_camera = 300;   // extractor capacity per camera
    double ratio = 0.8;        // Lowe ratio test
    int min_matches = 12;      // fewer: the views are unrelated (similarity = infinity)
    // Frame-to-frame rotation (tracking): only matches within this of straight ahead or behind
    // vote, where walking moves them least (90: all).
    double track_cone_deg = 35;
    // ... about the walk's own axis (see walkAxisRotation), not the body's.
    bool track_axis_search = true;
    // A rotation since the last frame faster than this is a wrong peak (the rig's cameras are
    // 90° apart and a room's walls look alike: home, 94° in one frame of a 9° turn), not a turn.
    double max_turn_rate_deg_s = 360;
  } features;
  struct Graph {
    double new_node_similarity = 48;  // δ: a new node when Ψ(current, last node) exceeds it
    size_t max_nodes = 4000;
    size_t features_per_node = 150;  // per camera
    double new_node_overlap = 0.4;   // new node when matches fall below this share of the first
    size_t min_node_matches = 40;    // fewer matches to the last node: a new place
    // Frames walked since the last node for the end of a recording to become a node of its
    // own (PlaceGraph::finish); 0: always.
    size_t finish_min_frames = 3;
    // A new node at least this often while recording (s), however little the view changed: in
    // open spaces the view changes slowly and nodes fell 7-16 m apart (atrium, mezzanine), so
    // the estimate moved to a turn's node, and its turn was taken, metres early. 0: off (not
    // yet adopted: home was worse with it; see config/default.yaml).
    double max_node_interval_s = 0;
    // The way back along an edge is turned by the tracked frame rotation only when that is
    // more than this off the way walked (a clear turn); else it is straight behind.
    double back_turn_deg = 20;
    // An edge's departure bearing: the mean heading walked over this long after the source node
    // was made; 0: over the whole edge.
    double departure_lead_s = 0;
    // With departure_lead_s, the way back is the reverse of the heading walked over the last
    // departure_lead_s before the next node (the way the walk came in), not of the departure.
    bool arrival_lead = false;
    // An edge's departure is the mean direction the body stepped in (stepDirection, its frames
    // with a measured step), not the mean heading it faced, and its way back the reverse of it
    // turned by the frame rotation (back_turn_deg does not apply).
    bool departure_travel = false;
    // The rotation tracked while recording (frame to frame) is corrected toward the last node's
    // own measurement (guide.gamma_gate_deg, guide.gamma_gain) only within this long after the
    // node was made, near its spot: walking on, a wall beside the walk pulls that measurement
    // by its parallax. (Open loop it was not the main source of the edges' frame rotation
    // errors: see config/default.yaml.) 0: all along the edge.
    double track_correct_max_s = 0;
    // A new node once the body has turned this far from the last node's frame: in a hall a
    // turn barely changes the view, and the edge round a corner led along its chord, across
    // what the walk went round (mezzanine: an L of 16 m round the library's reading tables).
    // 0: off.
    double new_node_turn_deg = 0;
    double new_node_turn_min_s = 0;  // ... when the last node is at least this old (s)
  } graph;
  struct Filter {
    int neighbourhood_hops = 4;
    double transition_sigma_hops = 1.0;
    double epsilon = 1.0;  // likelihood ∝ 1 / (ε + Ψ)
    // Frames 0.1 s apart are far from independent views: each frame's likelihood is raised to
    // this power so that one frame cannot outvote the evidence of the last second.
    double likelihood_exponent = 1.0;
    double lost_confidence = 0.25;
    // A weak view of where the filter is: when the MAP node shares fewer than this many
    // matches with the view, the next frame also looks at the vocabulary's best hits (and their
    // neighbours) beyond the local window, at widen_prior of the window's best prior. The
    // person may have walked off the map's way (sliding along a wall into a stretch never
    // recorded) while the belief, relative to the neighbours, stays sure. 0: off.
    int widen_matches = 0;
    double widen_prior = 0.05;
    // A strong view of somewhere else: every this many frames the vocabulary's best hits beyond
    // the local window are compared too; one that shares at least global_min_matches matches
    // with the view and global_ratio times as many as the window's best node enters the update
    // at the window's best prior, so the likelihood decides. The local belief stays sure while
    // the person walks a look-alike corridor away from it (its confidence is relative to the
    // window alone), and "lost" never comes. 0: off.
    int global_check_frames = 0;
    double global_ratio = 1.5;
    int global_min_matches = 80;
    // While guiding, the person walks toward the goal: the prediction from node j to node i is
    // weighted by exp(advance_bias × (hops(j → goal) − hops(i → goal))), a directed motion
    // prior, on frames where the belt says go and the view is not held still (0: the
    // symmetric Gaussian in hops alone).
    double advance_bias = 0;
    // A geometric check of each node's matches: the rotation each match implies (through the
    // rig's bearing model) is voted in bins this wide, and only the matches within two bins of
    // the peak count toward the likelihood. Matches to a place that only looks alike (the same
    // texture seen elsewhere: the two ends of a corridor) imply rotations scattered around the
    // circle; those to the same place agree up to the parallax. 0: every match counts.
    double verify_bin_deg = 0;
    // A check of each node's matches against the rotation the guidance tracks: the tracked γ
    // (frame to frame since the last node, carried to each window node through the edges'
    // frame rotations) predicts the rotation the node's true matches imply; only the matches
    // within this of it count toward the likelihood. A room's walls alike match coherently,
    // but under a rotation tens of degrees off (home: 53°), which verify_bin_deg cannot tell.
    // A node with no known rotation path is checked as verify_bin_deg checks, about its own
    // peak, within as much. 0: off.
    double verify_track_deg = 0;
    // The same check for the global check's candidates alone (global_check_frames), carried
    // through any number of hops: a candidate enters only where its matches within this of the
    // rotation the tracked γ predicts for it meet global_min_matches and global_ratio (then it
    // is weighed on all its matches, as without the check). Tracked γ and the node frames are
    // both fixed to the ground, so the prediction holds wherever the person is, even when the
    // estimate is wrong; a look-alike room's walls match under a rotation tens of degrees off
    // (home: a study never walked matched a living room node by 34 matches under a rotation 78°
    // off, and the estimate jumped there seven hops from the right one). A candidate with no
    // known rotation path is weighed as without the check. The prediction is only as good as
    // the chain: in mezzanine it is 60-100° off past a few bad edges, and there the check kept
    // the right node out. 0: off.
    double global_verify_deg = 0;
    // ... plus this much per hop it was carried over (each edge's frame rotation was measured
    // while recording: home, 14 hops from the tracked node, the chain was 38° off).
    double global_verify_hop_deg = 0;
  } filter;
  struct Guide {
    double smoothing_s = 0.8;
    double hysteresis_deg = 12;
    double arrive_confidence = 0.5;
    double gamma_gate_deg = 15;  // node measurement accepted within this of the tracked γ
    double gamma_gain = 0.15;    // share of the disagreement corrected per frame
    // Re-anchoring: within 3× this many frames after a jump of the estimate of two hops or
    // more, when the last this many confident node measurements (the frames without one do not
    // count) mostly agree with each other on a disagreement with the tracked γ past
    // gamma_gate_deg, the tracked γ takes it at once. A jump carries γ along the edges' frame
    // rotations, whose errors add up (home: 38° off after a two-hop jump at a corner); one
    // noisy measurement that happens to fall within the gate no longer restarts the wait.
    // Anywhere else, a run of agreeing measurements against the tracked γ is more often a
    // wrong peak that persists (office-loop corridors). 0: off.
    int gamma_reanchor_frames = 0;
    double gamma_reanchor_share = 0.8;  // ... share of them within gamma_gate_deg of their median
    // After 30 frames in a row on the tracked γ alone (the node's measurement outside
    // gamma_gate_deg, or too weak), the node's measurement is taken instead; with this over 0,
    // only once its disagreements with the tracked γ over those frames agree with each other:
    // their median absolute deviation at most this. Open loop over 39 traces the fallback made
    // γ better 48 times and worse 49; where the disagreements had a deviation under 5° it was
    // better 18 times and worse 9 (held beside a door, the jambs' parallax pulled each
    // measurement its own way: home homing 112, 38° off). 0: the fallback as before.
    double gamma_fallback_mad_deg = 0;
    // Reactive heading (Şahin) toward the next via point's view, blended with departure − γ:
    // its weight relative to the departure bearing (0: off), and the least consistency
    // (|Σ u_ij| / pairs) and matches it needs to count.
    double homing_weight = 0;
    double homing_min_consistency = 0.1;
    int homing_min_matches = 20;
    // Which reactive heading every rule that leads by one takes (the lead back, approach, the
    // turn spot, homing_weight): Pairwise, the pairwise rule (homingDirection); Cone, the
    // landmarks' sectors under the tracked rotation (homingCone), carried to another node than
    // the estimated one along the edges, and only where the run of headings the landmarks agree
    // on is at most homing_max_arc_deg wide; Correct, see below. The parallax (arrival, the
    // retreat's end) is the pairwise rule's in all three. `bodynav sim run --scenario heading`
    // measures the estimators open-loop.
    enum class HomingMethod { Pairwise, Cone, Correct };
    HomingMethod homing_method = HomingMethod::Pairwise;
    double homing_cone_scale_deg = 2.0;  // a landmark's full vote from this parallax on
    double homing_max_arc_deg = 40;
    // ... and, over 0, only where the pairwise rule's heading agrees with the cone's within
    // this (open-loop, 3° off the true rotation: where they agree within 30°, 92-97 % of the
    // cone's headings are within 45° of the way, against 64-86 % where they do not).
    double homing_agree_deg = 0;
    // Correct: the cone only corrects. The pairwise rule's heading is kept, with its validity and
    // consistency (every rule that needs a heading has one where it had one), and only its
    // direction is the cone's, where the cone holds and the pairwise median parallax is at least
    // homing_cone_min_parallax_deg (close to the spot a rotation 3° off turns the narrow sectors
    // by as much as the parallax: open-loop, 0-1 m off, the cone under the true rotation ±3° is
    // within 45° in 60-97 % of views against the pairwise rule's 78-89 %; 1-3 m off, 83-93 %
    // against 54-92 %).
    double homing_cone_min_parallax_deg = 0;
    // Cone and Correct: over 0, the cone is taken under the rotation its landmarks agree on best
    // within this of the tracked one (homingConeJoint, in quarter degrees), not under the tracked
    // one itself. Open loop (`--scenario heading`, seed 100, from the true rotation 3° off):
    // mezzanine 8-11° median error against the cone's 13-30° and the pairwise rule's 24-28°;
    // home, near walls, 12-21° against 12-34° and 18-40°.
    double homing_joint_span_deg = 0;
    // At the goal node: head by the reactive heading toward the goal's own view, and say
    // "arrived" only once the median parallax against it (bearing change beyond the rotation)
    // is at most this; 0: off (arrived on the filter's belief alone).
    double arrive_parallax_deg = 4;
    // ... on arrive_frames frames in a row (a run that a view outside the gate breaks).
    int arrive_frames = 5;
    // No frame counts toward "arrived" by the parallax rules (frames, dwell, pass, sparse)
    // whose view matches under this share of the most that one of the goal's neighbours' views
    // matched of the goal's features (PlaceGraph::neighbourShare; matched afresh, as the spot
    // probe matches; the neighbours' at setGoal). The parallax of a landmark on the line between
    // here and the goal is 0 however far off the goal is: seen through a door or down a corridor
    // from metres off, only those match, few, and their median parallax passes the gate. Relative,
    // since what a metre's step keeps of a view differs by place: at a node's spot in a small room
    // a tenth of its features match, in a corridor 7 m off as many. 0: off.
    double arrive_share_of_neighbour = 0;
    // The wait (arrive_edge_share) starts again on a frame two hops off the goal or more only
    // once the estimate has been off for this long in a row; 0: on the first such frame.
    double arrive_around_off_s = 0;
    // No rule says "arrived" before the estimate or the belief has been on the goal for this
    // share of the time the recording took from the goal to its nearest neighbour: in a hall
    // the goal's view is within every gate metres off (the estimate takes the goal at its
    // neighbour's spot, 4-6 m away), while in a small room a node is a second's walk. 0: off.
    double arrive_edge_share = 1;
    // Nor before this share of the recording's time from the node the estimate left two hops
    // off to the goal has passed since it left (along a corridor the goal's view is within the
    // gate metres off, and the estimate can jump from two hops off onto the goal). 0: off.
    double arrive_ring_share = 0;
    // ... where "two hops off" is for this long in a row; a shorter stay is a flicker that
    // neither starts the wait again nor stops its count. 0: a single frame.
    double arrive_ring_off_s = 0;
    // A frame whose view of the goal cannot be compared (fewer than homing_min_matches matches,
    // or no rotation found) counts toward the run at the spot unless this is set: 7.7 m from
    // the goal, against a wall in a room beside it, the estimate sat on the goal on 8-16
    // matches of 600 and the unit said "arrived" (office-loop homing 7).
    bool arrive_needs_view = false;
    // ... or at the spot on arrive_frames frames not in a row, all within the last
    // arrive_sparse_s, while the estimate stayed within two hops of the goal: standing 0.5 m
    // from the goal in a small room, the estimate moved between the goal and nodes one and two
    // hops off (through a wall) every few frames for 30 s, and no run of five on the goal came
    // (home homing 102). The first of them at least the edge wait (arrive_edge_share) before
    // the last, and not while a look found the view still (held). 0: off. At most 32 frames
    // (arrive_frames over that asks for 32).
    double arrive_sparse_s = 0;
    // ... or within this factor of it once the goal has held the belief for arrive_dwell_s and
    // the parallax has not improved for as long (in a small room 4° is ~0.2 m: the person
    // circles round the spot without reaching it); 0: no dwell rule.
    double arrive_dwell_s = 5;
    double arrive_dwell_factor = 3;
    // ... or passing it: within one visit (the goal holding the belief), the parallax's running
    // median over arrive_pass_frames measured frames fell to within this factor of the gate
    // and rose again by arrive_pass_rise_deg; 0: off. (The median: one frame's parallax jumps
    // by 10° and more at a few metres, and a single low frame said "arrived" 3.8 m away.)
    double arrive_pass_factor = 1;
    double arrive_pass_rise_deg = 3;
    int arrive_pass_frames = 3;
    // ... or walking through it, seen by the reactive heading rather than the parallax (which
    // hardly tells 1.5 m from the spot): while the estimate is on the goal or a neighbour, the
    // spot's bearing fixed on the ground (the heading to the goal's view plus the tracked turn)
    // is taken on each frame; kFlipFrames in a row, each within kFlipSpreadDeg of the last,
    // make a sighting, and two sightings at least arrive_flip_deg apart within arrive_flip_s
    // (at most 6 s: the sightings of the last 6.4 s are kept) mean the spot was passed between
    // them. Walking at ~1.1 m/s, a turn of the bearing by 100° within 2.5 s puts the spot
    // within ~1.1 m of the way. 0: off.
    double arrive_flip_s = 0;
    double arrive_flip_deg = 100;
    // The goal's close neighbours: those made within arrive_near_gap_s of it while recording (a
    // walking second is about a metre). They share the belief beside the spot: the goal holds
    // it when the belief on the goal and them is at arrive_confidence, and a frame on one of
    // them does not break the run of frames at the spot.
    double arrive_near_gap_s = 1.5;
    // ... or on arrive_frames frames in a row on the goal's spot by a stricter test, with the
    // estimate on the goal (filter confidence at arrive_confidence, the belief on the goal
    // itself whatever it is, no edge wait): the median parallax within
    // arrive_parallax_deg, the 80th percentile within this, and at least arrive_spot_share of
    // the goal's features matched; only where the goal's nearest neighbour was made at most
    // arrive_spot_max_gap_s from it. Over the open-loop probe's views (sim run --scenario
    // spot, seed 200; share of views taken for the spot within 0.5 m / 1-2 m / 2-3 m off):
    // the median alone, home 62/30/24 %, office-loop 78/66/61 %, atrium 100/47/35 %; with the
    // 80th percentile within 12° and a share of 0.2, 44/0/0 %, 58/8/1 %, 89/10/1 %. In
    // mezzanine's halls (nodes 4-6 s apart) 81/23/10 %. 0: off.
    double arrive_spot_p80_deg = 0;
    double arrive_spot_share = 0.2;
    double arrive_spot_max_gap_s = 2.5;
    // ... or near the goal's spot for long: arrive_near_s of frames whose view of the goal
    // (its own view, matched afresh) is within arrive_parallax_deg, with the estimate within
    // arrive_near_hops of the goal, in a stay that a frame over the gate, or the estimate
    // farther off, ends (a frame whose view cannot be compared neither counts nor ends it).
    // Held still too: 0.6 m from a homing goal, pressed against the hall's end wall, the
    // estimate sat on the goal's neighbours for a minute (the goal's view matched less than
    // theirs) at 0.4-4.0° of the goal's median parallax (home homing 138). Where
    // arrive_spot_max_gap_s allows only. 0: off.
    double arrive_near_s = 0;
    int arrive_near_hops = 2;
    // Blocked: when the view has not moved (against the view blocked_s earlier: parallax, the
    // body's turning taken out, at most blocked_parallax_deg, and at least blocked_share of it
    // matched again) while the belt said go, the
    // person is held by a wall (beside a door, the cue pointing through it): the belt leads
    // back to the current node's own spot (reactive heading) for up to retreat_s, or until
    // the parallax to it is within arrive_parallax_deg, then on again. 0: off.
    double blocked_s = 2;
    double blocked_parallax_deg = 2;
    double blocked_share = 0.2;
    // ... or, when true, whatever share matched again if the near landmarks did not move either
    // (the 80th percentile within blocked_parallax_deg): a person wedged between a counter's end
    // and the wall, turning on the spot, matched 19-20 % of the view again at 0.2° of parallax
    // for two minutes, and no lead back began (mezzanine homing 104, the cafeteria).
    bool blocked_share_held = false;
    double retreat_s = 6;
    // ... and no sooner than retreat_min_s after it began, whatever the parallax says (in a
    // small room the parallax to a node's view a metre off is under the gate). 0: no minimum.
    double retreat_min_s = 0;
    // ... and only once the near landmarks agree (the 80th percentile of the parallax at most
    // this; a metre off a node in a small room the median was 3-5° and under the gate while
    // the 80th percentile was 9-36°). 0: the median alone.
    double retreat_end_p80_deg = 0;
    // ... and it keeps leading to the node it began on (matched on its own) while the estimate
    // moves to a node within this many hops of it: held against a wall between two nodes, the
    // estimate moved between them every second or two, and each move ended the lead back on
    // its first frames (home homings: held 60 s a metre from the goal across the hall's wall,
    // the door 1.5 m west). 0: it ends as soon as the estimate leaves the node.
    int retreat_hold_hops = 0;
    // ... and, when over 0, it ends on the spot's bearing instead of the parallax: once the
    // ground-fixed bearing to the node's spot (reactive heading + tracked turn) is more than
    // this from where it lay on the lead back's first frame with a heading, two frames in a
    // row (the spot passed). A metre or two off a node in a small room the median parallax is
    // under the gate (home homing 125: 0.6° at 1.75 m, held in the kitchen against the hall's
    // wall, the heading to the kitchen door's spot right at 130-150° in the body frame).
    double retreat_pass_deg = 0;
    // ... and only for a lead back that began held (the near landmarks did not move either, and
    // the belt said straight on): walking a corridor the far landmarks barely move, the view
    // looked still and a lead back began, which the parallax ended at once and the bearing did
    // not (office-loop homing 101, turned round at 1 m/s).
    bool retreat_pass_held = false;
    // ... and, over 0, a frame counts toward the spot passed only once the view has moved
    // toward the node's: its median parallax against the node at most this share of the one on
    // the lead back's first frame with a heading. A person held at a wall does not pass the
    // spot, but the heading there jumps by 80-100° from frame to frame (mezzanine homing 103, at
    // the cafeteria's door: the lead back ended after 3 s and the person had not moved).
    double retreat_pass_parallax_share = 0;
    // Blocked on the node's spot itself (nothing to retreat to): the cue turns this far to one
    // side for sidestep_s, to the other side the next time; 0: off.
    double sidestep_deg = 0;
    double sidestep_s = 1.5;
    // ... once this many looks in a row (every blocked_s) found the view not moving: walking a
    // corridor one look now and then does (the landmarks that moved are the ones no longer
    // matched), a person held at a door jamb every look.
    int sidestep_looks = 1;
    // Approach: while the view's median parallax against the estimated node's own view is over
    // approach_parallax_deg (the estimate moved on metres before the node's spot, in a hall) and
    // the way to the spot (reactive heading) is within approach_max_turn_deg of the node's way
    // on, the cue leads to the spot first; 0: off.
    double approach_parallax_deg = 0;
    double approach_max_turn_deg = 100;
    // Turn spot: at a node where the way on turns at least this far from the way in (from the
    // node the estimate came from), the cue leads by the reactive heading to the node's own spot
    // until the spot is passed (the heading to it two frames in a row more than 90° off the way
    // in) or turn_spot_max_s have gone, and only then along the way on. The estimate takes a
    // node half an edge before its spot, and a turn taken there (or half a metre late) meets
    // the wall beside the door (home). The heading to a spot within 1.75 m was within 45° of
    // the true bearing on 77-97 % of frames, while the parallax hardly told 0.25 m from
    // 1.5 m. 0: off.
    double turn_spot_deg = 0;
    double turn_spot_max_s = 4;
    // ... and leads only while the heading to the spot is within this of the way in (a spot
    // further aside is an estimate that lags a walk beside the way, not a turn taken early).
    double turn_spot_cone_deg = 90;
    // ... and, true, the lead goes along the way in (the reverse of the edge back to the node the
    // estimate came from, less the rotation), not by the reactive heading, for up to that edge's
    // recorded time instead of turn_spot_max_s. In a hall the estimate takes a turn node 5-9 m
    // before its spot (its view matches better than the last node's at that range), where the
    // reactive heading is poor and the node's way on points into a wall or a table.
    bool turn_spot_way_in = false;
    // The way on held: when the estimate falls back a hop from the node nearest the goal that it
    // was on lately (within this many seconds of its last frame there), the cue keeps that
    // node's way on (the rotation against its frame carried on frame to frame). Past a doorway
    // the estimate moves to and fro between the door's node and the one before it, and each frame
    // back led on toward the door again, straight across a narrow hall into the room opposite
    // (home). 0: off.
    double regress_hold_s = 0;
    // Detour: no step nearer the goal (the fewest hops from the estimate to it on the shortest
    // path, since the walk began or the last step) for detour_after_s of being guided, the
    // person is caught at an obstacle the cue points through (a table in a hall, the wall
    // beside a door) and slides along it to where the way is square to it. The cue turns
    // detour_deg to one side for detour_s, then after detour_gap_s of the plain cue to the
    // other side for twice as long, and so on (up to 8 x detour_s), until a step is made; 0: off.
    double detour_after_s = 0;
    double detour_deg = 120;
    double detour_s = 4;
    double detour_gap_s = 6;
    // Path following: the cue is turned by this share of the difference between the rotation
    // measured on the landmarks ahead (within ahead_cone_deg of the way to go) and the tracked
    // one (free of parallax), which steers a walker who has drifted sideways back onto the
    // taught path; 0: off.
    double ahead_gain = 1;
    double ahead_cone_deg = 60;
    // Back out of what the map never saw: when the estimated node shares fewer than
    // backtrack_matches matches with the view for backtrack_after_s while the belt says go (the
    // person has walked off the map: into a room the recording never entered), the cue leads
    // back the way the body walked since it last shared them (the reverse of the mean heading
    // walked, fixed to the ground by the tracked turning) for up to backtrack_factor times as
    // long, or until the map is in view again; only then "lost". Mezzanine homing 108: led 4 m
    // into a side room off the corridor on the tracked rotation alone (the estimate on a node
    // 15 m off, 2-6 matches with any node), then "lost" at its far wall for 11 minutes, turning
    // on the spot with the door 4 m behind. 0: off.
    double backtrack_after_s = 0;
    int backtrack_matches = 10;
    double backtrack_factor = 1.5;
    // Keeping off the walls: a wall nearer than wall_clear_m beside the walk (from the step's
    // parallax, sideFlow, at a pace of walk_speed_mps) turns the cue away from it, up to
    // wall_turn_deg at the wall itself; with walls near on both sides (a doorway) the nearer
    // one wins by its margin; 0: off.
    double wall_clear_m = 0;
    double wall_turn_deg = 30;
    double walk_speed_mps = 1.1;
    // When the filter's estimate jumps up to this many hops, the tracked γ is carried over along
    // the path's frame rotations; a longer jump takes the node's own measurement.
    int track_jump_hops = 3;
    // The node's own measurement of γ votes with the matches within this of straight ahead or
    // behind (see features.track_cone_deg); 90: all.
    double measure_cone_deg = 90;
    // The node's own measurement of γ refined by the step's sign test (translationFreeRotation):
    // the rotation under which every landmark's bearing change is a straight step's parallax.
    bool measure_translation = false;
  } guide;
  struct Closure {
    bool enabled = true;
    size_t max_words = 1000000;   // vocabulary capacity
    double word_radius_orb = 40;  // Hamming bits
    double word_radius_sift = 200;
    size_t candidates = 10;        // vocabulary hits kept per node
    double min_similarity = 0.08;  // TF-IDF cosine that counts as a look-alike
    size_t window_nodes = 12;      // newest nodes aligned against the map
    size_t min_length = 4;         // aligned nodes needed to close a loop
    double min_score = 3.0;        // Smith–Waterman score needed
    double exclude_s = 30;         // nodes younger than this are not revisits
    size_t verify_min_matches = 40;
    // Following a closed loop node by node, after a node that did not merge a pair needs at
    // least this many matches (the walk may have turned off the revisit at a junction, and a
    // weak view a few metres along the old walk still passes verify_min_matches).
    size_t follow_resume_matches = 60;
    // An opening alignment is merged only once one of the next confirm_nodes new nodes follows
    // it (a map node within 3 hops of its last pair, at the rotation the walk predicts, with
    // follow_resume_matches); 0: merged at once. A look-alike stretch (a parallel corridor
    // with the same posters on one wall) aligns, but the walk does not go on along it. While
    // following, a pair with fewer than follow_resume_matches, or one seen from one side, waits
    // for the next node to follow it (0: merged at once, and one-sided pairs refused).
    size_t confirm_nodes = 2;
    double verify_min_confidence = 0.3;
    // A loop opens only when in at least half its pairs no 60° sector of bearings holds more
    // than this share of the matches (one repeated object — a notice board, a sign — matches
    // from one direction; the same place matches all round). A follow pair above it merges only
    // when it has follow_resume_matches and the next node follows it.
    double max_sector_share = 0.7;
    double max_half_share = 0.9;  // ... nor one half of the view more than this
    // The merged pairs' rotations must agree with the walk's, within this (follow: against the
    // path through the last merge; an opening alignment: pair against pair).
    double max_rotation_error_deg = 30;
    // A walk that turns back to where it was between retrace_min_s and exclude_s ago closes on
    // one pair (LoopCloser::tryRetrace); 0: off.
    double retrace_min_s = 3;
    // ... and the walk on from a retrace is followed node by node as from a closed loop, its
    // candidates the map nodes at least retrace_min_s old (not exclude_s): the walk back along a
    // hall makes a node every metre or so beside the ones made walking out, and with only the
    // one pair merged the two passes stayed apart, so the plan from a node of the walk back led
    // out to the turn and back again (home homing 112: 40 s to and fro in the hall between two
    // nodes 0.5 m apart). false: only the one pair.
    bool retrace_follow = false;
    // ... and only where the two views are of (about) the same spot: the median parallax of
    // their landmarks (homingDirection) at most this. A retrace pair a metre apart (the room's
    // door on the way in, a step inside it on the way out) merged, and the walk out's next edge,
    // now leaving the node on the way in, led along its chord into the wall beside the door
    // (home replays 114, 119). 0: any parallax.
    double retrace_max_parallax_deg = 0;
    // ... and a pair over it is linked instead (an edge each way, along the reactive heading
    // between the two views), so that the plan still skips the detour but leaves from the node
    // the walk left by.
    bool retrace_link_far = false;
    // A walk that crosses where it was between retrace_min_s and exclude_s ago, at any angle
    // (LoopCloser::tryCross): a new node whose view is of (about) the same spot as an older one
    // at least three hops off is linked to it (an edge each way along the reactive heading).
    // Walking out along home's hall to the bedroom and back past the same spot, the walk back
    // made its own nodes 0.4-1 m beside the ones walking out, and the plan home from them led out
    // to the bedroom's door and back (home homing 102: 60 s to and fro in the hall). The pair
    // must pass the feature check with a rotation confidence of at least
    // cross_link_min_confidence, match more than the new node does with the node before it, have
    // a walk between that turned by cross_link_min_turn_deg or more (along a hall, views 10-30 m
    // apart on the same straight walk matched with a median parallax under 2°), agree with the
    // walk's rotation within cross_link_rotation_deg, and have its landmarks' median parallax at
    // most cross_link_parallax_deg and their 80th percentile at most cross_link_p80_deg. 0: off.
    double cross_link_parallax_deg = 0;
    double cross_link_p80_deg = 10;
    double cross_link_rotation_deg = 15;
    double cross_link_min_turn_deg = 60;
    double cross_link_min_confidence = 0.5;
    size_t relocalize_candidates = 12;  // vocabulary hits the lost filter looks at
  } closure;
};

}  // namespace bodynav::core
