#pragma once
/// Document ─► Scene: every drawn curve in root user space, with its source (docs/design "Pipeline").
/// Handles path (full grammar via lib2geom), rect (rx/ry), circle, ellipse, line, polyline,
/// polygon, use/symbol and nested transforms; skips what is not drawn.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <2geom/path.h>
#include <2geom/pathvector.h>
#include <pugixml.hpp>

#include "vecsym/deadline.h"
#include "vecsym/document.h"
#include "vecsym/geometry.h"

namespace vecsym {

/// One continuous subpath of one drawn SVG element, in root user space.
struct SceneCurve {
  Geom::Path path_;            ///< root user space; closed_ tells whether it closes
  std::size_t node_ = 0;       ///< index into Scene::nodes_
  int subpath_ = 0;            ///< index of the subpath in the source element's geometry
  bool closed_ = false;
};

/// A drawn SVG element that contributed curves.
struct SceneNode {
  pugi::xml_node xml_;         ///< the geometry element itself (inside a symbol for `use`)
  pugi::xml_node instance_;    ///< outermost `<use>` it is drawn through, or == xml_
  std::string id_;             ///< id of instance_ (the thing a user can select); may be empty
  Affine to_root_;             ///< maps the element's own user space to root user space
  bool through_use_ = false;
};

/// What was seen but not analysed (the report counts it).
struct SkipCounts {
  int text_ = 0;          ///< text, tspan, textPath, flowRoot
  int hidden_ = 0;        ///< display:none / visibility:hidden subtrees
  int not_rendered_ = 0;  ///< defs (outside use), clipPath, mask, marker, pattern, metadata,
                          ///< foreign elements, vecsym's own overlay layer, subtrees past max_depth_
  int non_finite_ = 0;    ///< geometry with NaN/Inf coordinates or a singular transform
  int bad_path_data_ = 0; ///< path data with an error (the part before it is used)
  int use_limit_ = 0;     ///< `use` references cut by a cycle or the instance limit
  int images_ = 0;        ///< raster images
};

struct ScanOptions {
  /// `--id` selection: analyse only these objects and their descendants (empty: whole document).
  std::vector<std::string> ids_;
  /// Longest chain of nested `<use>` followed (default 32); deeper references are counted in use_limit_.
  int max_use_depth_ = 32;
  /// Most curves taken from one document (default 2,000,000); the rest is counted in use_limit_.
  std::size_t max_curves_ = 2'000'000;
  /// Deepest element nesting walked (default 100,000); walking is iterative, never recursive.
  /// Deeper subtrees are counted in not_rendered_.
  std::size_t max_depth_ = 100'000;
  /// Most elements instantiated through `<use>` in total (default 1,000,000). Bounds the work of
  /// `<use>` chains that multiply (10 uses of 10 uses of …) even when they draw nothing; once
  /// reached, further `<use>` references are cut and counted in use_limit_.
  std::size_t max_use_elements_ = 1'000'000;
  /// Scanning stops at the next element once this has passed (default: no limit); the pipeline
  /// sets it from DetectOptions::time_limit_.
  Deadline deadline_;
  /// Most memory the scene's curves and nodes may take, estimated from their segments, in bytes
  /// (default 0: no limit); the pipeline sets it from DetectOptions::max_memory_mb_. Curves past
  /// it are ignored and counted in use_limit_ and Scene::memory_cut_.
  std::size_t max_bytes_ = 0;
};

struct Scene {
  std::vector<SceneCurve> curves_;
  std::vector<SceneNode> nodes_;
  Geom::OptRect bbox_;                             ///< of all curves
  double size_ = 0.0;                              ///< diagonal of bbox_ (report: scene_size)
  std::optional<std::array<double, 4>> viewbox_;   ///< root viewBox [x, y, w, h]
  SkipCounts skipped_;
  /// Curves left out to stay within ScanOptions::max_bytes_ (0: none).
  std::size_t memory_cut_ = 0;
  /// The document scanned. SceneNode::xml_/instance_ point into it; holding it here keeps them
  /// valid for as long as the Scene lives (Document copies share the parsed tree). Last member, so
  /// that aggregate initialisation of the fields above keeps working.
  Document document_;
};

/// Walk the document and collect every drawn curve in root user space. Each curve's fast bounds
/// are computed before it returns (lib2geom fills that cache on first use, which is not safe
/// from two threads at once), so that the stages may call boundsFast() on the scene's paths,
/// and on copies of them, from any thread.
Scene scan(const Document& document, const ScanOptions& options = {});

/// Parse an SVG `transform` attribute (all forms: matrix, translate, scale, rotate(a cx cy),
/// skewX, skewY, lists with or without commas). Returns identity for empty input and nullopt
/// on a syntax error (SVG: an invalid transform list is ignored as a whole).
std::optional<Affine> parse_transform(std::string_view text);

/// The geometry of one element (path/rect/circle/…) in its own user space, subpath by subpath.
/// `bad_data` is set when path data had an error (the geometry before it is returned).
Geom::PathVector element_geometry(pugi::xml_node element, bool* bad_data = nullptr);

}  // namespace vecsym
