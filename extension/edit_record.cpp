// Stored arrangement records: reading, selection, writing back (edit_record.h).
#include "edit_record.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include <2geom/svg-path-parser.h>

#include "namespaces.h"
#include "svg_values.h"
#include "tag_schema.h"
#include "vecsym/document.h"
#include "vecsym/scene.h"

namespace vecsym {

namespace {

std::vector<pugi::xml_node> elements_in_order(pugi::xml_node root) {
  std::vector<pugi::xml_node> out{root};
  for (std::size_t i = 0; i < out.size(); ++i) {
    // Breadth would change the order; collect children right after their parent instead.
    std::vector<pugi::xml_node> kids;
    for (auto c : out[i].children())
      if (c.type() == pugi::node_element) kids.push_back(c);
    out.insert(out.begin() + static_cast<long>(i) + 1, kids.begin(), kids.end());
  }
  return out;
}

}  // namespace

VecsymNames::VecsymNames(pugi::xml_node root) : svg_(element_prefix(root)) {
  bool added = false;
  vecsym_ = ensure_prefix(root, kVecsymNamespace, tag::kPreferredPrefix, &added);
  inkscape_ = ensure_prefix(root, kInkscapeNamespace, "inkscape", &added);
}

std::string VecsymNames::operator()(const char* local) const { return qualify(vecsym_, local); }
std::string VecsymNames::inkscape(const char* local) const { return qualify(inkscape_, local); }

std::string VecsymNames::get(pugi::xml_node node, const char* local) const {
  return node.attribute((*this)(local).c_str()).value();
}

void VecsymNames::set(pugi::xml_node node, const char* local, const std::string& value) const {
  const std::string name = (*this)(local);
  pugi::xml_attribute a = node.attribute(name.c_str());
  if (!a) a = node.append_attribute(name.c_str());
  a.set_value(value.c_str());
}

std::vector<double> parse_numbers(const std::string& text) {
  std::vector<double> out;
  std::istringstream in(text);
  for (double v; in >> v;) out.push_back(v);
  return out;
}

std::vector<std::string> split_words(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) out.push_back(word);
    word.clear();
  };
  for (char c : text) {
    if (c == separator || (separator == ' ' && std::isspace(static_cast<unsigned char>(c)))) flush();
    else word += c;
  }
  flush();
  return out;
}

std::vector<RecordArrangement> read_arrangements(pugi::xml_node root, const VecsymNames& names) {
  std::map<std::string, std::vector<pugi::xml_node>> arrangement_records, element_records, in_place;
  std::map<std::string, pugi::xml_node> arrangement_groups, element_groups;
  std::vector<std::string> order;
  for (pugi::xml_node n : elements_in_order(root)) {
    const std::string role = names.get(n, tag::kRole);
    const std::string aid = names.get(n, tag::kArrangement), eid = names.get(n, tag::kElement);
    if (!names.get(n, tag::kPositions).empty() && !aid.empty()) {
      if (!arrangement_records.count(aid)) order.push_back(aid);
      arrangement_records[aid].push_back(n);
    }
    if (!names.get(n, tag::kCentroid).empty() && !eid.empty()) element_records[eid].push_back(n);
    if (role == tag::kRoleArrangement && !aid.empty()) arrangement_groups.emplace(aid, n);
    if (role == tag::kRoleElement && !eid.empty()) element_groups.emplace(eid, n);
    if (role.empty() && names.get(n, tag::kShows).empty() && !eid.empty())
      for (const auto& w : split_words(eid)) in_place[w].push_back(n);
  }

  const std::map<std::string, pugi::xml_node> by_id = nodes_by_id(root);
  std::vector<RecordArrangement> out;
  for (const std::string& aid : order) {
    RecordArrangement a;
    a.id_ = aid;
    a.records_ = arrangement_records[aid];
    if (auto g = arrangement_groups.find(aid); g != arrangement_groups.end()) a.group_ = g->second;
    const pugi::xml_node r = a.records_.front();
    Geom::PathVector pv;
    try {
      pv = Geom::parse_svg_path(names.get(r, tag::kPath).c_str());
    } catch (const std::exception&) {
      continue;
    }
    if (pv.empty()) continue;
    EditArrangement& e = a.arrangement_;
    e.path_ = pv[0];
    e.closed_ = names.get(r, tag::kClosed) == "true" || pv[0].closed();
    e.rule_ = names.get(r, tag::kSpacingRule) == to_string(SpacingRule::kProportional)
                  ? SpacingRule::kProportional : SpacingRule::kConstant;
    const auto step = parse_numbers(names.get(r, tag::kScaleStep));
    e.scale_step_ = step.empty() ? 1.0 : step[0];
    const std::vector<std::string> ids = split_words(names.get(r, tag::kElements));
    const std::vector<double> positions = parse_numbers(names.get(r, tag::kPositions));
    std::map<std::string, std::size_t> index;
    for (std::size_t k = 0; k < ids.size(); ++k) {
      RecordElement re;
      re.id_ = ids[k];
      re.records_ = element_records[ids[k]];
      EditElement geometry;
      geometry.position_ = k < positions.size() ? positions[k] : 0.0;
      if (!re.records_.empty()) {
        const pugi::xml_node m = re.records_.front();
        re.class_ = names.get(m, tag::kClass);
        const auto c = parse_numbers(names.get(m, tag::kCentroid));
        if (c.size() >= 2) geometry.centroid_ = Point(c[0], c[1]);
        const auto len = parse_numbers(names.get(m, tag::kLength));
        if (!len.empty()) geometry.size_ = len[0];
        // Partial subpaths ("node:0,2" of more) cannot move by a transform of their node.
        for (const auto& src : split_words(names.get(m, tag::kSources)))
          if (!whole_source(src, by_id)) re.movable_ = false;
      } else {
        re.movable_ = false;
      }
      if (auto g = element_groups.find(ids[k]); g != element_groups.end()) {
        re.nodes_ = {g->second};
        re.movable_ = true;
        for (auto c : g->second.children())
          if (c.type() == pugi::node_element) re.artwork_.push_back(c);
      } else {
        re.nodes_ = in_place[ids[k]];
        re.artwork_ = re.nodes_;
        for (auto n : re.nodes_)
          if (split_words(names.get(n, tag::kElement)).size() != 1) re.movable_ = false;
        if (re.nodes_.empty()) re.movable_ = false;
      }
      index.emplace(ids[k], k);
      e.elements_.push_back(geometry);
      a.elements_.push_back(std::move(re));
    }
    for (const auto& pair : split_words(names.get(r, tag::kPairs), ';')) {
      const auto two = split_words(pair);
      if (two.size() == 2 && index.count(two[0]) && index.count(two[1]))
        e.pairs_.emplace_back(index[two[0]], index[two[1]]);
    }
    if (!a.elements_.empty()) out.push_back(std::move(a));
  }
  return out;
}

SelectedRecord selected_record(pugi::xml_node node, pugi::xml_node root, const VecsymNames& names) {
  SelectedRecord out;
  for (pugi::xml_node n = node; n && n != root; n = n.parent()) {
    const std::string role = names.get(n, tag::kRole);
    if (role == tag::kRoleOverlay) break;
    if (role == tag::kRoleArrangement) { out.arrangement_ = names.get(n, tag::kArrangement); break; }
    const auto elements = split_words(names.get(n, tag::kElement));
    if (!elements.empty()) { out.element_ = elements.front(); break; }
    if (!names.get(n, tag::kPositions).empty()) { out.arrangement_ = names.get(n, tag::kArrangement); break; }
  }
  return out;
}

std::map<std::string, pugi::xml_node> nodes_by_id(pugi::xml_node root) {
  std::map<std::string, pugi::xml_node> by_id;
  for (pugi::xml_node n : elements_in_order(root))
    if (auto id = n.attribute("id")) by_id.emplace(id.value(), n);
  return by_id;
}

pugi::xml_node whole_source(const std::string& word, const std::map<std::string, pugi::xml_node>& by_id) {
  const auto colon = word.find(':');
  auto found = by_id.find(word.substr(0, colon));
  if (found == by_id.end()) return {};
  if (colon == std::string::npos) return found->second;
  std::set<int> listed;
  for (const auto& w : split_words(word.substr(colon + 1), ','))
    listed.insert(std::atoi(w.c_str()));
  const std::size_t subpaths = element_geometry(found->second).size();
  if (listed.size() != subpaths) return {};
  for (std::size_t k = 0; k < subpaths; ++k)
    if (!listed.count(static_cast<int>(k))) return {};
  return found->second;
}

bool is_shape(pugi::xml_node n) {
  static const std::set<std::string_view> shapes{"path", "line", "polyline", "polygon", "rect", "circle", "ellipse"};
  return shapes.count(local_name(n)) != 0;
}

std::vector<Picked> pick(const std::vector<RecordArrangement>& arrangements,
                         const std::vector<std::string>& ids, pugi::xml_node root,
                         const VecsymNames& names) {
  std::vector<Picked> out;
  if (ids.empty()) {
    for (std::size_t a = 0; a < arrangements.size(); ++a) out.push_back({a, std::nullopt});
    return out;
  }
  const std::map<std::string, pugi::xml_node> by_id = nodes_by_id(root);
  auto add = [&](std::size_t a, std::optional<std::size_t> e) {
    for (Picked& p : out)
      if (p.arrangement_ == a) {
        if (!p.element_) p.element_ = e;
        return;
      }
    out.push_back({a, e});
  };
  for (const std::string& id : ids) {
    auto found = by_id.find(id);
    if (found == by_id.end()) continue;
    const SelectedRecord sel = selected_record(found->second, root, names);
    const std::string& eid = sel.element_;
    const std::string& aid = sel.arrangement_;
    for (std::size_t a = 0; a < arrangements.size(); ++a) {
      if (!aid.empty() && arrangements[a].id_ == aid) add(a, std::nullopt);
      for (std::size_t k = 0; !eid.empty() && k < arrangements[a].elements_.size(); ++k)
        if (arrangements[a].elements_[k].id_ == eid) add(a, k);
    }
  }
  return out;
}

Affine own_transform(pugi::xml_node node) {
  return parse_transform(node.attribute("transform").value()).value_or(Affine::identity());
}

Expected<Affine> parent_to_root(pugi::xml_node node) {
  Affine m = Affine::identity();
  for (pugi::xml_node n = node.parent(); n && n.parent() && n.parent().type() == pugi::node_element;
       n = n.parent()) {  // up to, not including, the root <svg>
    if (local_name(n) == "svg")
      return Error{"cannot edit '" + std::string(node.attribute("id").value()) + "' inside a nested <svg>"};
    m = m * own_transform(n);
  }
  return m;
}

std::string precise_matrix(const Affine& m) {
  std::string s = "matrix(";
  for (int i = 0; i < 6; ++i) {
    char buffer[32];
    const double v = std::abs(m[i]) < 1e-12 ? 0.0 : m[i];
    std::snprintf(buffer, sizeof buffer, "%.10g", v);
    s += (i ? "," : "") + std::string(buffer);
  }
  return s + ")";
}

Expected<bool> move_node(pugi::xml_node node, const Affine& motion) {
  auto parent = parent_to_root(node);
  if (!parent) return parent.error();
  const Affine moved = own_transform(node) * *parent * motion * parent->inverse();
  pugi::xml_attribute t = node.attribute("transform");
  if (!t) t = node.append_attribute("transform");
  t.set_value(precise_matrix(moved).c_str());
  return true;
}

double stored_spacing(const EditArrangement& a) {
  const PathWalk walk(a.path_, a.closed_, 1.0 / 1024);
  const std::vector<EditUnit> units = edit_units(a, walk);
  const std::size_t steps = a.closed_ ? units.size() : units.size() - (units.empty() ? 0 : 1);
  if (steps == 0 || units.size() < 2) return 0.0;
  double sum = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    const EditUnit& u = units[k];
    const double d = Geom::distance(u.reference_, units[(k + 1) % units.size()].reference_);
    sum += a.rule_ == SpacingRule::kProportional ? d / std::max(u.size_, 1e-12) : d;
  }
  return sum / double(steps);
}

void write_edited_record(const RecordArrangement& a, const EditArrangement& after,
                         const std::vector<Affine>& motions, const VecsymNames& names) {
  std::vector<std::string> positions;
  for (const EditElement& e : after.elements_) positions.push_back(format_number(e.position_));
  for (pugi::xml_node r : a.records_) {
    names.set(r, tag::kPositions, join(positions));
    names.set(r, tag::kScaleStep, format_number(after.scale_step_));
    names.set(r, tag::kSpacing, format_number(stored_spacing(after)));
  }
  for (std::size_t i = 0; i < a.elements_.size() && i < after.elements_.size(); ++i) {
    const EditElement& e = after.elements_[i];
    const Affine& m = motions[i];
    for (pugi::xml_node r : a.elements_[i].records_) {
      names.set(r, tag::kPosition, format_number(e.position_));
      names.set(r, tag::kCentroid, format_point(e.centroid_));
      names.set(r, tag::kLength, format_number(e.size_));
      if (local_name(r) == "circle") {
        r.attribute("cx").set_value(format_number(e.centroid_.x()).c_str());
        r.attribute("cy").set_value(format_number(e.centroid_.y()).c_str());
      }
      const auto frame = parse_numbers(names.get(r, tag::kFrame));
      if (frame.size() == 3) {
        const double angle = wrap_angle((frame[0] * kDegree) + std::atan2(m[1], m[0])) / kDegree;
        names.set(r, tag::kFrame, format_number(angle) + " " + format_number(frame[1] * std::sqrt(std::abs(m.det()))) +
                                      (frame[2] != 0 ? " 1" : " 0"));
      }
      if (auto t = names.get(r, tag::kTransform); !t.empty())
        if (auto from = parse_transform(t)) names.set(r, tag::kTransform, precise_matrix(*from * m));
      const auto box = parse_numbers(names.get(r, tag::kBbox));
      if (box.size() == 4) {
        Geom::Rect b(Point(box[0], box[1]), Point(box[2], box[3]));
        Geom::Rect moved = b * m;
        names.set(r, tag::kBbox, format_point(moved.min()) + " " + format_point(moved.max()));
      }
    }
  }
}

}  // namespace vecsym
