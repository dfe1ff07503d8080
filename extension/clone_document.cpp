// Repeats to clones (edit_document.h; beyond the paper): every exact repeat of a class
// prototype becomes a `<use>` of it.
#include <map>
#include <set>

#include <2geom/pathvector.h>
#include <Eigen/Dense>

#include "edit_document.h"
#include "edit_record.h"
#include "namespaces.h"
#include "tag_schema.h"
#include "vecsym/document.h"
#include "vecsym/scene.h"

namespace vecsym {
namespace {

constexpr const char* kXlinkNamespace = "http://www.w3.org/1999/xlink";

/// Attributes that say where a shape is, not how it is painted.
bool geometry_attribute(std::string_view name) {
  static const std::set<std::string_view> names{"id", "transform", "d", "x", "y", "width", "height", "cx",
                                                "cy", "r", "rx", "ry", "points", "x1", "y1", "x2", "y2"};
  return names.count(name) != 0 || name.find(':') != std::string_view::npos;  // any prefixed name
}

/// The node's own painting attributes (style, presentation attributes, class).
std::map<std::string, std::string> own_style(pugi::xml_node n) {
  std::map<std::string, std::string> out;
  for (auto a : n.attributes())
    if (!geometry_attribute(a.name())) out.emplace(a.name(), a.value());
  return out;
}

/// Stroke explicitly switched off on the node itself.
bool no_stroke(pugi::xml_node n) {
  if (std::string_view(n.attribute("stroke").value()) == "none") return true;
  const std::string style = n.attribute("style").value();
  for (std::size_t at = style.find("stroke:"); at != std::string::npos; at = style.find("stroke:", at + 1)) {
    if (at > 0 && style[at - 1] != ';' && style[at - 1] != ' ') continue;
    std::size_t v = style.find_first_not_of(' ', at + 7);
    return v != std::string::npos && style.compare(v, 4, "none") == 0;
  }
  return false;
}

/// Points that fix an affine map of the geometry exactly: each curve at times 0, 1/3, 2/3, and
/// each path's end (Bézier curves map point for point under affine maps).
std::vector<Point> key_points(const Geom::PathVector& pv) {
  std::vector<Point> out;
  for (const Geom::Path& p : pv) {
    for (const Geom::Curve& c : p)
      for (double t : {0.0, 1.0 / 3, 2.0 / 3}) out.push_back(c.pointAt(t));
    out.push_back(p.finalPoint());
  }
  return out;
}

/// Least-squares affine map from `from` to `to` (lib2geom order: to ≈ from * A), with the
/// largest residual; nullopt when the points do not fix a map or the counts differ.
std::optional<std::pair<Affine, double>> fit_affine(const std::vector<Point>& from, const std::vector<Point>& to) {
  if (from.size() != to.size() || from.size() < 3) return std::nullopt;
  Eigen::MatrixXd m(from.size(), 3);
  Eigen::VectorXd x(from.size()), y(from.size());
  for (std::size_t i = 0; i < from.size(); ++i) {
    m.row(static_cast<long>(i)) << from[i].x(), from[i].y(), 1.0;
    x(static_cast<long>(i)) = to[i].x();
    y(static_cast<long>(i)) = to[i].y();
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
  if (qr.rank() < 3) return std::nullopt;
  const Eigen::Vector3d ax = qr.solve(x), ay = qr.solve(y);
  const Affine a(ax(0), ay(0), ax(1), ay(1), ax(2), ay(2));
  double worst = 0;
  for (std::size_t i = 0; i < from.size(); ++i) worst = std::max(worst, Geom::distance(from[i] * a, to[i]));
  return std::make_pair(a, worst);
}

bool same_structure(const Geom::PathVector& a, const Geom::PathVector& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].size() != b[i].size() || a[i].closed() != b[i].closed()) return false;
  return true;
}

bool is_isometry(const Affine& a) {
  return std::abs(std::abs(a.det()) - 1.0) < 1e-6 &&
         std::abs(Geom::dot(Point(a[0], a[1]), Point(a[2], a[3]))) < 1e-6;
}

struct ElementNodes {
  std::string id_;
  std::vector<pugi::xml_node> nodes_;
  bool identity_ = false;  ///< its stored map from the prototype is the identity
};

}  // namespace

CloneSummary clone_document(pugi::xml_document& xml, const std::vector<std::string>& ids,
                            const CloneDocumentOptions& options) {
  CloneSummary summary;
  pugi::xml_node root = xml.document_element();
  const VecsymNames names(root);
  const std::map<std::string, pugi::xml_node> by_id = nodes_by_id(root);

  // Classes to work on: those of the selected elements (all for no ids).
  std::set<std::string> wanted_elements;
  for (const std::string& id : ids)
    if (auto n = by_id.find(id); n != by_id.end()) {
      const SelectedRecord sel = selected_record(n->second, root, names);
      if (!sel.element_.empty()) wanted_elements.insert(sel.element_);
    }

  // Element records (overlay marks) by class, in document order.
  std::map<std::string, std::vector<ElementNodes>> classes;
  std::vector<std::string> class_order;
  std::set<std::string> wanted_classes;
  std::vector<pugi::xml_node> stack{root};
  std::vector<pugi::xml_node> records;
  while (!stack.empty()) {
    pugi::xml_node n = stack.back();
    stack.pop_back();
    if (!names.get(n, tag::kShows).empty() && !names.get(n, tag::kSources).empty()) records.push_back(n);
    std::vector<pugi::xml_node> kids;
    for (auto c : n.children())
      if (c.type() == pugi::node_element) kids.push_back(c);
    stack.insert(stack.end(), kids.rbegin(), kids.rend());
  }
  for (pugi::xml_node r : records) {
    ElementNodes e;
    e.id_ = names.get(r, tag::kElement);
    const std::string cls = names.get(r, tag::kClass);
    if (e.id_.empty() || cls.empty()) continue;
    bool whole = true;
    for (const std::string& src : split_words(names.get(r, tag::kSources))) {
      const pugi::xml_node n = whole_source(src, by_id);
      if (!n || !is_shape(n)) whole = false;
      else e.nodes_.push_back(n);
    }
    if (!whole || e.nodes_.empty()) {
      ++summary.skipped_;
      continue;
    }
    if (auto t = parse_transform(names.get(r, tag::kTransform)))
      e.identity_ = Geom::are_near(*t, Affine::identity(), 1e-9);
    if (!classes.count(cls)) class_order.push_back(cls);
    if (wanted_elements.count(e.id_)) wanted_classes.insert(cls);
    classes[cls].push_back(std::move(e));
  }

  bool added = false;
  const std::string xlink = ensure_prefix(root, kXlinkNamespace, "xlink", &added);
  std::set<pugi::xml_node_struct*> prototypes;
  for (const std::string& cls : class_order) {
    const auto& members = classes[cls];
    std::size_t p = 0;
    for (std::size_t k = 0; k < members.size(); ++k)
      if (members[k].identity_) { p = k; break; }
    for (pugi::xml_node n : members[p].nodes_) prototypes.insert(n.internal_object());
  }

  for (const std::string& cls : class_order) {
    if (!ids.empty() && !wanted_classes.count(cls)) continue;
    const auto& members = classes[cls];
    std::size_t p = 0;
    for (std::size_t k = 0; k < members.size(); ++k)
      if (members[k].identity_) { p = k; break; }
    const ElementNodes& proto = members[p];
    int replaced_here = 0;
    for (std::size_t k = 0; k < members.size(); ++k) {
      if (k == p) continue;
      const ElementNodes& e = members[k];
      // Every node of the instance must be an exact, equally painted repeat of its counterpart.
      std::vector<Affine> uses;
      bool ok = e.nodes_.size() == proto.nodes_.size();
      for (std::size_t i = 0; ok && i < e.nodes_.size(); ++i) {
        pugi::xml_node pn = proto.nodes_[i], en = e.nodes_[i];
        if (prototypes.count(en.internal_object()) || local_name(pn) != local_name(en) ||
            own_style(pn) != own_style(en)) {
          ok = false;
          break;
        }
        const Geom::PathVector gp = element_geometry(pn), ge = element_geometry(en);
        if (!same_structure(gp, ge)) { ok = false; break; }
        auto fit = fit_affine(key_points(gp), key_points(ge));
        const Geom::OptRect box = ge.boundsFast();
        const double size = box ? Geom::L2(box->dimensions()) : 0.0;
        if (!fit || fit->second > options.tolerance_ * size) { ok = false; break; }
        // A stroke scales with the map: only isometries keep it, unless there is none.
        if (!is_isometry(fit->first) && !no_stroke(en)) { ok = false; break; }
        uses.push_back(own_transform(pn).inverse() * fit->first * own_transform(en));
      }
      if (!ok) {
        ++summary.skipped_;
        continue;
      }
      for (std::size_t i = 0; i < e.nodes_.size(); ++i) {
        pugi::xml_node pn = proto.nodes_[i], en = e.nodes_[i];
        pn.remove_attribute(names(tag::kAddedId).c_str());  // the clone needs the id to stay
        pugi::xml_node use = en.parent().insert_child_before(qualify(names.svg_prefix(), "use").c_str(), en);
        for (auto a : en.attributes()) {
          const std::string_view name = a.name();
          if (name == "id" || name.rfind(names(""), 0) == 0 || name == names.inkscape("label"))
            use.append_attribute(a.name()).set_value(a.value());
        }
        use.append_attribute(qualify(xlink, "href").c_str())
            .set_value(("#" + std::string(pn.attribute("id").value())).c_str());
        use.append_attribute("transform").set_value(precise_matrix(uses[i]).c_str());
        en.parent().remove_child(en);
        ++summary.clones_;
      }
      ++replaced_here;
    }
    if (replaced_here) ++summary.classes_;
  }
  return summary;
}

}  // namespace vecsym
