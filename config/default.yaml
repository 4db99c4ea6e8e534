# bodynav tuning. Every key is checked at load: unknown keys and out-of-range values are errors.
loop:
  rate_hz: 10             # frames per second the navigator processes [1, 30]
features:
  type: orb               # orb | sift
  per_camera: 300         # features kept per camera per frame [50, 2000]
  ratio: 0.8              # ratio test for matches [0.5, 0.95]
  min_matches: 12         # fewer matches: the views are unrelated [4, 200]
  track_cone_deg: 35      # the rotation since the last frame is voted by the matches within
                          # this of straight ahead or behind (camera 0 faces ahead), which
                          # walking moves least; 90: all [5, 90]
  track_axis_search: true   # ... about the walk's own axis, where the features ahead and behind
                          # agree (walking at an angle to where one faces: sliding along a
                          # wall, turned in a doorway), not the body's. Tuning seeds 100-103:
                          # office-loop 9 -> 10 of 12, home 1 -> 3 of 8; atrium 11 of 12
  max_turn_rate_deg_s: 360  # a rotation since the last frame faster than this is a wrong peak
                          # (cameras 90° apart, walls alike), not a turn [30, 3600]
graph:
  new_node_similarity: 48 # δ on Ψ (mean Hamming distance for ORB) [1, 256]
  max_nodes: 4000         # place-graph capacity [10, 100000]
  features_per_node: 150  # kept per camera per node [20, 2000]
  new_node_overlap: 0.4   # new node when matches to the last node fall below this share of
                          # the matches just after it was made [0.05, 0.95]
  min_node_matches: 40    # fewer matches to the last node: a new place [4, 2000]
  finish_min_frames: 3    # frames walked since the last node for the end of a recording to
                          # become a node of its own (where homing starts) [0, 1000]
  back_turn_deg: 20       # an edge's way back is turned by the tracked rotation only when it
                          # is more than this off the way walked; else straight behind (home
                          # seed 100: two ways back 31-33° off the true bearing, at 15° of
                          # turn). 10, tuning seeds 100-102: 20 of 27 either way (home homing
                          # 102 3.8 -> 5.2 m out): not adopted. 0 (always turned): on home
                          # homing 100's map the ways back's error falls from a median of 9.5°
                          # (max 33°) to 5.7° (max 22°), yet home's tuning seeds give 3 of 9
                          # against 4 (point-to-point 100 lost 3.1 m out; homing's node
                          # accuracy 0.36/0.26/0.77 -> 0.48/0.59/0.53, none home): not adopted.
                          # 180 (always straight behind: through the door the walk came in by,
                          # not along the chord into its jamb), home seeds 110-113: 6 of 12
                          # against 8 (homing 111, point-to-point 110 and 111 lost): not
                          # adopted [0, 180]
  departure_lead_s: 0     # an edge's departure bearing: the mean heading walked over this long
                          # after the source node was made (a walk that turns before the next
                          # node has its mean heading along the chord, across a door's jamb or
                          # a table); 0: over the whole edge. 1 s, home seeds 110-113: 4 of
                          # 12 against 8 (every replay lost, rotation p95 20.5° against 10.2°;
                          # the way back is still turned from it as from the mean): not
                          # adopted [0, 60]
  arrival_lead: false     # with departure_lead_s: an edge's way back is the reverse of the
                          # heading walked over the edge's last departure_lead_s (the way the
                          # walk came in), not of its first; false: as the departure. With
                          # departure_lead_s 1, home 110-125 homings: 1 of 16 against 7 (won
                          # none, lost 6; stopped there). The body turns into a corner before
                          # its spot (the walker heads for a point 0.7 m on), so the heading
                          # near a node is the next edge's, not this one's. Not adopted
  departure_travel: false # an edge's departure is the mean direction the body stepped in (each
                          # frame's step from its landmarks' parallax, rotation taken out), not
                          # the mean heading it faced: the body turns before a corner and
                          # walks at an angle through doors, and its heading is not the
                          # edge's chord; the way back is then always the reverse, turned by
                          # the frame rotation (back_turn_deg does not apply). Open loop, the
                          # edges' departure error against the true chord (the same walks and
                          # nodes): home maps of seeds 171 and 191, median 6 -> 4-5°, p90 15-16
                          # -> 11°, max 24-33 -> 14-16°; but office-loop 171 and 175 (long
                          # corridors, walked facing the way), median 1 -> 5-6°, p90 3-4 ->
                          # 15-19°, max 21-33 -> 61-68°. Bearings alone bound a step's
                          # direction only by which side each landmark moved to; the one step
                          # length over every landmark's distance that the fit assumes is far
                          # off beside two parallel walls. Without the constant term (the
                          # rotation's error): home 4-5°, office-loop 6-7°; by the sides alone
                          # (the arc most landmarks agree on): office-loop 4° median, p90
                          # 15-17°. Not screened closed loop
  track_correct_max_s: 0  # the rotation tracked while recording is corrected toward the last
                          # node's own measurement only within this long after the node was
                          # made (walking on, a wall beside the walk pulls that measurement by
                          # its parallax; mezzanine's frame rotations were 4-9° off on straight
                          # stretches of 2 s, 40° on one edge); 0: all along the edge. Open
                          # loop, seed 200, each edge's frame rotation against the truth (|error|
                          # median / 90th percentile / max, and the sum over the route) with 0,
                          # 0.5 and 0.01 s: home 2.9/6.1/9.1° 28°, 2.7/5.9/7.2° 27°, 1.8/3.9/
                          # 7.9° 24°; atrium 2.2/7.6/10.9° 54°, 1.8/5.5/7.5° 29°, 1.5/5.5/7.8°
                          # 24°; office-loop 1.4/4.3/21.6° -49°, 1.7/5.9/13.3° -47°, 1.9/6.8/
                          # 12.6° -30°; mezzanine 1.5/7.5/38.8° 3°, 2.5/6.5/30.6° 67°, 2.3/6.3/
                          # 30.7° 72°. Without the correction the tracking drifts on its own (a
                          # degree every two edges in mezzanine), and the worst edges (7-11 s
                          # long, round a hall's corner) stay 30° off: not screened [0, 600]
  new_node_turn_deg: 0    # a new node once the body has turned this far from the last node's
                          # frame: in a hall a turn barely changes the view, and an edge round
                          # a corner led along its chord, across what the walk went round
                          # (mezzanine homing 101: held 130 s, then for good, at the library's
                          # reading tables, on an L of 16 m between two nodes); 0: off. 45:
                          # mezzanine homing 101 goes round the upper desk now, but is held at
                          # the lower one and then at the library's south wall beside C2's
                          # door, 111 m out (124 m off); home 0 of 9 against 4 (node accuracy
                          # 51 %, 34 nodes against 23-26: nodes on the spot at every turn).
                          # Not adopted [0, 180]
  new_node_turn_min_s: 0  # ... when the last node is at least this old (s): in small rooms the
                          # nodes are a second apart and turn on the spot. 3 with the turn at
                          # 45: home 2 of 9 against 4 (seed 100's map unchanged and its runs
                          # the same; seed 102's one node more, point-to-point 102 ends 1.9 m
                          # out, and point-to-point 101 is lost). 6 with the turn at 45: no
                          # map of office-loop, atrium or home seeds 200-203 changes (nor home
                          # and office-loop 1-3); mezzanine homings 101-108 5 of 8, 4 against 4
                          # on the 7 with known defaults (105, 108 won; 101, 107 lost, held at
                          # the library's reading tables 124 m out). Not adopted [0, 600]
  max_node_interval_s: 0  # a new node at least this often (s) however little the view changed
                          # (open halls: nodes 7-16 m apart, a turn's node took over metres
                          # early); 0: off. 2 s, tuning seeds: atrium 7 -> 8 of 9, office-loop
                          # 5 of 6 either way, home 7 -> 5 of 12: not adopted. 3 s, tuning
                          # seeds 100-102: mezzanine homing 101 home in 399 s (off: caught at
                          # the library's reading tables), but home 4 -> 2 of 9 (point-to-point
                          # 101 and 102 ended 2.5 and 1.9 m out) and office-loop replay 100
                          # failed (2.9 m out): not adopted. 4 s, tuning seeds 100-102: home
                          # 4/9 and office-loop 8/9 either way (their maps barely change),
                          # atrium 8 -> 7 of 9 (replay 101 lost), mezzanine 3 of 9 either way
                          # (different runs won): not adopted. 3 s again, with the global
                          # check on: mezzanine homing 100-103 3 of 4 against 1 (101 and 103
                          # home; 150-156 nodes against 121-129), home 110-129 23 of 60
                          # against 22, office-loop and atrium 100-105 30 of 36 against 33;
                          # mezzanine seeds 1-3 still fail their homings with it. Not
                          # adopted [0, 600]
filter:
  neighbourhood_hops: 4   # the filter's local window [1, 50]
  transition_sigma_hops: 1.0  # the prediction: a Gaussian in hops from each node, its weights
                          # not normalized. Normalizing each node's weights to sum to one (a
                          # Markov kernel over the nodes within three hops, so that a chain's
                          # end keeps its belief: home homing 163) was tried and taken out:
                          # paired against the defaults on fresh home 170-189, 26 of 60 against
                          # 37, won 2, lost 13, node accuracy median 0.823 against 0.910 [0.1, 20]
  epsilon: 1.0
  likelihood_exponent: 1.0  # each frame's likelihood to this power (frames 0.1 s apart are not
                            # independent views; 0.3 with transition_sigma_hops 0.6 raised node
                            # accuracy in home; with both, tuning seeds 100-102: home 1 of 9
                            # against 4 of 9. Not adopted [0.01, 1]
  lost_confidence: 0.25   # below: "lost" [0, 1]
  widen_matches: 0        # a weak view (the estimate's node shares fewer matches than this):
                          # the next frame also weighs the vocabulary's best hits beyond the
                          # local window, at widen_prior of its best prior, for a person led
                          # off the map's way while the belief stays sure; 0: off. 50: home
                          # replay 104 home (0.50 m out; node accuracy 0.85 against 0.05, the
                          # estimate had sat on node 2 for 45 s at 43 matches against 26-33
                          # for the rest), home seeds 100-105 7 of 18 against 6; seeds 100-102
                          # office-loop 7 of 9 against 8, atrium 6 of 9 against 8 ("arrived"
                          # 2.01 and 2.40 m out), 16 of 27 against 20. Not adopted [0, 2000]
  widen_prior: 0.05       # [1e-6, 1]
  global_check_frames: 5  # every this many frames, the vocabulary's best hits beyond the local
                          # window are compared too; one with global_min_matches matches and
                          # global_ratio times the window's best enters at the window's best
                          # prior (the local belief stays sure in a look-alike hall while the
                          # person walks away from it: home homing 111, the person at node 1
                          # with 151 matches, the estimate on node 14 with 54, 13 hops off)
                          # (0: off). 5 against 0: home 110-129 22 of 60 against 21 (homings
                          # 5 against 2), office-loop and atrium 100-108 50 of 54 against 48,
                          # none lost; node accuracy 0.79 against 0.70 (home) [0, 1000]
  global_ratio: 1.5       # [1, 10]
  global_min_matches: 80  # [4, 2000]
  advance_bias: 0         # while the belt says go, the person walks toward the goal: the
                          # prediction from a node to one a hop nearer the goal is weighted
                          # by e^this (a directed motion prior: in home the estimate lagged a
                          # node behind at the kitchen door); 0: symmetric in hops. 0.3,
                          # tuning seeds 100-102: 18 of 27 against 20 (home 3 against 4,
                          # point-to-point 100 lost; atrium replay 101 lost); home homing's
                          # node accuracy rose (0.36 -> 0.61, 0.26 -> 0.80) yet none of the
                          # three arrived: the lag is not what fails them. Not adopted [0, 5]
                          # 0.3 against the defaults, paired (sim compare), home 110-129: 40
                          # of 60 either way, won 8, lost 8 (sign test p = 0.6 each way; every
                          # end moved; homing 114, the kitchen door's lag, still lost). Not adopted
  verify_bin_deg: 0       # geometric check: only the matches that agree (within two bins this
                          # wide) on the rotation they imply count toward a node's likelihood
                          # (a look-alike place's matches scatter); 0: all count. Home, tuning
                          # seeds 100-102: 5 -> 2 of 9, 15 -> 3 of 9 against 4 (replay 101
                          # through the kitchen door with 15; point-to-point 100 and replay
                          # 102 lost, node accuracy 0.92 -> 0.28, 0.90 -> 0.22: a room's
                          # walls alike match coherently under a wrong rotation, 53° off, and
                          # the true node's matches spread by the parallax count less). Home
                          # homing's node accuracy rose (0.36 -> 0.83 at 5) yet none arrived.
                          # Not adopted [0, 45]
  verify_track_deg: 0     # only the matches within this of the rotation the guidance tracks
                          # (carried to each node through the edges' frame rotations) count
                          # toward its likelihood: look-alike walls match under a wrong
                          # rotation; 0: off. 30, tuning seeds 100-102: 19 of 27 against 20:
                          # office-loop 9 of 9 against 8 (point-to-point 102 home 0.22 m, it
                          # had said "arrived" 2.41 m out; homings 101, 102 in 161, 135 s
                          # against 265, 250 s; node accuracy 95 %), atrium 7 against 8
                          # (replay 101 lost 2.3 m out), home 3 against 4 (replay 101 through
                          # the kitchen door; point-to-point 100 and replay 102 lost, node
                          # accuracy 0.92 -> 0.29, 0.90 -> 0.28). 60: home 3 of 9 (homing
                          # 100 "arrived" 4.2 m out). Not adopted [0, 180]
  global_verify_deg: 0    # the global check's candidates count only by their matches within
                          # this of the rotation the tracked γ predicts for them (carried
                          # through any number of hops; tracked γ and the node frames are fixed
                          # to the ground, so it holds where the estimate is wrong): home homing
                          # 201 walked into the study, never recorded, and the estimate jumped
                          # seven hops to a living room node on 34 matches 78° off; 0: off.
                          # 30 alone kept out the good jump there too (14 hops from the right
                          # node, the chain 35° off). 20 with global_verify_hop_deg 3: fresh
                          # seeds 200-203 (office-loop, atrium, home) 31 of 36 against 30
                          # (home homing 201 home 0.27 m out, nothing else changed; node
                          # accuracy mean 0.921 against 0.916); mezzanine homings 101-108 5 of 8
                          # against 4 (108 won; 101, 102, 106, 107 home as before), but their
                          # node accuracy median 0.67 against 0.88 (104 0.70 -> 0.27, 107 0.90
                          # -> 0.63). It met its rule, but not where the chain is wrong: in
                          # mezzanine (seed 104) the frame rotations of a few long edges round
                          # a hall's corner are 15-40° off, and past them the chain is 60-100°
                          # off, so the check keeps the right node out. Seeds 1-3, all four
                          # worlds: 23 of 36 either way (office-loop replay 1 won, mezzanine
                          # point-to-point 3 lost), mezzanine node accuracy median 0.27 against
                          # 0.91. Off until the chain's bad edges are known [0, 180]
  global_verify_hop_deg: 0  # ... plus this much per hop carried over (each edge's frame
                          # rotation was measured while recording: in home, 14 hops from the
                          # tracked node, the chain was 38° off; in atrium, 30 hops, 23°) [0, 90]
guide:
  smoothing_s: 0.8        # cue direction time constant. 0.4 (a corner's turn shown sooner),
                          # paired against 0.8 on fresh home 170-189: 30 of 60 against 37, won
                          # 4, lost 11 (five point-to-points), rotation p95 median 10.9° against
                          # 18.4°, node accuracy median 0.879 against 0.910. Not adopted [0, 10]
  hysteresis_deg: 12      # belt moves to another motor only past this [0, 90]
  arrive_confidence: 0.5  # filter confidence needed to say "arrived" [0, 1]
  gamma_gate_deg: 15      # a node's rotation is used when within this of the tracked one [1, 180]
  gamma_gain: 0.15        # share of the disagreement corrected per frame [0, 1]
                          # (both also correct the rotation tracked while recording)
  gamma_reanchor_frames: 0  # re-anchoring: within 3x this many frames after a jump of the
                          # estimate of two hops or more, when the last this many confident
                          # measurements of the node's rotation mostly agree
                          # (gamma_reanchor_share within gamma_gate_deg of their median) on a
                          # disagreement past the gate, the tracked rotation takes it at once
                          # (a jump carries it along the edges' frame rotations, whose errors
                          # add up: home homing 101, 38° off after a two-hop jump at a corner,
                          # held there by measurements that now and then fell within the
                          # gate); 0: off. 10, tuning seeds 100-102: 14 of 25 runs against 19
                          # with it off (home 3 of 9 against 4: homing 101 ends 2.9 m out
                          # against 6.6, but point-to-point 101 is not home in time; office-
                          # loop 5 of 9 against 8: homings 101 and 102, near the time limit
                          # with it off, and replay 102 run out of it; atrium 6 of the 7 run
                          # against 7: replay 101 "arrived" 2.05 m out). Armed everywhere, not
                          # only after a jump: office-loop 6 of 9 (homing 100 led into a side
                          # room). Not adopted. 5 against the defaults, paired, fresh home
                          # 170-189: 36 of 60 against 37, won 1 (point-to-point 170), lost 2
                          # (replays 170, 173), 27 end points moved; made for home homing 143
                          # (the estimate jumped 3 hops, the carried rotation 58° off and the
                          # node's own right within 5° on 21-98 votes, rejected for 3 s, which
                          # walked the person into the kitchen's corner). Not adopted [0, 64]
  gamma_reanchor_share: 0.8  # [0.5, 1]
  gamma_fallback_mad_deg: 0  # after 30 frames on the tracked rotation alone the node's own
                          # measurement is taken; over 0, only once its disagreements with the
                          # tracked one over those frames agree (median absolute deviation at
                          # most this). Open loop over 39 traces the fallback made the rotation
                          # better 48 times, worse 49; under a 5° deviation, better 18, worse 9
                          # (held beside a door, the jambs' parallax pulls each measurement its
                          # own way: home homing 112, 38° off). 5, fresh seeds 200-203
                          # (office-loop, atrium, home): 29 of 36 against 30 (office-loop and
                          # atrium replays 201 won; home 5 against 8: homing 200, point-to-point
                          # 202 and 203 lost), node accuracy mean 0.896 against 0.916. Not
                          # adopted; 0: as before [0, 180]
                          # 5 against the defaults, paired, home 110-129: stopped after 31 runs,
                          # won 1, lost 5 (homings 116, 125, 126, replays 111, 116). Not adopted
  homing_weight: 0        # reactive heading (Şahin) toward the next via point's view, blended
                          # with departure − γ at this weight; 0: off (not yet an improvement
                          # in the worlds) [0, 100]
  homing_min_consistency: 0.1  # |Σ u_ij| / pairs it needs [0, 1]
  homing_min_matches: 20  # matches to the next via point it needs [4, 2000]
  homing_method: correct  # the reactive heading every rule that leads by one takes: pairwise
                          # (Şahin's pairs); cone (each landmark's sector under the tracked
                          # rotation, where the agreed run is at most homing_max_arc_deg wide;
                          # fresh seeds 200-203, office-loop, atrium, home: 26 of 36 against 29,
                          # home 4 lost and 1 won; mezzanine homings 101 and 102 lost: not
                          # adopted); or correct (the pairwise heading, its direction the cone's
                          # where the cone holds and the median parallax is at least
                          # homing_cone_min_parallax_deg; 200-203 27 of 36, home 6 against 7
                          # with its rotation p95 21.8° against 16.6°, atrium 10 against 11;
                          # mezzanine homings 101 and 102 lost, 102 "arrived" 3.8 m out: not
                          # adopted). Open-loop (sim run --scenario heading) the cone is the
                          # better 1-3 m off a spot in sight of it; in the closed loop the
                          # person is often not in sight of the spot the heading leads to.
                          # correct with homing_joint_span_deg 10 is the default: see there
  homing_cone_min_parallax_deg: 0  # correct: the least median parallax it corrects at [0, 45];
                          # 4 (the pairwise heading near the goal): home 200-203 5 of 12
                          # against 7
  homing_joint_span_deg: 10 # cone, correct: over 0, the cone under the rotation its landmarks
                          # agree on best within this of the tracked one (not under the tracked
                          # one itself); open loop, seed 100, from the true rotation 3° off:
                          # mezzanine 8-11° median error against the cone's 13-30° and the
                          # pairwise rule's 24-28°; home near walls 12-21° against 12-34° and
                          # 18-40°. 10 with homing_method correct against pairwise (rule
                          # written first), fresh seeds: mezzanine 240-241 homings and replays
                          # 2 of 4 against 1 (replay 240 won; homings lost either way), home
                          # homings 210-229 5 of 20 against 3 (won 212, 217, 219, lost 226;
                          # rotation p95 median 16.5° against 24.8°), no "arrived" over 2 m
                          # out. Adopted; 0: the cone under the tracked rotation [0, 45]
  homing_cone_scale_deg: 2  # cone: a landmark's full vote from this parallax on [0.1, 45]
  homing_max_arc_deg: 40  # cone: the widest run of agreed headings it takes [1, 360]
  homing_agree_deg: 0     # cone: over 0, only where the pairwise heading agrees within this
                          # [0, 180]
  arrive_parallax_deg: 4  # at the goal node: head by the reactive heading toward its own view
                          # and say "arrived" only when the median parallax against it is at
                          # most this (atrium seeds 100-101: 6/6 against 2/6 without); 0: off
                          # [0, 90]
  arrive_frames: 5        # ... on this many frames in a row. 15, mezzanine tuning seeds: the
                          # two "arrived" 3.5 and 4.7 m out still were (3.5, 3.8 m): the
                          # goal's view stays within the gate for seconds of walking [1, 1000]
  arrive_share_of_neighbour: 0.8 # no frame counts toward "arrived" by the parallax rules
                          # (frames, dwell, pass, sparse) whose view matches under this share of
                          # the most that one of the goal's neighbours' views matched of the
                          # goal's features: a landmark on the line to the goal shows no parallax
                          # however far off it is (through a door, only those match). Spot probe,
                          # tuning seed 124: the gate's pass 3-12 m off in sight falls from
                          # 0.41 to 0.11 (office-loop), 0.48 to 0.32 (mezzanine), 0.22 to 0.12
                          # (atrium), behind walls 3-10x; 0-0.5 m off unchanged. Tuning seeds
                          # 300-309, home and office-loop (rule written first): 37 of 60 either
                          # way, no new "arrived" over 2 m out; two arrivals nearer (0.85 ->
                          # 0.47 m, 1.13 -> 0.27 m). An absolute share (0.15) lost home
                          # homings 307 and 308 (at the home's start 9-16 % of the goal's
                          # features match 0.3 m from it). 0: off [0, 10]
  arrive_around_off_s: 0.5 # the wait (arrive_edge_share) starts again on a frame two hops off
                          # the goal only after this long off in a row (a flicker holds it);
                          # 0: on the first such frame. Tuning seeds (rule written first),
                          # against 0: home and office-loop 300-309 38 of 60 against 37 (won
                          # home homing 303, the case it was built from: 0.3 m from the goal
                          # for 2 s, flickers of 0.1-0.3 s reset the wait), lost 0; fresh home
                          # 310-319 13 of 30 either way, every end point the same; no new
                          # "arrived" over 2 m out [0, 60]
  arrive_edge_share: 1    # no rule says "arrived" before the estimate or the belief has been
                          # on the goal for this share of the recording's time from the goal
                          # to its nearest neighbour: in a hall the goal's view is within every
                          # gate 3-5 m off (mezzanine tuning seeds: "arrived" 3.5 and 4.7 m
                          # out, median parallax 0.5-2.7°), in a small room a node is a second
                          # apart; 0: off. 1, tuning seeds 100-102: home, office-loop, atrium
                          # 20 of 27 either way; mezzanine homing 102 home 1.06 m out (off:
                          # "arrived" 4.7 m out); point-to-point 100 still "arrived" 3.5 m out,
                          # after 8 s held at a table there [0, 10]
  arrive_ring_share: 0    # ... nor before this share of the recording's time from the node the
                          # estimate left two hops off to the goal has passed since (in a
                          # corridor the goal's view is within the gate 2.4 m off, and the
                          # estimate jumped from two hops off onto the goal: office-loop
                          # point-to-point 102); 0: off. 1, tuning seeds 100-102: 20 -> 19
                          # of 27 (office-loop point-to-point 102 home 0.73 m out, it had
                          # said "arrived" 2.41 m out; home point-to-point 101 and office-loop
                          # replay 100 lost: in home the nodes are a second apart and the
                          # estimate is two hops off now and then). Not adopted [0, 10]
  arrive_ring_off_s: 0    # ... where "two hops off" is for this long in a row: a shorter stay
                          # neither starts the wait again nor stops its count; 0: one frame.
                          # 1 with arrive_ring_share 1, tuning seeds 100-102: 20 of 27 as
                          # off (office-loop 9 of 9, replay 100 home 0.8 m out; home 3 of 9:
                          # point-to-point 101 circled 0.5-1 m round the spot for 35 s, the
                          # walking-past rule fired 0.5 s before the wait was out). Share 0.5:
                          # home point-to-point 101 home again, office-loop point-to-point 102
                          # "arrived" 2.38 m out (the wait ran out a frame before). Not
                          # adopted [0, 60]
  arrive_needs_view: false # a frame whose view of the goal cannot be compared (under
                          # homing_min_matches matches) does not count toward arrive_frames
                          # (7.7 m from the goal the estimate sat on it on 8-16 matches of 600:
                          # office-loop homing 7 said "arrived"); false: it counts
  arrive_sparse_s: 0      # ... or on arrive_frames frames at the spot not in a row, all within
                          # this long, while the estimate stayed within two hops of the goal
                          # (0.5 m from the goal in a small room, the estimate on nodes one
                          # and two hops off through a wall on most frames for 30 s: home
                          # homing 102); 0: off. 10 with retreat_end_p80_deg 8 and
                          # retreat_hold_hops 1: home homing 102 home (0.55 m out, 52 s), home
                          # homings 100-107 3 of 8; tuning seeds 100-105 36 of 54 against 38
                          # (office-loop replay 102 "arrived" 3.10 m out). Not adopted
                          # [0, 600]
  arrive_dwell_s: 5       # ... or within arrive_dwell_factor of it once the goal has held the
                          # belief this long and its parallax has not improved for as long (in
                          # a small room the person circles the spot); 0: off [0, 600]
  arrive_dwell_factor: 3  # [1, 20]
  arrive_pass_factor: 1   # ... or walking past it: within one visit of the goal, the running
                          # median of the parallax (arrive_pass_frames) fell to within this
                          # factor of arrive_parallax_deg and rose again by arrive_pass_rise_deg;
                          # 0: off [0, 20]
  arrive_pass_rise_deg: 3 # [0.5, 90]
  arrive_pass_frames: 3   # frames in the running median (one frame's parallax is noisy) [1, 9]
  arrive_flip_s: 0        # ... or walking through it: on the goal or a neighbour, the spot's
                          # bearing fixed on the ground (reactive heading + tracked turn) seen
                          # on 3 frames in a row, then at least arrive_flip_deg off within
                          # this many seconds (the parallax hardly tells 1.5 m from the spot;
                          # the heading does) (0: off). 2.5 with global_check_frames 5,
                          # against that alone: home 110-129 25 of 60 against 22 (home
                          # point-to-point 122 passed its goal at 0.3 m, unheard), office-loop
                          # and atrium 100-105 32 of 36 against 33 (atrium point-to-point 102
                          # "arrived" 2.9 m out; home point-to-point 119 2.1 m out). Left off:
                          # mezzanine point-to-point 3 said "arrived" 9.3 m out with it (its
                          # nodes are metres apart, and a neighbour's heading at that range is
                          # noise); without it, 0.42 m out [0, 6]
  arrive_flip_deg: 100    # [90, 180]
  arrive_near_gap_s: 1.5  # the goal's close neighbours: made within this of it while
                          # recording; the goal holds the belief with them, and a frame on one
                          # does not break the run of frames at the spot. 60 (every neighbour),
                          # tuning seeds 100-102: 20 of 27 either way, two home arrivals sooner
                          # (9 s, 14 s against 20 s, 0.3-0.6 m out); not adopted until measured
                          # where arrival went wrong (mezzanine: "arrived" 2.3 m out) [0, 60]
  arrive_spot_p80_deg: 12 # ... or on arrive_frames frames in a row on the goal's spot by a
                          # stricter test, the estimate on the goal (the belief on the goal
                          # itself whatever it is, no edge wait): median
                          # parallax within arrive_parallax_deg, the 80th percentile within
                          # this, at least arrive_spot_share of the goal's features matched.
                          # At a doorway goal walked through three times while recording, the
                          # belief on the goal was 0.33-0.41 while the person stood on its spot
                          # (home point-to-point 202). Open-loop, seed 200 (sim run --scenario
                          # spot), views taken for the spot within 0.5 m / 1-2 m / 2-3 m off:
                          # the median alone home 62/30/24 %, office-loop 78/66/61 %; with 12°
                          # and 0.2, 44/0/0 % and 58/8/1 %. 12 with share 0.15, fresh seeds
                          # 200-203, the estimate on the goal or a neighbour (ddfb5ea): 30 of
                          # 36 against 29 (home point-to-point 202 home 0.08 m out,
                          # office-loop replay 201 won), but atrium point-to-point 202
                          # "arrived" by it 2.20 m out, the estimate on the neighbour: walking
                          # straight at the spot the landmarks ahead and behind keep their
                          # bearings, and 2.7-2.2 m off the 80th percentile was 6-10°. Not
                          # adopted. On the goal only (ffa1b5b), 12 with share 0.15: fresh
                          # seeds 200-203 30 of 36 against 29 (home point-to-point 202 home
                          # 0.08 m out, nothing else changed; 11 runs "arrived" by it, each
                          # where another rule would have, 0.08-1.94 m out); mezzanine homings
                          # 101-108 as before (101, 102, 106, 107 home). Adopted; 0: off
                          # [0, 180]
  arrive_spot_share: 0.15 # [0, 1]
  arrive_spot_max_gap_s: 2.5  # ... only where the goal's nearest neighbour was made within this
                          # of it (in mezzanine's halls the nodes are 4-6 s apart, and 10 % of
                          # the views 2-3 m off pass the test) [0, 600]
  arrive_near_s: 0        # ... or near the goal's spot for long: this many seconds of frames
                          # whose view of the goal (matched afresh) is within
                          # arrive_parallax_deg, the estimate within arrive_near_hops of the
                          # goal, in a stay that a frame over the gate (or the estimate farther
                          # off) ends; held still too: 0.6 m from a homing goal, pressed against
                          # the hall's end wall, the estimate sat on the goal's neighbours for
                          # a minute at 0.4-4.0° of the goal's median parallax (home homing
                          # 138). Where arrive_spot_max_gap_s allows only. 3 against the
                          # defaults, paired, fresh home 150-169: 25 of 60 either way, won 0,
                          # lost 0 (it said "arrived" in 2 runs, both home under the defaults
                          # too); office-loop and atrium 200-203 22 of 24 either way. Not
                          # adopted. 3 on fresh home 170-189: 37 of 60 either way, won 1
                          # (homing 183, 0.52 m out), lost 1 (point-to-point 186 "arrived"
                          # 2.25 m out, by this rule). Not adopted. 0: off [0, 600]
  arrive_near_hops: 2     # [1, 50]
  blocked_s: 2            # blocked: the view has not moved (against the view this long
                          # before: parallax at most blocked_parallax_deg, at least
                          # blocked_share of it matched again) while the belt said go: lead
                          # back to the current node's spot for up to retreat_s; 0: off. Home
                          # seeds 100-103: 4 -> 7 of 12; atrium, office-loop 100-101: the same
                          # 10 of 12 [0, 60]
  blocked_parallax_deg: 2 # [0, 45]
  blocked_share: 0.2      # [0, 1]
  blocked_share_held: false  # ... or whatever share matched again, when the near landmarks
                          # did not move either (80th percentile within blocked_parallax_deg):
                          # wedged between a counter's end and the wall, turning on the spot,
                          # a fifth of the view matched again (mezzanine homing 104; home
                          # homing 203, held 18 s at the kitchen's wall 0.95 m from the goal
                          # with 13-18 %). True, fresh seeds 200-203 (office-loop, atrium,
                          # home): 28 of 36 against 29 (office-loop 10 against 11: homing 203
                          # and replay 200 lost, replay 201 won; home 7 and atrium 11 either
                          # way). With retreat_hold_hops 2 as well: 28 of 36 (home 6 against
                          # 7), and mezzanine homings 103 and 104 home in 328 and 267 s (103
                          # had been held 330 s at the cafeteria's wall east of its door, and
                          # lost). Not adopted (the rule asked for 31 of 36). True alone,
                          # mezzanine homings 101-108: 5 of 8, 4 against 4 on the seven with
                          # known defaults (101, 102 and 105 held at the library's tables)
                          # True against the defaults, paired (sim compare), home 110-129:
                          # 38 of 60 against 40, won none, lost 2 (homing 126, replay 123);
                          # the end moved in 22 runs. Not adopted
  retreat_s: 6            # [0, 60]
  retreat_min_s: 0        # ... and not back on the spot sooner than this after the lead back
                          # began (in a small room the parallax to a node's view 1.3 m off
                          # was 0.7-1.8°: the lead back ended on its first frame, home homing
                          # 102 held 1 m east of the kitchen door); 0: no minimum. 1.5,
                          # tuning seeds 100-102: 20 of 27 as 0 (home replay 101 home 0.37 m
                          # out, it had been held 80 s at the kitchen door; office-loop replay
                          # 102 "arrived" 2.38 m out). Home homing 102 was led to the door,
                          # then the estimate (node 2 at node 1's spot) led back into the
                          # kitchen. Not adopted [0, 60]
  retreat_end_p80_deg: 0  # ... nor while the near landmarks disagree: the 80th percentile of
                          # the parallax to the spot over this (home replay 100, 1.3 m off
                          # node 6 against a wall: median 2.9-3.6°, under the gate, 80th
                          # percentile 24-33°); 0: the median alone. 8: home homings 100-107
                          # 0 -> 2 of 8 (103, 105: held 0.95 m from the goal across the hall's
                          # wall, the door 1.5 m west; median 0.2-2.5°, 80th percentile
                          # 8-33°); tuning seeds 100-105 (home, office-loop, atrium) 38 of 54
                          # either way: office-loop homing 102 lost (held 40 s against the
                          # inner wall with the defaults too, home at 250 s of 270), atrium
                          # homing 103 lost (2.40 m out). Not adopted yet [0, 180]
  retreat_hold_hops: 1    # ... and the lead back goes on to the node it began on while the
                          # estimate moves to a node within this many hops of it (held against
                          # a wall between two nodes, the estimate moved between them every
                          # second or two and each move ended the lead back); 0: it ends when
                          # the estimate leaves the node. 1: home homings 100-107 0 of 8
                          # alone; with retreat_end_p80_deg 8, 2 of 8 (105, 107), tuning
                          # seeds 100-105 36 of 54 against 38 (home point-to-point 103 led
                          # back to node 20 while the estimate moved to 19 and 21, and lost;
                          # office-loop homings 101, 102 out of time). 1 with
                          # retreat_pass_deg 90 and retreat_pass_held: see there [0, 4]
  retreat_pass_deg: 90    # ... and, over 0, it ends on the spot's bearing, not the parallax:
                          # once the ground-fixed bearing to the node's spot (reactive heading
                          # + tracked turn) lies more than this from where it lay on the lead
                          # back's first frame with a heading, two frames in a row (the spot
                          # passed). A metre or two off a node in a small room the parallax is
                          # under the gate (home homing 125: 0.6° at 1.75 m). 90, tuning
                          # seeds: home 110-129 28 of 60 against 22 (replays 10 against 7,
                          # point-to-point 13 against 10, homings 5 either way); office-loop
                          # 100-105 13 of 18 against 16, atrium 16 against 17 (atrium replay
                          # 102: the estimate flickered to the next node, which ended the lead
                          # back mid-turn, and the person turned back to the wall). With
                          # retreat_hold_hops 1: home 32 of 60 (homings 8, replays 12, point-
                          # to-point 12), office-loop 13, atrium 17; mezzanine homings 100-103
                          # 3 of 4 against 1 (101, 102, 103 home); office-loop lost 3 (in a
                          # corridor a walk looked still and the lead back turned the person
                          # round). With retreat_pass_held as well: home 29 of 60 (homings 5,
                          # replays 12, point-to-point 12), office-loop 17 of 18, atrium 17 of
                          # 18 (63 of 96 against 55), but mezzanine homings not measured, and
                          # seeds 1-3 21 of 36 against 26 (home 4 of 9, office-loop 6, atrium
                          # 9, mezzanine 2): not adopted then. Measured again with the measured
                          # turn and wall_clear_m 0.4, fresh seeds 200-203 (office-loop, atrium,
                          # home): 29 of 36 against 25 (home 7 against 4, office-loop 11
                          # against 10, atrium 11 either way; rotation p95 no higher in any):
                          # adopted (90 with retreat_hold_hops 1 and retreat_pass_held; mezzanine
                          # with all three not measured). Held-out seeds 4-10 (reported, not
                          # tuned on): home 9 of 21, office-loop 18 of 21, atrium 21 of 21,
                          # each either way [0, 180]
  retreat_pass_held: true  # ... and only for a lead back that began held (the near landmarks
                          # did not move either): in a corridor the far ones barely move and a
                          # walk looked still (office-loop homing 101 turned round at 1 m/s)
  retreat_pass_parallax_share: 0  # ... and, over 0, only once the view moved toward the
                          # node's: its median parallax against the node at most this share of
                          # the lead back's first (held at the cafeteria's door, mezzanine
                          # homing 103, the heading jumped 80-100° and ended the lead back after
                          # 3 s with the person not moved); 0: off. 0.6: mezzanine homing 103
                          # got home (not with it off), 101-104 home, 105 held at the library;
                          # fresh seeds 200-203 (office-loop, atrium, home) 26 of 36 against
                          # 29, home 4 against 7 (homing 200, replay and point-to-point 203
                          # lost): not adopted [0, 1]
  sidestep_deg: 0         # blocked on the node's spot itself (a door jamb beside the way):
                          # the cue turns this far to one side for sidestep_s, to the other
                          # side the next time; 0: off. 60, tuning seeds: gets home replay 101
                          # through the kitchen door, home 5 of 12 either way; but the held
                          # check also fires walking a corridor (the landmarks that moved are
                          # the ones no longer matched), office-loop homing 101 stepped into a
                          # side room: 9 -> 8 of 10 with atrium. Not adopted [0, 90]
  sidestep_s: 1.5         # [0, 10]
  sidestep_looks: 1       # ... once this many looks in a row (every blocked_s) found the view
                          # not moving. 3 with sidestep_deg 60, tuning seeds: office-loop
                          # homing 101 no longer steps into the side room (home 0.6 m out);
                          # home replay 101 gets through the door, but 4.0 m out at the end;
                          # home 1 of 6 runs either way (replay 100: 1.6 -> 7.4 m out). Not
                          # adopted [1, 100]
  approach_parallax_deg: 0  # approach: while the view's median parallax against the estimated
                          # node's own view is over this (the estimate moved on metres before
                          # the node's spot, in a hall: its way on points into a wall) and the
                          # way to the spot is within approach_max_turn_deg of the way on (not
                          # an estimate that lags behind the walk), the cue leads to the spot
                          # first; 0: off. 8, tuning seeds: home replay 102 failed (0.4 ->
                          # 2.4 m out) in the first 6 home runs; mezzanine replay 100 held in
                          # the entrance hall's corner with or without it (the node's view
                          # matched by 16-29 features: the way to the spot measured on 29 of
                          # ~4500 frames); home homings 100-107 1 of 8 against 0 (105 home,
                          # 103 held at a door jamb 6.4 m out). Not adopted [0, 90]
  approach_max_turn_deg: 100  # [10, 180]
  turn_spot_deg: 0        # turn spot: at a node where the way on turns at least this far from
                          # the way in, the cue leads by the reactive heading to the node's own
                          # spot until it is passed (the heading to it more than 90° off the way
                          # in) or turn_spot_max_s have gone; 0: off. 45, tuning seeds: home
                          # 110-129 23 of 60 against 21 (replays 12 of 20 against 7: the turn
                          # through the hall's south door, taken 0.5 m early, no longer held at
                          # its jamb; homings 0 against 2), home 100-105 7 of 18 against 6;
                          # office-loop 100-105 12 of 18 against 15, atrium 15 against 17 (of
                          # the hall runs that flipped, 1 won, 6 lost). Not adopted [0, 180]
  turn_spot_max_s: 4      # [0.5, 60]
  turn_spot_cone_deg: 90  # ... leading only while the heading to the spot is within this of the
                          # way in. 45 (turn_spot_deg 45): home 110-129 24 of 60 (replays 12,
                          # homings 1), office-loop 100-105 16 of 18, atrium 13 of 18 (four
                          # losses: in the open hall the spot is metres off when the estimate
                          # takes the node, where the heading is poor) [10, 90]
  turn_spot_way_in: false # ... and the lead goes along the way in (the edge back to the node the
                          # estimate came from, reversed, less the rotation), not by the
                          # reactive heading, for up to that edge's recorded time: in a hall
                          # the estimate takes a turn node 5-9 m before its spot, where its
                          # way on points into a wall or a table and the heading is poor
                          # (mezzanine: the gallery's north wall east of the corridor, the
                          # library's tables). True with turn_spot_deg 45, against the
                          # defaults on fresh seeds 210-211: mezzanine homings and replays 3
                          # of 4 either way, won 0, lost 0, but two runs twice as long (808 s
                          # against 376, 776 against 344; homing 210 held at the first room's
                          # wall beside the corridor's mouth; traced on tuning seed 102, the
                          # lead ended at the spot and the rotation was then 15-22° off),
                          # node accuracy median 0.969 -> 0.836; office-loop and atrium (210)
                          # 5 of 6 against 6 (office-loop point-to-point "arrived" 2.12 m
                          # out). Tuning seeds: mezzanine homing 101 round the library's
                          # tables by the taught way (455 s against 391), 102 969 s against
                          # 354. Not adopted
  regress_hold_s: 0       # the way on held: an estimate that falls back a hop from the node
                          # nearest the goal it was on lately, within this long (s) of its last
                          # frame there, keeps that node's way on (past a doorway the estimate
                          # moved to and fro between the door's node and the one before it,
                          # and each frame back led on toward the door, across the narrow hall
                          # into the study opposite: home homing 112); 0: off. 1, home
                          # 110-113 (with the retreat keys above): 6 of 12 against 8 (homing
                          # 112 still lost: the turn at the door came late, and the person
                          # walked on into the study). Not adopted. 1 against the defaults,
                          # paired, fresh home 150-169: 24 of 60 against 25, won 10, lost 11
                          # (every end moved); node accuracy median 0.774 against 0.818. Not
                          # adopted [0, 10]
  detour_after_s: 0       # detour: no step nearer the goal (the fewest hops from the estimate
                          # to it) for this long, the person is caught at an obstacle the way
                          # points through (a table in a hall, the wall beside a door): the cue
                          # turns detour_deg to one side for detour_s, then after detour_gap_s
                          # of the plain cue to the other side for twice as long, and so on
                          # (up to 8 x detour_s) until a step is made; 0: off. 20 s (120°,
                          # 4 s, 6 s), tuning seeds 100-102: home 4 of 9 either way,
                          # office-loop 8 of 9 either way (two homings twice as quick),
                          # atrium 8 -> 7 of 9 (replay 102 turned aside in the open hall);
                          # mezzanine homing 101 got out of a corner but roamed the library's
                          # tables. Not adopted. 45 s (90°: along the obstacle, 6 s, 6 s):
                          # office-loop, atrium, home 200-203 29 of 36 either way (one home run
                          # changed, lost either way); mezzanine homings 101-108 5 of 8, 5
                          # against 4 on the seven with known defaults (105 and 108 won, 106
                          # lost: long in the cafeteria, then into the quiet room; 103 got past
                          # the cafeteria and the library but ran out of time 62 m out). Not
                          # adopted (the rule asked for 6 of 7); none of its eight was held
                          # at the library's tables (defaults 1, blocked_share_held 3, the
                          # turn node after 6 s 2) [0, 600]
  detour_deg: 120         # [10, 135]
  detour_s: 4             # [0.5, 60]
  detour_gap_s: 6         # [0, 60]
  ahead_gain: 1           # path following: the cue turns by this share of (rotation on the
                          # landmarks ahead − tracked rotation), the parallax of drifting
                          # sideways, which steers back onto the taught path; 0: off [0, 5]
  ahead_cone_deg: 60      # "ahead": within this of the way to go [10, 180]
  backtrack_after_s: 0    # back out of what the map never saw: the estimated node sharing
                          # fewer than backtrack_matches matches with the view for this long
                          # while the belt says go (or a second of it when the filter is about
                          # to say "lost"), the cue leads back the way the body walked since
                          # (the reverse of its mean heading, fixed to the ground by the tracked
                          # turning) for up to backtrack_factor times as long, or until the map
                          # is in view again; only then "lost". Mezzanine homing 108 (tuning
                          # seed): led 4 m into a side room off the corridor on the tracked
                          # rotation alone, 2-6 matches with any node, then "lost" at its far
                          # wall for 11 minutes with the door 4 m behind. 3 s, one look at 108:
                          # led out of the room's door in 4.5 s, but the rotation carried on
                          # from the node held was 157° off when the map came back, and it was
                          # lost again 2 m on. Restarting the filter from every node at the lead
                          # back (tried on the same run, then taken out) was worse: the estimate
                          # jumped to look-alikes 90 nodes off once the corridor was in view.
                          # 3 s, screened: fresh seeds 200-203 (office-loop, atrium, home) 30 of
                          # 36, every run as with it off; mezzanine homings 101-108 4 of 8, only
                          # 108 changed (lost either way, 56.9 m out against 52.3). Its rule was
                          # met, but it changed no outcome; left off until the recovery after the
                          # lead back is right and seeds 1-3 are run with it. 0: off [0, 600]
  backtrack_matches: 10   # [0, 2000]
  backtrack_factor: 1.5   # [0.1, 10]
  wall_clear_m: 0.4       # off the walls: a wall nearer than this beside the walk (the step's
                          # parallax, core::sideFlow, at walk_speed_mps) turns the cue away
                          # from it, by up to wall_turn_deg at the wall itself; walls near on
                          # both sides (a doorway) turn it by the difference; 0: off. Tuning
                          # seeds, 0.4 against off: home and office-loop 110-117, 31 of 48
                          # against 27 (office-loop 23 against 19, home 8 either way); fresh
                          # seeds 200-203, office-loop / atrium / home, 9 / 11 / 5 of 12 against
                          # 9 / 11 / 4 (office-loop rotation p95 22.3° against 16.6°);
                          # mezzanine 100-103, homings 1 of 4 either way, replays and point-to-
                          # points 3 of 8 either way (rotation p95 median 9.0° against 13.0°);
                          # with the measured turn in rig training, 200-203: 10 / 11 / 4 against
                          # 8 / 11 / 3. 0.6: 23 of 36 on 200-203; 0.6 with wall_turn_deg 15: 24
                          # [0, 3]
  wall_turn_deg: 30       # [0, 90]
  walk_speed_mps: 1.1     # the pace the walls' distances assume [0.2, 3]
  track_jump_hops: 3      # an estimate that jumps up to this many hops carries the tracked
                          # rotation along the path; a longer jump re-measures it [1, 50]
  measure_cone_deg: 90    # a node's own rotation votes with the matches within this of
                          # straight ahead or behind (features.track_cone_deg); 90: all. 35
                          # was tried (home seeds 100-103: start 57 -> 13 deg off, success
                          # 2 -> 3 of 12): not yet adopted [5, 90]
  measure_translation: false  # the node's own rotation corrected by the step's sign test: the
                          # rotation nearest the vote's under which every landmark's bearing
                          # change is what a straight step gives (its parallax of one sign on
                          # each side of the step's axis, none along it), not the commonest
                          # change, which a near wall beside the step pulls (office-loop replay
                          # 100: 20° off half a metre from a node's spot, and the tracked
                          # rotation then rejected the right value for 3 s); false: off. The mean
                          # of the best rotations, not the nearest, tuning seeds: office-loop
                          # 100-105 13 of 18 against 16 (against the true rotation, per frame
                          # on its node: office-loop replay 103 p95 22.4° against the vote's
                          # 12.9°, home replay 113 31.1° against 11.9°). The nearest (as
                          # here): office-loop 100-105 6 of the first 11 against 10, home
                          # 110-129 25 of 60 against 22; fresh seeds 200-203 (office-loop,
                          # atrium, home) 24 of 36 either way, but the batch's rotation p95
                          # rose in each (18.4° against 16.6°, 10.6 against 7.2, 28.3
                          # against 22.9). Not adopted
closure:                  # loop closure and relocalization (incremental bag of words)
  enabled: true
  max_words: 1000000      # vocabulary capacity (~3 descriptors per word seen in the worlds);
                          # when full, descriptors go to the nearest word [1000, 20000000]
  word_radius_orb: 40     # a word covers descriptors within this Hamming distance [1, 128]
  word_radius_sift: 200   # ... or this L2 distance for SIFT [1, 1000]
  candidates: 10          # vocabulary hits kept per new node [1, 200]
  min_similarity: 0.08    # TF-IDF cosine that counts as a look-alike [0, 1]
  window_nodes: 12        # newest nodes aligned against the map (Smith–Waterman) [2, 200]
  min_length: 4           # aligned nodes needed to close a loop [2, 100]
  min_score: 3.0          # alignment score needed [0.5, 100]
  exclude_s: 30           # nodes younger than this are not revisits [0, 3600]
  verify_min_matches: 40  # feature matches a merged pair needs [4, 2000]
  follow_resume_matches: 60  # ... and a pair merged while following a closed loop once a node
                          # has not merged: the walk may have turned off the revisit at a
                          # junction, and a view a few metres along the old walk passes with
                          # 40-49 (campus tuning seeds 100-103: all 3 false follow merges came
                          # after a miss, and ~13 of ~32 true ones had fewer). Right after a
                          # merge, a view with fewer waits for the next node (confirm_nodes)
                          # [4, 2000]
  confirm_nodes: 2        # an opening alignment merges only once one of the next this many
                          # nodes follows it (a map node within 3 hops of its last pair, at the
                          # rotation the walk predicts, with follow_resume_matches): a parallel
                          # corridor with the same posters on one wall aligns (campus seed 4: two
                          # openings, 8 pairs 16-25 m apart, 41-88 matches), but the walk does not
                          # go on along it. While following, a weak view (under
                          # follow_resume_matches) or a strong one seen from one side waits
                          # for the next node to follow it: where the walk turns off the revisit
                          # at a corner, the turning node still shares 46-77 matches with the map
                          # node 3-5 m along the old walk (campus tuning seeds 101, 104-105).
                          # A held node that matches the next node's map node better than its
                          # own is dropped. 0: all merged at once, one-sided views refused
                          # [0, 20]
  verify_min_confidence: 0.3  # share of matches agreeing on the pair's rotation [0, 1]
  max_sector_share: 0.7   # a loop opens only when in at least half its pairs no 60° sector of
                          # bearings holds more of the matches than this (one repeated notice
                          # board matches from one direction; the same place all round), and a
                          # follow merge only when it is strong and the next node follows it;
                          # 1: off [0.1, 1]
  max_half_share: 0.9     # ... nor one half of the view more than this (a mural on one wall
                          # matches on that side only; the same place on both walls) [0.5, 1]
  max_rotation_error_deg: 30  # a merged pair's rotation must agree with the walk's within this:
                          # against the path through the last merge while following, pair
                          # against pair in an opening alignment; 180: off [1, 180]
  retrace_min_s: 3        # a walk back the way it came to where it was between this and
                          # exclude_s ago (a detour into a room and out by the same door) closes
                          # on one strong pair turned round; 0: off [0, 3600]
  retrace_follow: false   # ... and the walk on from it is followed node by node as from a
                          # closed loop (candidates at least retrace_min_s old): walking back
                          # along a hall, with the one pair merged the two passes stayed apart
                          # and the plan led out to the turn and back (home homing 112: 40 s to
                          # and fro between two nodes 0.5 m apart); false: the one pair only.
                          # True, home tuning seeds 200-203 and 110-113 (office-loop, atrium and
                          # mezzanine tuning maps have no merge, so no run of theirs changes):
                          # 16 of 24 either way (homing 201 won, point-to-point 203 lost: held
                          # west of the bathroom's door, then the rotation 25-127° off), node
                          # accuracy median 0.937 against 0.920, no false merge. Not adopted
                          # True against the defaults, paired, home 110-129: stopped after 33
                          # runs, won 2 (homing 122, replay 114), lost 5 (homings 115, 116,
                          # 126, 128, 129). Not adopted
  retrace_max_parallax_deg: 0  # ... and only where the two views are of (about) the same spot:
                          # their landmarks' median parallax at most this (a pair a metre apart
                          # merged, the room's door and a step inside it, and the walk out's
                          # next edge then led from the door along its chord into the wall
                          # beside it: home replays 114, 119); 0: any. Pairs 0.1-0.2 m apart
                          # measured 0.7-1.4°, 1.0-1.2 m apart 2.3-2.8° (four home tuning
                          # maps). 2 against the defaults, paired, home 110-129: 39 of 60
                          # against 40, won 3 (replays 114, 119, 127), lost 4 (homing 110 walked
                          # the bedroom's detour and ran out of time). Not adopted [0, 90]
  retrace_link_far: false # ... and a pair over it is linked instead of merged (an edge each
                          # way along the reactive heading between the two views): the plan
                          # still skips the detour, from the node the walk left by. With
                          # retrace_max_parallax_deg 2, home 110-129 paired: 39 of 60 against
                          # 40, won 3 (replays 114, 119, 127), lost 4 (homing 127, point-to-
                          # point 110, 119, 127); node accuracy median 0.907 against 0.888.
                          # On fresh seeds: home 130-149 won 5, lost 1; home 150-169 (the
                          # set the rule was written for) 28 of 60 against 25, won 4 (homing
                          # 150, point-to-point 152, replays 150, 152), lost 1 (point-to-point
                          # 150), sign test p = 0.19. Not adopted (both sets: 9 won, 2 lost).
                          # To settle it, fresh home 170-189 under the same rule: 38 of 60
                          # against 37, won 2 (homing 184, point-to-point 170), lost 1 (replay
                          # 184), p = 0.5; node accuracy median 0.894 against 0.910, rotation
                          # p95 median 16.7° against 18.4°. Not adopted (over the three fresh
                          # sets, 180 runs: 11 won, 3 lost; a small gain, if any). A fourth
                          # fresh set, home 190-209, with the rule written first (it won at
                          # least as often as it lost there, and over the four sets the
                          # one-sided sign test p <= 0.01): 29 of 60 against 28, won 3 (point-
                          # to-point 192, 197, 205), lost 2 (point-to-point 190, replay 197);
                          # over the four sets 14 won, 5 lost, p = 0.032. Not adopted
  cross_link_parallax_deg: 0  # a walk that crosses where it was between retrace_min_s and
                          # exclude_s ago, at any angle: a new node whose view is of (about)
                          # the same spot as an older one three hops off or more is linked to it
                          # (an edge each way along the reactive heading), where the pair passes
                          # the feature check with a rotation confidence of at least
                          # cross_link_min_confidence, matches more than the new node does with
                          # the one before it, the walk between turned by cross_link_min_turn_deg
                          # or more and agrees with the pair's rotation within
                          # cross_link_rotation_deg, and its landmarks' median parallax is at
                          # most this and their 80th percentile at most cross_link_p80_deg (in
                          # halls, views metres apart match with little parallax). Home: the
                          # walk back from the bedroom made its own nodes 0.4-1 m beside the
                          # hall's, and the plan home led out to the bedroom's door and back.
                          # 0: off. 3, under a rule written first: on the recordings alone
                          # (no guided walk) of atrium, seeds 1-3 and 230-232, and mezzanine
                          # 1-3 and 230, it made one link, in atrium 231, between views 13.6 m
                          # apart (median parallax 0.2°, the pair's rotation 45° off and the
                          # walk's as far off); the rule refused any link over 2.5 m apart. Home
                          # homings 100-109 (tuning seeds): 107 won (home in 45 s against 88:
                          # the hall's link), 102 ended 1.0 m out against 6.3, none lost, five
                          # unchanged (no link). Not adopted [0, 90]
  cross_link_p80_deg: 10  # [0, 90]
  cross_link_rotation_deg: 15  # [0, 180]
  cross_link_min_turn_deg: 60  # [0, 180]
  cross_link_min_confidence: 0.5  # [0, 1]
  relocalize_candidates: 12   # vocabulary hits a lost filter compares [1, 500]
