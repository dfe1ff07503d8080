// SVG path data text (path_writer.h).
#include "vecsym/path_writer.h"

#include <charconv>
#include <cmath>

#include <2geom/angle.h>
#include <2geom/path-sink.h>

namespace vecsym {
namespace {

/// A PathSink that writes each command as soon as it arrives, as lib2geom's SVGPathWriter does
/// when it does not optimise for length; the shorthand tests and the pen positions they compare
/// with follow that writer, so that the same curves give the same commands.
class PathDataSink final : public Geom::PathSink {
 public:
  PathDataSink(int precision, bool shorthands)
      : precision_(precision), epsilon_(std::pow(10.0, -precision)), shorthands_(shorthands) {}

  void moveTo(const Geom::Point& p) override {
    command('M', {p[Geom::X], p[Geom::Y]});
    current_ = start_ = quad_tangent_ = cubic_tangent_ = p;
  }
  void lineTo(const Geom::Point& p) override {
    const Geom::Point r = current_ - p;
    if (shorthands_ && Geom::are_near(p[Geom::X], current_[Geom::X], epsilon_) &&
        std::abs(r[Geom::X]) < std::abs(r[Geom::Y])) {
      command('V', {p[Geom::Y]});
      current_[Geom::Y] = p[Geom::Y];  // the pen keeps its x: no drift along near-vertical runs
    } else if (shorthands_ && Geom::are_near(p[Geom::Y], current_[Geom::Y], epsilon_) &&
               std::abs(r[Geom::Y]) < std::abs(r[Geom::X])) {
      command('H', {p[Geom::X]});
      current_[Geom::X] = p[Geom::X];
    } else {
      command('L', {p[Geom::X], p[Geom::Y]});
      current_ = p;
    }
    cubic_tangent_ = quad_tangent_ = current_;
  }
  void quadTo(const Geom::Point& c, const Geom::Point& p) override {
    if (shorthands_ && Geom::are_near(c, quad_tangent_, epsilon_))
      command('T', {p[Geom::X], p[Geom::Y]});
    else
      command('Q', {c[Geom::X], c[Geom::Y], p[Geom::X], p[Geom::Y]});
    current_ = cubic_tangent_ = p;
    quad_tangent_ = p + (p - c);
  }
  void curveTo(const Geom::Point& c0, const Geom::Point& c1, const Geom::Point& p) override {
    if (shorthands_ && Geom::are_near(c0, cubic_tangent_, epsilon_))
      command('S', {c1[Geom::X], c1[Geom::Y], p[Geom::X], p[Geom::Y]});
    else
      command('C', {c0[Geom::X], c0[Geom::Y], c1[Geom::X], c1[Geom::Y], p[Geom::X], p[Geom::Y]});
    current_ = quad_tangent_ = p;
    cubic_tangent_ = p + (p - c1);
  }
  void arcTo(double rx, double ry, double angle, bool large_arc, bool sweep, const Geom::Point& p) override {
    command('A', {rx, ry, Geom::deg_from_rad(angle), large_arc ? 1.0 : 0.0, sweep ? 1.0 : 0.0, p[Geom::X],
                  p[Geom::Y]});
    current_ = quad_tangent_ = cubic_tangent_ = p;
  }
  void closePath() override {
    out_ += " z";
    current_ = quad_tangent_ = cubic_tangent_ = start_;
  }
  void flush() override {}

  std::string take() { return std::move(out_); }

 private:
  void command(char letter, std::initializer_list<double> numbers) {
    if (!out_.empty()) out_ += ' ';
    out_ += letter;
    for (double v : numbers) {
      out_ += ' ';
      number(v);
    }
  }
  /// printf's %.{precision}g, which is what an ostream with that precision and no floatfield
  /// writes; std::to_chars is specified as printf in the C locale, so no locale can change it.
  void number(double v) {
    char buffer[64];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, precision_);
    if (error == std::errc()) out_.append(buffer, end);
  }

  int precision_;
  double epsilon_;
  bool shorthands_;
  std::string out_;
  Geom::Point current_, start_, quad_tangent_, cubic_tangent_;
};

}  // namespace

std::string write_path_data(const Geom::PathVector& paths, int precision, bool shorthands) {
  PathDataSink sink(precision, shorthands);
  sink.feed(paths);
  return sink.take();
}

}  // namespace vecsym
