#pragma once
/// Matches ─► transformation spaces ─► mean-shift ─► verified symmetries (paper §3, §4.3;
/// Mitra et al. 2006 for clustering and patch growing).
#include <string>
#include <utility>
#include <vector>

#include "vecsym/deadline.h"
#include "vecsym/geometry.h"
#include "vecsym/matching.h"
#include "vecsym/sampling.h"
#include "vecsym/scene.h"

namespace vecsym {

/// A (node, subpaths) pair: which parts of the document a finding rests on.
struct SourceRef {
  std::size_t node_ = 0;           ///< index into Scene::nodes_
  std::vector<int> subpaths_;      ///< sorted, unique
};

/// What a reported symmetry maps onto itself (README "Report"; docs/design):
/// - kIntrinsic: one element, or one shape that is no element (a leaf's mirror axis);
/// - kGroup: a set of elements, or at least two distinct pairs of elements consistently (a
///   wreath's rotation, a row's translation, a figure's axis carrying one wing onto the other);
/// - kGlobal: most of the analysed art (SymmetryOptions::global_coverage_);
/// - kPair: one element onto one other only; dropped unless SymmetryOptions::pair_symmetries_.
enum class SymmetryKind : std::uint8_t { kIntrinsic, kGroup, kGlobal, kPair };
const char* to_string(SymmetryKind kind);

struct Symmetry {
  SymmetryType type_ = SymmetryType::kReflection;
  SymmetryKind kind_ = SymmetryKind::kGroup;
  // reflection
  Point axis_point_, axis_direction_;   ///< unit direction
  // rotation and scaling
  Point center_;
  double angle_deg_ = 0.0;              ///< rotation angle, or the rotation part of a scaling
  int order_ = 0;                       ///< n when angle = 360/n; 0 when not cyclic
  /// n when the rotation (of order n) carries n mirror axes through its centre: it stands for
  /// them, and they are not listed separately (the dihedral group D_n); 0 otherwise.
  int dihedral_ = 0;
  double factor_ = 1.0;                 ///< scaling factor
  // translation
  Point vector_;
  Affine transform_;                    ///< the symmetry as a map of the plane
  std::vector<SourceRef> support_;      ///< nodes/subpaths the verified patches cover
  std::vector<std::size_t> elements_;   ///< the elements the support covers (indices, ascending)
  /// An intrinsic symmetry shared by the instances of a class is reported once, for the class:
  /// its index (elements_ lists the instances); −1 otherwise.
  long class_ = -1;
  double coverage_ = 0.0;               ///< share of the analysed art's length in the support
  std::vector<std::uint32_t> patch_a_, patch_b_;  ///< verified corresponding samples
  double score_ = 0.0;                  ///< in [0,1]: supported fraction of the patches
};

struct SymmetryOptions {
  /// Modes not yet verified once this has passed are dropped (default: no limit); the pipeline
  /// sets it from DetectOptions::time_limit_ (never hang).
  Deadline deadline_;
  /// d_ε of the verification (patch growing): a mapped sample must land this close to a sample
  /// of the art, as a fraction of scene size (paper §4.3: 1/100).
  double distance_tolerance_ = 0.01;
  /// Final verification tolerance, a fraction of scene size (default 0.0002): after the
  /// transform is refitted to its patches, mapped samples must land this close to the curves of
  /// the art. Exact repeats do (the Hermite interpolant between samples is far more accurate);
  /// look-alikes within d_ε (a nearly symmetric leaf, off by a few tenths of a percent) do not.
  double verify_tolerance_ = 0.0002;
  /// Mean-shift bandwidths. Positions as fractions of scene size, angles in degrees.
  double bandwidth_position_ = 0.02;
  double bandwidth_angle_ = 3.0;
  double bandwidth_log_scale_ = 0.05;
  /// Clusters with matches from fewer distinct source samples are dropped (default 3; a short
  /// scaled stroke yields only a few, and verification guards the rest).
  int min_cluster_size_ = 3;
  /// Verified patches must cover at least this much arc length, as a fraction of scene size
  /// (default 0.05).
  double min_support_length_ = 0.05;
  /// Score below which a candidate is rejected (default 0.9): the mean covered fraction of the
  /// arc length of the source nodes on both sides of the patches.
  double min_score_ = 0.9;
  /// A shape enters the score only when the patches cover at least this share of its arc length
  /// (default 0.1): the few samples where an image crosses another shape are not support.
  double min_shape_share_ = 0.1;
  /// Candidates that move their patch by less than this on average (fraction of scene size,
  /// default 0.01) are the identity within tolerance and are dropped.
  double min_displacement_ = 0.01;
  /// Rotation order search: largest n tried (default 360) and angle tolerance in degrees (at
  /// most a tenth of the step 360/n for large n).
  int max_order_ = 360;
  double order_tolerance_deg_ = 2.0;
  /// Also report maps verified between one pair of elements only (kind "pair"; default off:
  /// both elements are in one class, and their frames give the map).
  bool pair_symmetries_ = false;
  /// A symmetry whose support holds at least this share of the analysed art's length is global
  /// (default 0.5).
  double global_coverage_ = 0.5;
  /// A pair of units (elements, or curves in no element) counts in a symmetry's structure when
  /// its patch covers at least this share of the shorter unit's length (default 0.5).
  double min_pair_share_ = 0.5;
};

/// Cluster the matches in four transformation spaces, verify each mode by growing patches,
/// merge rotation multiples into cyclic orders and translation multiples into the base period.
/// `threads`: the four spaces are clustered and verified on that many threads; same result.
/// `outlines`: pairs of scene curves that are one outline drawn in pieces (the curves joined
/// across short gaps, gaps.h bridged_curves(); paper §5, §6): a patch grown onto one piece
/// tries the others, as it tries the other subpaths of a motif.
std::vector<Symmetry> detect_symmetries(const Scene& scene, const Samples& samples,
                                        const std::vector<Match>& matches,
                                        const SymmetryOptions& options = {}, int threads = 1,
                                        const std::vector<std::pair<std::size_t, std::size_t>>& outlines = {});

struct Elements;

/// The symmetries a designer would name (past §4.3, which reports every verified map): each
/// symmetry's elements, coverage and kind from the correspondences of its patches; maps between
/// one pair of elements dropped (unless options.pair_symmetries_); intrinsic symmetries of the
/// instances of one class reported once for the class; a rotation of order n with mirror axes
/// through its centre reported as D_n; sorted by coverage, largest first.
std::vector<Symmetry> name_symmetries(std::vector<Symmetry> symmetries, const Scene& scene, const Samples& samples,
                                      const Elements& elements, const SymmetryOptions& options = {});

}  // namespace vecsym
