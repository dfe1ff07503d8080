/// Document ─► Scene (docs/design "Pipeline"). An iterative walk of
/// the rendering tree (SVG 1.1 §14.2 "what is rendered"): transforms compose from the root's user
/// space down (the root's own viewBox mapping is not applied, docs/report-format.md), nested
/// viewports and `<use>` instances are expanded, and what is not drawn is counted, not analysed.
#include <cmath>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <2geom/bezier-curve.h>
#include <2geom/elliptical-arc.h>

#include "memory_budget.h"
#include "svg_shapes.h"
#include "svg_style.h"
#include "svg_values.h"
#include "svg_viewport.h"
#include "vecsym/scene.h"

namespace vecsym {

namespace {

using svg::Axis;
using svg::ViewportSize;

/// Elements visited between two looks at the deadline (a look costs a clock read).
constexpr std::size_t kDeadlineStride = 256;

/// Next element after `node` in document order inside the subtree of `stop`, without recursion.
pugi::xml_node next_preorder(pugi::xml_node node, pugi::xml_node stop) {
  if (pugi::xml_node child = node.first_child()) return child;
  while (node && node != stop) {
    if (pugi::xml_node sibling = node.next_sibling()) return sibling;
    node = node.parent();
  }
  return {};
}

bool finite(const Affine& m) {
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(m[i])) return false;
  return true;
}

/// A transform that can draw something: finite and invertible (SVG 1.1 §7.5: a singular
/// transform, e.g. scale(0), renders nothing).
bool drawable(const Affine& m) {
  const double det = m.det();
  return finite(m) && std::isfinite(det) && det != 0.0;
}

bool finite(Point p) { return std::isfinite(p[0]) && std::isfinite(p[1]); }

/// Every coordinate that defines the path is finite.
bool finite(const Geom::Path& path) {
  if (!finite(path.initialPoint())) return false;
  for (std::size_t i = 0; i < path.size_default(); ++i) {
    const Geom::Curve& c = path[i];
    if (!finite(c.initialPoint()) || !finite(c.finalPoint())) return false;
    if (const auto* bezier = dynamic_cast<const Geom::BezierCurve*>(&c)) {
      for (std::size_t k = 0; k <= bezier->order(); ++k)
        if (!finite(bezier->controlPoint(k))) return false;
    } else if (const auto* arc = dynamic_cast<const Geom::EllipticalArc*>(&c)) {
      if (!finite(arc->center()) || !finite(arc->rays()) || !std::isfinite(arc->rotationAngle()))
        return false;
    } else if (!finite(c.pointAt(0.5))) {
      return false;
    }
  }
  return true;
}

/// A subpath that draws nothing: a lone moveto, or only zero-length segments.
bool degenerate(const Geom::Path& path) {
  for (std::size_t i = 0; i < path.size_default(); ++i)
    if (!path[i].isDegenerate()) return false;
  return true;
}

Affine translation(double x, double y) { return Affine(1, 0, 0, 1, x, y); }

/// The `href` of a `use`: SVG 2 `href` wins over `xlink:href` (any prefix bound to XLink).
std::string_view href(pugi::xml_node use) {
  if (pugi::xml_attribute plain = use.attribute("href")) return plain.value();
  for (pugi::xml_attribute a = use.first_attribute(); a; a = a.next_attribute()) {
    std::string_view name = a.name();
    const std::size_t colon = name.find(':');
    if (colon != std::string_view::npos && name.substr(colon + 1) == "href" &&
        name.substr(0, colon) != "xmlns")
      return a.value();
  }
  return {};
}

/// Elements never rendered directly (SVG 1.1 §14.2; Inkscape's metadata): skipped and counted.
bool never_rendered(std::string_view name) {
  return name == "defs" || name == "clipPath" || name == "mask" || name == "marker" ||
         name == "pattern" || name == "metadata" || name == "title" || name == "desc" ||
         name == "symbol" || name == "foreignObject" || name == "namedview";
}

/// Containers whose children are drawn in their own coordinate system.
bool is_container(std::string_view name) { return name == "g" || name == "a" || name == "svg"; }

/// One XML namespace scope: the declarations of one element, and the enclosing scope.
struct NamespaceScope {
  int parent_ = -1;
  std::vector<std::pair<std::string, std::string>> declarations_;  ///< prefix ("" = default), uri
};

/// One element to visit, with everything it inherits.
struct Frame {
  pugi::xml_node node_;
  Affine parent_to_root_ = Affine::identity();  ///< parent user space ─► root user space
  ViewportSize viewport_;                      ///< what percentages refer to
  pugi::xml_node instance_;                    ///< outermost `use` being expanded, or null
  int chain_ = -1;                             ///< innermost link of the `use` chain, or -1
  int use_depth_ = 0;
  int scope_ = -1;                             ///< namespace scope of the parent
  std::size_t depth_ = 0;
  bool visible_ = true;                        ///< inherited `visibility`
  bool selected_ = true;                       ///< inside the `--id` selection
  bool use_target_ = false;                    ///< node_ is what a `use` references
  std::optional<double> use_width_, use_height_;  ///< the referencing `use`'s width/height
};

struct UseLink {
  int parent_ = -1;
  pugi::xml_node target_;
};

class Walker {
 public:
  Walker(const Document& document, const ScanOptions& options)
      : document_(document), options_(options), selection_(options.ids_.begin(), options.ids_.end()) {}

  Scene run() {
    const pugi::xml_node root = document_.root();
    scene_.document_ = document_;
    if (!root) return std::move(scene_);
    index_ids(root);
    scene_.viewbox_ = svg::parse_viewbox(root.attribute("viewBox").value());

    Frame start;
    start.node_ = root;
    start.selected_ = selection_.empty();
    stack_.push_back(start);
    for (std::size_t visited = 0; !stack_.empty(); ++visited) {
      // Out of time: the elements not yet visited are left out (the pipeline names the stage).
      if (visited % kDeadlineStride == 0 && options_.deadline_.expired()) break;
      Frame frame = std::move(stack_.back());
      stack_.pop_back();
      visit(frame);
    }
    for (const SceneCurve& curve : scene_.curves_) {
      scene_.bbox_.unionWith(curve.path_.boundsExact());
      // lib2geom caches a path's fast bounds in the data that copies of the path share, and
      // fills the cache on the first boundsFast() (a const method): two threads making that
      // first call on paths that share data race, and one may read a half-written box. The
      // stages run in parallel read the scene's paths and copies of them (gap joining sorts its
      // curves by their boxes while symmetry detection groups shapes by theirs), so every cache
      // is filled here, before any thread starts: after scan(), boundsFast() only reads.
      static_cast<void>(curve.path_.boundsFast());
    }
    if (scene_.bbox_) scene_.size_ = Geom::distance(scene_.bbox_->min(), scene_.bbox_->max());
    return std::move(scene_);
  }

 private:
  void index_ids(pugi::xml_node root) {
    for (pugi::xml_node n = root; n; n = next_preorder(n, root)) {
      if (n.type() != pugi::node_element) continue;
      if (pugi::xml_attribute id = n.attribute("id")) ids_.emplace(id.value(), n);  // first wins
    }
  }

  /// Count a skip, but only for what is inside the selection.
  void count(const Frame& frame, int SkipCounts::*field) {
    if (frame.selected_) ++(scene_.skipped_.*field);
  }

  /// New scope when `node` declares namespaces, else `parent`.
  int scope_of(pugi::xml_node node, int parent) {
    NamespaceScope scope;
    for (pugi::xml_attribute a = node.first_attribute(); a; a = a.next_attribute()) {
      std::string_view name = a.name();
      if (name == "xmlns") {
        scope.declarations_.emplace_back("", a.value());
      } else if (name.substr(0, 6) == "xmlns:") {
        scope.declarations_.emplace_back(std::string(name.substr(6)), a.value());
      }
    }
    if (scope.declarations_.empty()) return parent;
    scope.parent_ = parent;
    scopes_.push_back(std::move(scope));
    return static_cast<int>(scopes_.size()) - 1;
  }

  /// The scope in force at `node` in the document (for `use` targets, which inherit their
  /// namespaces from where they are written, not from the `use`).
  int document_scope(pugi::xml_node node) {
    auto found = document_scopes_.find(node.internal_object());
    if (found != document_scopes_.end()) return found->second;
    std::vector<pugi::xml_node> ancestors;
    for (pugi::xml_node p = node.parent(); p && p.type() == pugi::node_element; p = p.parent())
      ancestors.push_back(p);
    int scope = -1;
    for (auto it = ancestors.rbegin(); it != ancestors.rend(); ++it) scope = scope_of(*it, scope);
    document_scopes_.emplace(node.internal_object(), scope);
    return scope;
  }

  /// Is `node` an SVG element? Unprefixed elements without a default namespace count as SVG
  /// (hand-written files often omit xmlns; Inkscape reads them as SVG).
  bool is_svg(pugi::xml_node node, int scope) const {
    std::string_view name = node.name();
    const std::size_t colon = name.find(':');
    const std::string_view prefix = colon == std::string_view::npos ? "" : name.substr(0, colon);
    const std::string* uri = namespace_uri(prefix, scope);
    if (!uri) return prefix.empty();
    return *uri == kSvgNamespace || (prefix.empty() && uri->empty());
  }

  /// The uri bound to `prefix` in `scope`, or nullptr.
  const std::string* namespace_uri(std::string_view prefix, int scope) const {
    for (int s = scope; s >= 0; s = scopes_[s].parent_) {
      for (const auto& [p, uri] : scopes_[s].declarations_)
        if (p == prefix) return &uri;
    }
    return nullptr;
  }

  /// vecsym's overlay layer from an earlier run (`vecsym:role="overlay"`, docs/design "SVG written
  /// back"), whatever prefix the document binds to urn:vecsym:1.
  bool is_overlay(pugi::xml_node node, int scope) const {
    for (pugi::xml_attribute a = node.first_attribute(); a; a = a.next_attribute()) {
      std::string_view name = a.name();
      const std::size_t colon = name.find(':');
      if (colon == std::string_view::npos || name.substr(colon + 1) != "role") continue;
      if (std::string_view(a.value()) != "overlay") continue;
      const std::string* uri = namespace_uri(name.substr(0, colon), scope);
      if (uri && *uri == kVecsymNamespace) return true;
    }
    return false;
  }

  /// Viewport of the root: its viewBox, else its width and height, else 100 × 100.
  ViewportSize root_viewport(pugi::xml_node root) const {
    if (scene_.viewbox_) return {(*scene_.viewbox_)[2], (*scene_.viewbox_)[3]};
    ViewportSize vp;
    const ViewportSize fallback;
    if (auto w = svg::parse_length(root.attribute("width").value(), Axis::kX, fallback); w && *w > 0)
      vp.width_ = *w;
    if (auto h = svg::parse_length(root.attribute("height").value(), Axis::kY, fallback); h && *h > 0)
      vp.height_ = *h;
    return vp;
  }

  /// Local transform and children's viewport of a nested `svg`, or of a `symbol` drawn through
  /// `use` (SVG 1.1 §5.6, §7.9; SVG 2 §5.6: the `use`'s width/height override the element's).
  /// Returns false when the viewport is empty (nothing is rendered).
  bool viewport_transform(const Frame& frame, Affine& local, ViewportSize& children) const {
    const pugi::xml_node n = frame.node_;
    const ViewportSize& vp = frame.viewport_;
    const double x = svg::parse_length(n.attribute("x").value(), Axis::kX, vp).value_or(0);
    const double y = svg::parse_length(n.attribute("y").value(), Axis::kY, vp).value_or(0);
    double width = svg::parse_length(n.attribute("width").value(), Axis::kX, vp).value_or(vp.width_);
    double height = svg::parse_length(n.attribute("height").value(), Axis::kY, vp).value_or(vp.height_);
    if (frame.use_width_) width = *frame.use_width_;
    if (frame.use_height_) height = *frame.use_height_;
    if (!(width > 0) || !(height > 0)) return false;  // SVG 1.1 §5.1.2: zero disables rendering
    const auto viewbox = svg::parse_viewbox(n.attribute("viewBox").value());
    if (viewbox) {
      local = svg::viewbox_transform(*viewbox, n.attribute("preserveAspectRatio").value(), x, y, width,
                                     height);
      children = {(*viewbox)[2], (*viewbox)[3]};
    } else {
      local = translation(x, y);
      children = {width, height};
    }
    return true;
  }

  void visit(Frame& frame) {
    const pugi::xml_node n = frame.node_;
    if (n.type() != pugi::node_element) return;
    if (!frame.instance_ && !frame.selected_ && !selection_.empty()) {
      if (pugi::xml_attribute id = n.attribute("id"); id && selection_.count(id.value())) frame.selected_ = true;
    }
    if (frame.depth_ > options_.max_depth_) {
      count(frame, &SkipCounts::not_rendered_);
      return;
    }
    if (frame.instance_ && ++use_elements_ > options_.max_use_elements_) {
      count(frame, &SkipCounts::use_limit_);
      return;
    }
    const int scope = scope_of(n, frame.scope_);
    if (!is_svg(n, scope)) {
      count(frame, &SkipCounts::not_rendered_);  // foreign elements (sodipodi:namedview, …)
      return;
    }
    const std::string_view name = local_name(n);
    const bool is_root = n == document_.root() && !frame.use_target_;
    if (is_overlay(n, scope)) {
      count(frame, &SkipCounts::not_rendered_);  // what vecsym drew last time is not artwork
      return;
    }
    if (svg::display_none(n) && !(name == "symbol" && frame.use_target_)) {
      count(frame, &SkipCounts::hidden_);
      return;
    }
    const bool visible = svg::visible(n, frame.visible_);

    Affine local = Affine::identity();
    ViewportSize children = frame.viewport_;
    if (is_root) {
      children = root_viewport(n);  // the root's viewBox mapping is not applied (docs/report-format.md)
    } else if (name == "svg" || (name == "symbol" && frame.use_target_)) {
      if (!viewport_transform(frame, local, children)) return;
      if (name == "svg") local = local * parse_transform(n.attribute("transform").value()).value_or(Affine::identity());
    } else {
      local = parse_transform(n.attribute("transform").value()).value_or(Affine::identity());
    }
    const Affine to_root = local * frame.parent_to_root_;

    if (name == "text" || name == "flowRoot") {
      count(frame, &SkipCounts::text_);
      return;
    }
    if (name == "image") {
      count(frame, &SkipCounts::images_);
      return;
    }
    if (never_rendered(name) && !(name == "symbol" && frame.use_target_)) {
      count(frame, &SkipCounts::not_rendered_);
      return;
    }
    const bool shape = svg::is_shape(name);
    if (!shape && name != "use" && !is_container(name) && name != "switch" && name != "symbol") {
      return;  // gradients, filters, styles, scripts, unknown elements: nothing to draw
    }
    if (!drawable(to_root)) {
      count(frame, &SkipCounts::non_finite_);
      return;
    }
    if (shape) {
      if (!frame.selected_) return;
      if (!visible) {
        count(frame, &SkipCounts::hidden_);
        return;
      }
      add_geometry(frame, to_root, children);
      return;
    }
    if (name == "use") {
      expand_use(frame, to_root, visible);
      return;
    }
    push_children(frame, to_root, children, visible, scope, name == "switch");
  }

  /// Children in document order (pushed in reverse onto the stack). For `switch`, only the first
  /// child whose conditions hold (SVG 1.1 §5.8.2; no `requiredExtensions` is supported).
  void push_children(const Frame& frame, const Affine& to_root, const ViewportSize& viewport,
                     bool visible, int scope, bool only_first) {
    Frame child;
    child.parent_to_root_ = to_root;
    child.viewport_ = viewport;
    child.instance_ = frame.instance_;
    child.chain_ = frame.chain_;
    child.use_depth_ = frame.use_depth_;
    child.scope_ = scope;
    child.depth_ = frame.depth_ + 1;
    child.visible_ = visible;
    child.selected_ = frame.selected_;
    if (only_first) {
      for (pugi::xml_node c = frame.node_.first_child(); c; c = c.next_sibling()) {
        if (c.type() != pugi::node_element || c.attribute("requiredExtensions")) continue;
        child.node_ = c;
        stack_.push_back(child);
        return;
      }
      return;
    }
    for (pugi::xml_node c = frame.node_.last_child(); c; c = c.previous_sibling()) {
      if (c.type() != pugi::node_element) continue;
      child.node_ = c;
      stack_.push_back(child);
    }
  }

  /// `use` (SVG 1.1 §5.6): the referenced element drawn with transform · translate(x, y).
  void expand_use(const Frame& frame, const Affine& to_root, bool visible) {
    const pugi::xml_node use = frame.node_;
    std::string_view ref = href(use);
    while (!ref.empty() && svg::is_wsp(ref.front())) ref.remove_prefix(1);
    while (!ref.empty() && svg::is_wsp(ref.back())) ref.remove_suffix(1);
    if (ref.size() < 2 || ref[0] != '#') return;  // only same-document references; nothing is fetched
    auto found = ids_.find(std::string(ref.substr(1)));
    if (found == ids_.end()) return;
    const pugi::xml_node target = found->second;
    // A cycle: the target contains this use (it is an ancestor) or is being expanded already.
    bool cycle = false;
    for (pugi::xml_node p = use; p && !cycle; p = p.parent()) cycle = p == target;
    for (int link = frame.chain_; link >= 0 && !cycle; link = chain_[link].parent_)
      cycle = chain_[link].target_ == target;
    if (cycle || frame.use_depth_ >= options_.max_use_depth_ || use_elements_ >= options_.max_use_elements_) {
      count(frame, &SkipCounts::use_limit_);
      return;
    }
    const ViewportSize& vp = frame.viewport_;
    const double x = svg::parse_length(use.attribute("x").value(), Axis::kX, vp).value_or(0);
    const double y = svg::parse_length(use.attribute("y").value(), Axis::kY, vp).value_or(0);
    Frame next;
    next.node_ = target;
    next.parent_to_root_ = translation(x, y) * to_root;
    next.viewport_ = vp;
    next.instance_ = frame.instance_ ? frame.instance_ : use;
    chain_.push_back({frame.chain_, target});
    next.chain_ = static_cast<int>(chain_.size()) - 1;
    next.use_depth_ = frame.use_depth_ + 1;
    next.scope_ = document_scope(target);
    next.depth_ = frame.depth_ + 1;
    next.visible_ = visible;
    next.selected_ = frame.selected_;
    next.use_target_ = true;
    if (use.attribute("width")) next.use_width_ = svg::parse_length(use.attribute("width").value(), Axis::kX, vp);
    if (use.attribute("height"))
      next.use_height_ = svg::parse_length(use.attribute("height").value(), Axis::kY, vp);
    stack_.push_back(std::move(next));
  }

  void add_geometry(const Frame& frame, const Affine& to_root, const ViewportSize& viewport) {
    if (scene_.curves_.size() >= options_.max_curves_) {
      count(frame, &SkipCounts::use_limit_);
      return;
    }
    svg::ShapeGeometry geometry;
    try {
      geometry = svg::shape_geometry(frame.node_, viewport);
    } catch (const std::exception&) {  // lib2geom throws on pathological input; never crash
      ++scene_.skipped_.bad_path_data_;
      return;
    }
    if (geometry.bad_data_) ++scene_.skipped_.bad_path_data_;
    bool non_finite = geometry.non_finite_;
    const std::size_t node_index = scene_.nodes_.size();
    bool added = false;
    std::size_t bytes = kNodeBytes;
    for (std::size_t i = 0; i < geometry.paths_.size(); ++i) {
      const Geom::Path& source = geometry.paths_[i];
      if (!finite(source)) {
        non_finite = true;
        continue;
      }
      if (degenerate(source)) continue;  // dropped; the indices of the others stay the source's
      if (scene_.curves_.size() >= options_.max_curves_) {
        ++scene_.skipped_.use_limit_;
        break;
      }
      const std::size_t curve_bytes = kCurveBytes + kSegmentBytes * source.size_closed();
      if (options_.max_bytes_ > 0 && bytes_ + bytes + curve_bytes > options_.max_bytes_) {
        ++scene_.skipped_.use_limit_;  // over the memory budget: left out like past max_curves_
        ++scene_.memory_cut_;
        continue;
      }
      bytes += curve_bytes;
      Geom::Path path = source * to_root;
      if (!finite(path)) {  // overflow in the transform
        non_finite = true;
        continue;
      }
      SceneCurve curve;
      curve.closed_ = path.closed();
      curve.path_ = std::move(path);
      curve.node_ = node_index;
      curve.subpath_ = static_cast<int>(i);
      scene_.curves_.push_back(std::move(curve));
      added = true;
    }
    if (non_finite) ++scene_.skipped_.non_finite_;
    if (!added) return;
    bytes_ += bytes;
    SceneNode node;
    node.xml_ = frame.node_;
    node.instance_ = frame.instance_ ? frame.instance_ : frame.node_;
    node.id_ = node.instance_.attribute("id").value();
    node.to_root_ = to_root;
    node.through_use_ = static_cast<bool>(frame.instance_);
    scene_.nodes_.push_back(std::move(node));
  }

  const Document& document_;
  const ScanOptions& options_;
  std::unordered_set<std::string> selection_;
  std::unordered_map<std::string, pugi::xml_node> ids_;
  std::unordered_map<pugi::xml_node_struct*, int> document_scopes_;
  std::vector<NamespaceScope> scopes_;
  std::vector<UseLink> chain_;
  std::vector<Frame> stack_;
  std::size_t use_elements_ = 0;
  std::size_t bytes_ = 0;  ///< estimated memory of the curves and nodes kept
  Scene scene_;
};

}  // namespace

Scene scan(const Document& document, const ScanOptions& options) { return Walker(document, options).run(); }

}  // namespace vecsym
