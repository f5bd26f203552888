#include "pace/export/retime_timing.h"

#include <stdexcept>

#include <fmt/format.h>

#include "pace/base/closest_match.h"
#include "pace/base/input_error.h"

namespace pace::exporter {
namespace {

using Kind = anim::DistanceTimingKind;

std::string word_of(Kind kind) { return std::string(anim::distance_timing_kind_name(kind)); }

const std::string& one_of(const std::string& argument, const std::string& word,
                          const std::vector<std::string>& choices) {
  for (const std::string& choice : choices)
    if (word == choice) return choice;
  throw base::InputError(base::unknown_value_message(argument, word, choices));
}

}  // namespace

const std::vector<std::string>& retime_timing_type_words() {
  // The two eases are one type, ease-in-out, with an ease word (docs/scene-format.md, "timing").
  static const std::vector<std::string> words(anim::timing_type_names.begin(), anim::timing_type_names.end());
  return words;
}

const std::vector<std::string>& retime_ease_words() {
  static const std::vector<std::string> words(anim::ease_names.begin(), anim::ease_names.end());
  return words;
}

RetimeTiming retime_timing_from(const RetimeTimingWords& words, const RetimeTimingArguments& arguments) {
  RetimeTiming timing;
  const std::string& type = one_of(arguments.timing, words.type, retime_timing_type_words());
  if (type == word_of(Kind::distance_curve)) {
    if (!words.knots) {
      throw base::InputError(fmt::format("{} {}: expected {}", arguments.timing, type, arguments.knots_example));
    }
    timing.kind = Kind::distance_curve;
    timing.knots = *words.knots;
  } else if (words.knots) {
    throw base::InputError(
        fmt::format("{} {}: only {} takes knots", arguments.timing, type, word_of(Kind::distance_curve)));
  } else if (type == word_of(Kind::parametric)) {
    timing.kind = Kind::parametric;
  } else if (type == anim::ease_in_out_name) {
    const std::string ease =
        words.ease ? one_of(arguments.ease, *words.ease, retime_ease_words()) : word_of(Kind::sine_ease);
    timing.kind = ease == word_of(Kind::acceleration_ease) ? Kind::acceleration_ease : Kind::sine_ease;
  }
  if (words.ease && type != anim::ease_in_out_name) {
    throw base::InputError(fmt::format("{}: only for {} {}", arguments.ease, arguments.timing, anim::ease_in_out_name));
  }
  if ((words.ease_in || words.ease_out) && timing.kind != Kind::acceleration_ease) {
    throw base::InputError(fmt::format("{}/{}: only for {} {} {} {}", arguments.ease_in, arguments.ease_out,
                                       arguments.timing, anim::ease_in_out_name, arguments.ease,
                                       word_of(Kind::acceleration_ease)));
  }
  timing.ease_in = words.ease_in.value_or(timing.ease_in);
  timing.ease_out = words.ease_out.value_or(timing.ease_out);
  for (const auto& [name, value] :
       {std::pair{&arguments.ease_in, timing.ease_in}, std::pair{&arguments.ease_out, timing.ease_out}}) {
    if (!(value >= 0 && value <= 1))
      throw base::InputError(fmt::format("{}: {}: expected a fraction from 0 to 1", *name, value));
  }
  if (timing.ease_in + timing.ease_out > 1) {
    throw base::InputError(fmt::format("{}/{}: expected ease-in + ease-out ≤ 1 (fractions of the frames), got {} + {}",
                                       arguments.ease_in, arguments.ease_out, timing.ease_in, timing.ease_out));
  }
  return timing;
}

anim::DistanceTiming retime_timing_over(const RetimeTiming& timing, anim::FrameInterval frames) {
  switch (timing.kind) {
    case Kind::sine_ease: return anim::DistanceTiming::sine_ease(frames);
    case Kind::acceleration_ease:
      return anim::DistanceTiming::acceleration_ease(frames, timing.ease_in, 1 - timing.ease_out);
    case Kind::distance_curve:
      if (timing.knots.size() < 2 || timing.knots.front().time != frames.start ||
          timing.knots.back().time != frames.end) {
        throw std::invalid_argument(fmt::format(
            "distance-time: the knots must start at frame {} and end at frame {} (the frames retimed), got {} "
            "knot(s) from {} to {}",
            frames.start, frames.end, timing.knots.size(), timing.knots.empty() ? 0.0 : timing.knots.front().time,
            timing.knots.empty() ? 0.0 : timing.knots.back().time));
      }
      return anim::DistanceTiming::distance_curve(timing.knots);
    case Kind::parametric: return anim::DistanceTiming::parametric(frames);
    case Kind::constant_speed: break;
  }
  return anim::DistanceTiming::constant_speed(frames);
}

RetimeScope retime_scope_from(std::string_view word, std::string_view argument) {
  const std::vector<std::string> scopes{std::string(retime_scope_name(RetimeScope::node)),
                                        std::string(retime_scope_name(RetimeScope::animation))};
  const std::optional<RetimeScope> scope = retime_scope_named(word);
  if (!scope || *scope == RetimeScope::unspecified)
    throw base::InputError(base::unknown_value_message(argument, word, scopes));
  return *scope;
}

}  // namespace pace::exporter
