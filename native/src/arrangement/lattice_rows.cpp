/// Rows of a lattice (past paper §4.4–4.7): in a grid every element has two or more neighbours
/// at the base spacing, so the chains of §4.4 turn at right angles or stop, and a grid of 6 × 5
/// dots comes out as eight fragments of three to six. The lattice of a wallpaper pattern knows
/// its rows: the pattern's elements chained along its shortest vector, where they are one motif.
#include <algorithm>
#include <cmath>
#include <map>
#include <cstdlib>
#include <set>
#include <string>

#include "arrangement_detail.h"
#include "vecsym/arrangement.h"

namespace vecsym {
namespace {

/// A successor lies within this share of the lattice vector of c + t1.
constexpr double kRowTolerance = 0.05;
/// Frames of a translated copy agree within this (degrees).
constexpr double kFrameAngle = 2.0;

bool same_pose(const Element& a, const Element& b) {
  if (a.class_ != b.class_ || a.frame_.mirrored_ != b.frame_.mirrored_) return false;
  if (a.free_rotation_ || b.free_rotation_) return true;
  return std::abs(std::remainder(a.frame_.angle_deg_ - b.frame_.angle_deg_, 360.0)) <= kFrameAngle;
}

/// The chains of `members` along t: each element's successor lies at c + t.
std::vector<std::vector<std::size_t>> rows_along(Point t, const std::vector<std::size_t>& members,
                                               const Elements& elements, const ArrangementOptions& options) {
  const double tol = kRowTolerance * Geom::L2(t);
  // The pattern's elements by x, for the search of each one's successor at c + t.
  std::vector<std::size_t> by_x = members;
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) {
    return elements.elements_[a].centroid_.x() < elements.elements_[b].centroid_.x();
  });
  auto at = [&](Point q, const Element& like) -> long {
    auto it = std::lower_bound(by_x.begin(), by_x.end(), q.x() - tol, [&](std::size_t e, double x) {
      return elements.elements_[e].centroid_.x() < x;
    });
    for (; it != by_x.end() && elements.elements_[*it].centroid_.x() <= q.x() + tol; ++it)
      if (Geom::L2(elements.elements_[*it].centroid_ - q) <= tol && same_pose(elements.elements_[*it], like))
        return long(*it);
    return -1;
  };
  std::map<std::size_t, std::size_t> next;  // element -> its successor along t
  std::set<std::size_t> has_previous;
  for (std::size_t e : members) {
    const long n = at(elements.elements_[e].centroid_ + t, elements.elements_[e]);
    if (n < 0 || std::size_t(n) == e || has_previous.count(std::size_t(n))) continue;
    next[e] = std::size_t(n);
    has_previous.insert(std::size_t(n));
  }
  std::vector<std::vector<std::size_t>> rows;
  for (std::size_t e : members) {
    if (has_previous.count(e)) continue;
    std::vector<std::size_t> row{e};
    for (auto it = next.find(e); it != next.end() && row.size() <= members.size(); it = next.find(it->second))
      row.push_back(it->second);
    if (int(row.size()) >= options.min_elements_) rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

void arrange_lattice_rows(const std::vector<Pattern>& patterns, const Elements& elements,
                          const ArrangementOptions& options, std::vector<Arrangement>& arrangements) {
  for (const Pattern& p : patterns) {
    if (p.kind_ != PatternKind::kWallpaper || p.vectors_.empty() || p.elements_.size() < 2) continue;
    // One motif repeated (dots, a grid of flags): its rows are what a designer drew. A tile of
    // many classes (a Tiled Clones ornament) repeats as a whole; rows of each of its pieces
    // would bury it (hundreds on eastern-motive-P4G), and its chains stay as they are.
    const std::size_t motif = elements.elements_[p.elements_.front()].class_;
    if (!std::all_of(p.elements_.begin(), p.elements_.end(),
                     [&](std::size_t e) { return elements.elements_[e].class_ == motif; }))
      continue;
    // Rows along the shortest lattice vectors (t1, t2, t1 ± t2 within 5% of |t1|): the direction
    // that gives the fewest, longest rows, as a designer reads a grid of 6 × 5 as five rows of six.
    std::vector<Point> directions;
    const Point t1 = p.vectors_.front(), t2 = p.vectors_.size() > 1 ? p.vectors_[1] : t1;
    for (Point v : {t1, t2, t1 + t2, t1 - t2})
      if (Geom::L2(v) <= (1 + kRowTolerance) * Geom::L2(t1) && Geom::L2(v) > 0) directions.push_back(v);
    std::vector<std::vector<std::size_t>> rows;
    std::size_t in_rows = 0;
    for (Point t : directions) {
      std::vector<std::vector<std::size_t>> found = rows_along(t, p.elements_, elements, options);
      std::size_t covered = 0;
      for (const auto& r : found) covered += r.size();
      // The most elements in rows, then the fewest rows.
      if (covered > in_rows || (covered == in_rows && found.size() < rows.size())) {
        rows = std::move(found);
        in_rows = covered;
      }
    }
    if (rows.empty()) continue;
    // The rows replace the arrangements made of the pattern's elements alone.
    const std::set<std::size_t> in_pattern(p.elements_.begin(), p.elements_.end());
    arrangements.erase(std::remove_if(arrangements.begin(), arrangements.end(),
                                      [&](const Arrangement& a) {
                                        return std::all_of(a.elements_.begin(), a.elements_.end(),
                                                           [&](std::size_t e) { return in_pattern.count(e) > 0; });
                                      }),
                       arrangements.end());
    int next_id = arrangement_detail::next_arrangement_id(arrangements) - 1;
    for (const std::vector<std::size_t>& row : rows) {
      std::vector<arrangement_detail::Item> units;
      for (std::size_t e : row) units.push_back(arrangement_detail::element_item(elements, e));
      Arrangement a = arrangement_detail::build_arrangement(units, false, elements, options);
      a.id_ = "a" + std::to_string(++next_id);
      a.confidence_ = 1.0;  // every step is a verified lattice translation
      arrangements.push_back(std::move(a));
    }
  }
}

}  // namespace vecsym

namespace vecsym::arrangement_detail {

int next_arrangement_id(const std::vector<Arrangement>& arrangements) {
  int largest = 0;
  auto note = [&](const std::string& id) {
    if (id.size() > 1 && id[0] == 'a') largest = std::max(largest, std::atoi(id.c_str() + 1));
  };
  for (const Arrangement& a : arrangements) {
    note(a.id_);
    for (const std::string& m : a.merged_from_) note(m);
  }
  return largest + 1;
}

}  // namespace vecsym::arrangement_detail
