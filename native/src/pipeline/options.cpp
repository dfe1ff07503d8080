// The single table of `vecsym detect` options (options.h). Names are the command-line names;
// defaults are whatever the options structs are initialised with (the paper's values).
#include "vecsym/options.h"

namespace vecsym {
namespace {

template <class Options, class Visit>
void visit_all(Options& o, Visit&& v) {
  // What to detect.
  v(OptionInfo{"symmetries", "find and report symmetries (paper §4.3); off skips the stage", &o.symmetries_});
  v(OptionInfo{"patterns", "name friezes and wallpaper patterns made of repeating translations",
               &o.patterns_});
  v(OptionInfo{"arrangements", "find elements and arrangements (paper §4.4-4.7)", &o.arrangements_});
  v(OptionInfo{"unwarp", "detect again around each arrangement path, straightened (paper §4.8)",
               &o.unwarping_});
  v(OptionInfo{"unwarp-band", "half width of the straightened band, in element sizes",
               &o.unwarp_.band_});
  v(OptionInfo{"unwarp-redetect",
               "un-warping samples and matches the straightened band again instead of carrying the elements found (slow)",
               &o.unwarp_.redetect_});
  v(OptionInfo{"time-limit", "seconds one detection may take before it stops early (0: no limit)",
               &o.time_limit_});
  v(OptionInfo{"max-memory-mb",
               "memory budget of one detection in MiB; heavy stages degrade to stay within it, the report says how (0: none)",
               &o.max_memory_mb_});
  v(OptionInfo{"reflection", "look for mirror symmetries", &o.match_.reflection_});
  v(OptionInfo{"rotation", "look for rotational symmetries", &o.match_.rotation_});
  v(OptionInfo{"translation", "look for translational symmetries", &o.match_.translation_});
  v(OptionInfo{"scaling", "look for scaling symmetries", &o.match_.scaling_});
  v(OptionInfo{"corners", "use corners as features (straight-line art)", &o.match_.corners_});
  v(OptionInfo{"threads", "worker threads; 0: the hardware concurrency, at most 2 (results do not depend on it)",
               &o.threads_, false});
  // Reading the document.
  v(OptionInfo{"max-use-depth", "longest chain of nested <use> followed", &o.scan_.max_use_depth_});
  v(OptionInfo{"max-use-elements", "most elements instantiated through <use> in one document",
               &o.scan_.max_use_elements_});
  v(OptionInfo{"max-curves", "most curves read from one document; the rest is ignored", &o.scan_.max_curves_});
  v(OptionInfo{"max-depth", "deepest element nesting read; deeper subtrees are skipped", &o.scan_.max_depth_});
  v(OptionInfo{"max-samples", "most samples taken; the spacing grows to stay below", &o.sample_.max_samples_});
  // Sampling (§4.1-4.2).
  v(OptionInfo{"sample-spacing", "sample spacing d_s, fraction of scene size (paper: 1/100)",
               &o.sample_.spacing_});
  v(OptionInfo{"line-curvature", "|curvature| x scene size below which a sample is straight",
               &o.sample_.line_curvature_});
  v(OptionInfo{"corner-angle", "turn in degrees at a segment join that makes a corner",
               &o.sample_.corner_angle_});
  // Matching (§4.3).
  v(OptionInfo{"signature-tolerance", "signature tolerance eps_s, dimensionless (paper: 0.1)",
               &o.match_.signature_tolerance_});
  v(OptionInfo{"neighbourhood", "neighbourhood size N_nb of the Eq. 2 test (paper: 10)",
               &o.match_.neighbourhood_});
  v(OptionInfo{"distance-tolerance", "distance tolerance d_eps, fraction of scene size (paper: 1/100)",
               &o.match_.distance_tolerance_});
  v(OptionInfo{"max-skip", "most samples skipped in a row (paper: 10)", &o.match_.max_skip_});
  v(OptionInfo{"seed", "seed of the sample-skipping random generator", &o.match_.seed_});
  v(OptionInfo{"rigid-scale-tolerance", "|s-1| below which a match is rigid",
               &o.match_.rigid_scale_tolerance_});
  v(OptionInfo{"max-scale", "largest scale factor considered", &o.match_.max_scale_});
  v(OptionInfo{"translation-angle", "largest normal rotation in degrees still read as a translation",
               &o.match_.translation_angle_deg_});
  v(OptionInfo{"max-candidates", "signature candidates examined per sample", &o.match_.max_candidates_});
  v(OptionInfo{"candidate-pool", "nearest curvatures ranked by curvature and slope, in max-candidates",
               &o.match_.candidate_pool_});
  // Symmetry clustering and verification.
  v(OptionInfo{"bandwidth-position", "mean-shift bandwidth for positions, fraction of scene size",
               &o.symmetry_.bandwidth_position_});
  v(OptionInfo{"bandwidth-angle", "mean-shift bandwidth for angles, degrees", &o.symmetry_.bandwidth_angle_});
  v(OptionInfo{"bandwidth-log-scale", "mean-shift bandwidth for log scale factors",
               &o.symmetry_.bandwidth_log_scale_});
  v(OptionInfo{"symmetry-tolerance", "distance tolerance of patch growing, fraction of scene size",
               &o.symmetry_.distance_tolerance_});
  v(OptionInfo{"verify-tolerance", "distance of a mapped sample to the curve, fraction of scene size",
               &o.symmetry_.verify_tolerance_});
  v(OptionInfo{"min-displacement", "smallest displacement of a symmetry, fraction of scene size",
               &o.symmetry_.min_displacement_});
  v(OptionInfo{"min-cluster-size", "fewest matches in a cluster", &o.symmetry_.min_cluster_size_});
  v(OptionInfo{"min-support-length", "least verified arc length, fraction of scene size",
               &o.symmetry_.min_support_length_});
  v(OptionInfo{"min-score", "least verification score of a symmetry", &o.symmetry_.min_score_});
  v(OptionInfo{"min-shape-share", "least covered share of a shape's arc length for it to count in a score",
               &o.symmetry_.min_shape_share_});
  v(OptionInfo{"max-order", "largest rotation order tried", &o.symmetry_.max_order_});
  v(OptionInfo{"order-tolerance", "angle tolerance in degrees for rotation orders",
               &o.symmetry_.order_tolerance_deg_});
  // Which symmetries are reported (intrinsic, group, global; docs/design).
  v(OptionInfo{"pair-symmetries", "also report maps verified between one pair of elements only",
               &o.symmetry_.pair_symmetries_});
  v(OptionInfo{"global-coverage", "least share of the art's length in the support of a global symmetry",
               &o.symmetry_.global_coverage_});
  v(OptionInfo{"min-pair-share", "least covered share of an element for it to count in a symmetry's structure",
               &o.symmetry_.min_pair_share_});
  // Elements (§4.4).
  v(OptionInfo{"element-tolerance", "d_eps of Eq. 3, fraction of scene size (paper: 1/100)",
               &o.element_.distance_tolerance_});
  v(OptionInfo{"element-min-fraction", "an element holds more than this fraction of its sequence (paper: 1/3)",
               &o.element_.min_fraction_});
  v(OptionInfo{"element-min-length", "shortest element, fraction of scene size", &o.element_.min_length_});
  v(OptionInfo{"analytic-shapes", "recognise circles and straight strokes (dots, rings, hatching) as elements, beside curvature matching",
               &o.analytic_.enabled_});
  v(OptionInfo{"outline-pieces", "let congruent pieces of one closed outline be elements (a star's spikes)",
               &o.element_.outline_pieces_});
  v(OptionInfo{"bridge-gaps", "treat open ends across short gaps as continuous for elements and symmetry patches (paper §5-6)",
               &o.element_.bridge_gaps_});
  v(OptionInfo{"gap-distance", "longest gap bridged, fraction of scene size",
               &o.element_.gap_distance_});
  v(OptionInfo{"gap-angle", "largest angle in degrees between an end tangent and a bridged gap",
               &o.element_.gap_angle_});
  // Arrangements (§4.4-4.7).
  v(OptionInfo{"cluster-window", "distance-space mean-shift window, fraction of the distance (paper: 1/10)",
               &o.arrangement_.cluster_window_});
  v(OptionInfo{"spacing-tolerance", "relative tolerance on spacing", &o.arrangement_.distance_tolerance_});
  v(OptionInfo{"min-elements", "fewest elements in an arrangement", &o.arrangement_.min_elements_});
  v(OptionInfo{"min-confidence", "least evidence (0..1) for an arrangement to be reported: steady spacing and scale step, smooth turning, no stacked copies, no unrelated art crossed",
               &o.arrangement_.min_confidence_});
  v(OptionInfo{"scale-tolerance", "relative tolerance on scale steps", &o.arrangement_.scale_tolerance_});
  v(OptionInfo{"max-turn", "largest turn in degrees between steps of a path", &o.arrangement_.max_turn_deg_});
  v(OptionInfo{"max-turn-change", "largest change of turn in degrees between consecutive steps",
               &o.arrangement_.max_turn_change_deg_});
  v(OptionInfo{"path-neighbours", "nearest centroids considered when connecting a path",
               &o.arrangement_.neighbours_});
  v(OptionInfo{"linear-tolerance", "deviation / length under which a row is linear",
               &o.arrangement_.linear_tolerance_});
  v(OptionInfo{"circular-tolerance", "circle-fit residual / radius under which a ring is circular",
               &o.arrangement_.circular_tolerance_});
  v(OptionInfo{"merge-paths", "merge arrangements along the same path (paper §4.7)",
               &o.arrangement_.merge_paths_});
  v(OptionInfo{"merge-tolerance", "Eq. 5 threshold, fraction of the spacing", &o.arrangement_.merge_tolerance_});
  v(OptionInfo{"mirrored", "find mirrored pairs along paths (paper §4.5)", &o.arrangement_.mirrored_});
  v(OptionInfo{"scaled", "find elements scaled along paths (paper §4.6)", &o.arrangement_.scaling_});
  // Past the paper's limits (§4.5 future work, §6).
  v(OptionInfo{"offset-paths", "find arrangements whose centroids lie off their path, e.g. T shapes (paper §6)",
               &o.arrangement_.offset_paths_});
  v(OptionInfo{"min-path-offset", "smallest path offset used, fraction of the element's bounding-box diagonal",
               &o.arrangement_.min_path_offset_});
  v(OptionInfo{"glide", "find mirrored elements alternating sides along paths (glide reflection)",
               &o.arrangement_.glide_});
  v(OptionInfo{"hierarchy", "find groups of elements of different classes repeated along paths (Fig. 13)",
               &o.arrangement_.hierarchy_});
  v(OptionInfo{"lattice-rows", "arrange the elements of a wallpaper pattern in its rows",
               &o.arrangement_.lattice_rows_});
  v(OptionInfo{"rings", "arrange a class placed by eye all round one circle as one ring",
               &o.arrangement_.rings_});
  v(OptionInfo{"hand-rows", "arrange three or more members of a class placed by eye on one straight line as one row",
               &o.arrangement_.hand_rows_});
  v(OptionInfo{"group-margin", "a group's partner is nearer than this fraction of the next candidate",
               &o.arrangement_.group_margin_});
}

}  // namespace

void for_each_option(DetectOptions& options, const std::function<void(const OptionInfo&)>& visit) {
  visit_all(options, visit);
}

void for_each_option(const DetectOptions& options,
                     const std::function<void(const OptionInfo&)>& visit) {
  // The table takes addresses; visitors of a const DetectOptions only read through them.
  visit_all(const_cast<DetectOptions&>(options), visit);
}

}  // namespace vecsym
