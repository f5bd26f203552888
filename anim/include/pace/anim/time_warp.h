#pragma once
// Retiming a motion by distance: given a trajectory x(τ) over the original time τ and a distance
// timing s(t), the warp w(t) = τ(s(t)) says which original time to show at time t so that the
// trajectory is travelled as the timing says (evenly, eased, by distance-time knots). τ(s) inverts
// anim's arc length s(τ) of the trajectory; a channel c(τ) retimed is c(w(t)), with the derivative
// c'(w(t)) · w'(t) by the chain rule, and w'(t) = dτ/ds · ds/dt.
//
// Times are in frames, distances in scene units. Pure math: the trajectory is given as functions,
// so any evaluator (a scene, a glTF node's world position, samples) can supply it.

#include <functional>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "pace/anim/arc_length.h"
#include "pace/anim/distance_timing.h"
#include "pace/anim/side.h"

namespace pace::anim {

// A trajectory x(τ) on [breaks.front(), breaks.back()].
struct Trajectory {
  std::function<glm::dvec3(double)> position;  // x(τ), world units
  std::function<glm::dvec3(double)> velocity;  // dx/dτ, world units per frame (either side at a break)
  // τ_0 < τ_1 < ... < τ_n (n ≥ 1): the interval and every time inside it where the velocity may
  // jump (keyframe times), measured as separate arc-length segments so that quadrature stays exact.
  std::vector<double> breaks;
};

// The trajectory through world positions sampled at increasing times (≥ 2 samples, not all at one
// point), as the Catmull-Rom curve with those times as parameters (one-sided at the ends): the
// way to warp motion known only by samples. Throws std::invalid_argument like Path::catmull_rom.
Trajectory trajectory_through_samples(std::vector<double> times, std::vector<glm::dvec3> positions);

class TimeWarp {
 public:
  // Measures the trajectory's arc length (ArcLengthTable over its breaks). The timing's interval
  // is the warp's: t outside it shows the trajectory's ends. A parametric timing gives τ linear in
  // t over the trajectory's interval. Throws std::invalid_argument for fewer than two breaks,
  // breaks that do not increase, a missing function, invalid options, or a trajectory that does
  // not move (length 0: nothing to retime).
  TimeWarp(Trajectory trajectory, DistanceTiming timing, ArcLengthOptions options = {});

  // w(t) = τ(s(t)), in [τ_0, τ_n].
  [[nodiscard]] double warp(double t) const noexcept;
  // w'(t) = dτ/ds(s(t)) · ds/dt (original frames per frame), the one-sided limit from `side` at a
  // kink of the timing. dτ/ds is the slope of the arc-length table's inverse (1/|x'(τ)| at its
  // nodes, limited near a standstill so it stays finite).
  [[nodiscard]] double warp_rate(double t, Side side) const noexcept;
  // s(t): distance along the trajectory at time t, in [0, length()].
  [[nodiscard]] double distance(double t) const noexcept;

  [[nodiscard]] double length() const noexcept { return table_.length(); }
  [[nodiscard]] double original_start() const noexcept { return table_.u_begin(); }
  [[nodiscard]] double original_end() const noexcept { return table_.u_end(); }
  [[nodiscard]] const DistanceTiming& timing() const noexcept { return timing_; }
  [[nodiscard]] const ArcLengthTable& arc_length() const noexcept { return table_; }
  [[nodiscard]] const Trajectory& trajectory() const noexcept { return trajectory_; }

 private:
  Trajectory trajectory_;
  DistanceTiming timing_;
  ArcLengthTable table_;
};

}  // namespace pace::anim
