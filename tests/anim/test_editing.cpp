// Editing: local control (returned ranges and untouched values), exact knot insertion, breaking
// and unifying slopes, removal, moves, and validation of every edit.
#include <catch2/catch.hpp>

#include <limits>
#include <random>
#include <string>
#include <vector>

#include "error_message.h"
#include "pace/anim/curve.h"

using namespace pace::anim;
using pace::test::message_of;

namespace {

Curve wavy_curve(SlopeRule rule = SlopeRule::catmull_rom, std::size_t n = 12) {
  std::vector<double> times, values;
  for (std::size_t i = 0; i < n; ++i) {
    times.push_back(0.75 * static_cast<double>(i) + 0.25 * static_cast<double>(i % 2));
    values.push_back(std::sin(static_cast<double>(i)) * 3.0 + 0.1 * static_cast<double>(i));
  }
  return Curve::from_values(times, values, rule);
}

// Dense samples of every segment, to compare curves segment by segment.
std::vector<std::vector<double>> samples_per_segment(const Curve& curve) {
  std::vector<std::vector<double>> result(curve.segment_count());
  for (std::size_t s = 0; s < curve.segment_count(); ++s) {
    const double t0 = curve.knots()[s].time;
    const double t1 = curve.knots()[s + 1].time;
    for (int j = 0; j <= 16; ++j) result[s].push_back(curve.value(t0 + (t1 - t0) * j / 16.0));
  }
  return result;
}

// Segments whose samples differ between two curves with the same knot count.
std::vector<std::size_t> changed_segments(const Curve& before, const Curve& after) {
  const auto a = samples_per_segment(before);
  const auto b = samples_per_segment(after);
  std::vector<std::size_t> changed;
  for (std::size_t s = 0; s < a.size(); ++s)
    if (a[s] != b[s]) changed.push_back(s);
  return changed;
}

void check_range_is_exactly(SegmentRange range, const std::vector<std::size_t>& changed) {
  REQUIRE_FALSE(changed.empty());
  CHECK(range.first == changed.front());
  CHECK(range.last == changed.back());
  CHECK(changed.size() == range.last - range.first + 1);  // contiguous
}

}  // namespace

TEST_CASE("setting a value changes only the segments the returned range names", "[editing]") {
  // Catmull-Rom and monotone read knots i - 1 .. i + 1, so knot k reaches segments k - 2 .. k + 1.
  const struct {
    SlopeRule rule;
    std::size_t knot;
    std::size_t first, last;
  } table[] = {
      {SlopeRule::catmull_rom, 5, 3, 6},
      {SlopeRule::catmull_rom, 0, 0, 1},
      {SlopeRule::catmull_rom, 1, 0, 2},
      {SlopeRule::catmull_rom, 11, 9, 10},
      // Knot 5 is a minimum before and after: its monotone slope stays 0.
      {SlopeRule::monotone, 6, 5, 7},
      // Linear slopes read one neighbour per side; flat slopes do not depend on neighbours.
      {SlopeRule::linear, 4, 3, 4},
      {SlopeRule::flat, 5, 4, 5},
  };
  for (const auto& row : table) {
    INFO("knot " << row.knot);
    const Curve before = wavy_curve(row.rule);
    Curve after = before;
    const SegmentRange range = after.set_value(row.knot, before.knots()[row.knot].value + 2.5);
    CHECK(range.first == row.first);
    CHECK(range.last == row.last);
    check_range_is_exactly(range, changed_segments(before, after));
  }
}

TEST_CASE("a user slope is kept when a neighbour moves", "[editing]") {
  Curve curve = wavy_curve();
  curve.set_slope(4, 1.25);
  const SegmentRange range = curve.set_value(5, 10.0);
  CHECK(curve.knots()[4].in_slope == 1.25);
  CHECK(curve.knots()[4].out_slope == 1.25);
  CHECK(range.first == 4);  // knot 4's in-side segment 3 is untouched
  CHECK(range.last == 6);
}

TEST_CASE("slope edits change only the segments beside the knot", "[editing]") {
  const Curve before = wavy_curve();
  const struct {
    const char* name;
    SegmentRange (*edit)(Curve&);
    std::size_t first, last;
  } table[] = {
      {"in", [](Curve& c) { return c.set_in_slope(6, 4.0); }, 5, 5},
      {"out", [](Curve& c) { return c.set_out_slope(6, 4.0); }, 6, 6},
      {"both", [](Curve& c) { return c.set_slope(6, 4.0); }, 5, 6},
      {"pair", [](Curve& c) { return c.set_slopes(6, -1.0, 4.0); }, 5, 6},
      {"rule", [](Curve& c) { return c.set_rule(6, SlopeRule::flat); }, 5, 6},
  };
  for (const auto& row : table) {
    INFO(row.name);
    Curve after = before;
    const SegmentRange range = row.edit(after);
    CHECK(range.first == row.first);
    CHECK(range.last == row.last);
    check_range_is_exactly(range, changed_segments(before, after));
  }
}

TEST_CASE("setting one side's slope breaks the knot, unify restores C1", "[editing]") {
  Curve curve = wavy_curve();
  const std::size_t k = 5;
  const double t = curve.knots()[k].time;
  const double original = curve.knots()[k].out_slope;
  curve.set_out_slope(k, original + 3.0);
  CHECK(curve.knots()[k].broken);
  CHECK(curve.evaluate_segment(k, t).slope - curve.evaluate_segment(k - 1, t).slope == Approx(3.0));

  const SegmentRange range = curve.unify_slopes(k);
  CHECK_FALSE(curve.knots()[k].broken);
  CHECK(curve.knots()[k].in_slope == Approx(original + 1.5));  // the average wins
  CHECK(range.first == k - 1);
  CHECK(range.last == k);
  CHECK(curve.evaluate_segment(k - 1, t).slope == Approx(curve.evaluate_segment(k, t).slope).margin(1e-12));
}

TEST_CASE("break_slopes keeps the shape and frees the two sides", "[editing]") {
  const Curve before = wavy_curve();
  Curve curve = before;
  CHECK(curve.break_slopes(3).empty());
  CHECK(changed_segments(before, curve).empty());
  CHECK(curve.knots()[3].broken);
  CHECK(curve.knots()[3].rule == SlopeRule::user);
  curve.set_in_slope(3, -2.0);
  CHECK(curve.knots()[3].out_slope == before.knots()[3].out_slope);
}

TEST_CASE("unify at the ends keeps the slope that shapes the segment", "[editing]") {
  Curve curve = wavy_curve();
  curve.set_slopes(0, 7.0, 1.0);
  curve.unify_slopes(0);
  CHECK(curve.knots()[0].in_slope == 1.0);
  const std::size_t last = curve.size() - 1;
  curve.set_slopes(last, -3.0, 9.0);
  curve.unify_slopes(last);
  CHECK(curve.knots()[last].out_slope == -3.0);
  CHECK(curve.unify_slopes(4).empty());  // not broken: nothing to do
}

TEST_CASE("inserting a knot leaves the curve unchanged", "[editing][insert]") {
  for (SlopeRule rule : {SlopeRule::catmull_rom, SlopeRule::monotone, SlopeRule::linear}) {
    for (Interpolation interpolation : {Interpolation::hermite, Interpolation::linear, Interpolation::step}) {
      std::vector<double> times, values;
      for (int i = 0; i < 9; ++i) {
        times.push_back(i * 1.3 + (i % 3) * 0.4);
        values.push_back(std::cos(i * 0.9) * 5.0);
      }
      const Curve before = Curve::from_values(times, values, rule, interpolation);
      Curve after = before;
      std::mt19937 random(static_cast<unsigned>(rule) * 10 + static_cast<unsigned>(interpolation));
      std::uniform_real_distribution<double> where(before.start_time(), before.end_time());
      for (int insertion = 0; insertion < 5; ++insertion) {
        const double t = where(random);
        const std::size_t index = after.insert_knot(t);
        CHECK(after.knots()[index].time == t);
      }
      CHECK(after.size() == before.size() + 5);
      double worst_value = 0.0, worst_slope = 0.0;
      for (int i = 0; i <= 1000; ++i) {
        const double t = before.start_time() + (before.end_time() - before.start_time()) * i / 1000.0;
        worst_value = std::max(worst_value, std::abs(after.value(t) - before.value(t)));
        worst_slope = std::max(worst_slope, std::abs(after.evaluate(t).slope - before.evaluate(t).slope));
      }
      CHECK(worst_value <= 1e-12);
      CHECK(worst_slope <= 1e-10);
      // Both sides of an inserted hermite knot share the slope: still C1 there.
      for (std::size_t i = 1; i + 1 < after.size(); ++i)
        if (!after.knots()[i].broken && interpolation == Interpolation::hermite)
          CHECK(after.evaluate_segment(i - 1, after.knots()[i].time).slope ==
                Approx(after.evaluate_segment(i, after.knots()[i].time).slope).margin(1e-9));
    }
  }
}

TEST_CASE("insert_knot rejects times outside the curve or on a knot", "[editing][insert]") {
  Curve curve = wavy_curve();
  CHECK_THROWS_AS(curve.insert_knot(curve.start_time()), std::invalid_argument);
  CHECK_THROWS_AS(curve.insert_knot(curve.end_time() + 1.0), std::invalid_argument);
  CHECK_THROWS_AS(curve.insert_knot(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  CHECK(message_of([&] { curve.insert_knot(curve.knots()[3].time); }) == "insert_knot: knot 3 is already at time 2.5");
}

TEST_CASE("removing a knot re-applies the neighbours' rules", "[editing]") {
  const Curve full = wavy_curve();
  Curve removed = full;
  const SegmentRange range = removed.remove_knot(5);
  CHECK(removed.size() == full.size() - 1);
  CHECK(range.first == 3);
  CHECK(range.last == 5);
  // The result equals a curve built without that knot.
  std::vector<double> times, values;
  for (std::size_t i = 0; i < full.size(); ++i)
    if (i != 5) {
      times.push_back(full.knots()[i].time);
      values.push_back(full.knots()[i].value);
    }
  const Curve rebuilt = Curve::from_values(times, values);
  for (double t = full.start_time(); t <= full.end_time(); t += 0.01)
    CHECK(removed.value(t) == Approx(rebuilt.value(t)).margin(1e-14));
  // Segments outside the range are the old ones: old segment 7 is new segment 6.
  CHECK(removed.value(0.5 * (removed.knots()[6].time + removed.knots()[7].time)) ==
        full.value(0.5 * (full.knots()[7].time + full.knots()[8].time)));
}

TEST_CASE("the only knot cannot be removed", "[editing]") {
  Curve curve(std::vector<Knot>{{0.0, 1.0}});
  CHECK(message_of([&] { curve.remove_knot(0); }) == "knot 0 is the only knot and cannot be removed");
}

TEST_CASE("moving a knot keeps its index and may not pass a neighbour", "[editing]") {
  Curve curve = wavy_curve();  // times 0, 1, 1.5, 2.5, 3, 4, ...
  CHECK(curve.move_knot(3, 2.75) == 3);
  CHECK(curve.knots()[3].time == 2.75);
  CHECK(curve.value(2.75) == curve.knots()[3].value);
  CHECK(message_of([&] { curve.move_knot(3, 3.5); }) == "knot 3: new time 3.5 is not before knot 4's time 3");
  CHECK(message_of([&] { curve.move_knot(3, 1.5); }) == "knot 3: new time 1.5 is not after knot 2's time 1.5");
  CHECK(curve.knots()[3].time == 2.75);  // a rejected edit changes nothing
}

TEST_CASE("edits validate before changing anything", "[editing][validation]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Curve original = wavy_curve();
  Curve curve = original;
  CHECK(message_of([&] { curve.set_value(2, nan); }) == "knot 2: value nan is not finite");
  CHECK(message_of([&] { curve.set_in_slope(4, nan); }) == "knot 4: in_slope nan is not finite");
  CHECK(message_of([&] { curve.set_value(40, 1.0); }) == "knot 40 does not exist: the curve has 12 knots");
  CHECK(message_of([&] { curve.set_rule(1, static_cast<SlopeRule>(42)); }) == "knot 1: unknown slope rule 42");
  CHECK_THROWS_AS(curve.set_slopes(3, 1.0, std::numeric_limits<double>::infinity()), std::invalid_argument);
  CHECK_THROWS_AS(curve.move_knot(3, nan), std::invalid_argument);
  CHECK(changed_segments(original, curve).empty());
}
