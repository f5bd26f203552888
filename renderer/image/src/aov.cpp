#include "pace/image/aov.h"

#include <fmt/core.h>

#include "pace/base/closest_match.h"
#include "pace/base/input_error.h"
#include "pace/image/cryptomatte.h"

namespace pace::image {

AovSelection parse_aov_list(const std::string& list) {
  AovSelection selection;
  const std::vector<std::string> known = {std::string(aov_depth_name), std::string(aov_normal_name),
                                          std::string(aov_motion_name), std::string(aov_cryptomatte_name)};
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = list.find(',', start);
    const std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    bool* chosen = name == aov_depth_name         ? &selection.depth
                   : name == aov_normal_name      ? &selection.normal
                   : name == aov_motion_name      ? &selection.motion
                   : name == aov_cryptomatte_name ? &selection.cryptomatte
                                                  : nullptr;
    if (chosen == nullptr) {
      const std::optional<std::string> match = base::closest_match(name, known);
      throw base::InputError(
          fmt::format("--aov \"{}\": unknown pass \"{}\"{} (expected depth, normal, motion or cryptomatte)", list, name,
                      match ? fmt::format(", did you mean \"{}\"?", *match) : ""));
    }
    if (*chosen) throw base::InputError(fmt::format("--aov \"{}\": pass \"{}\" named twice", list, name));
    *chosen = true;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return selection;
}

std::string format_aov_list(const AovSelection& selection) {
  std::string list;
  const auto add = [&](bool on, std::string_view name) {
    if (!on) return;
    if (!list.empty()) list += ',';
    list += name;
  };
  add(selection.depth, aov_depth_name);
  add(selection.normal, aov_normal_name);
  add(selection.motion, aov_motion_name);
  add(selection.cryptomatte, aov_cryptomatte_name);
  return list;
}

std::vector<std::string> aov_channel_names(const AovSelection& selection, bool material_layer) {
  std::vector<std::string> names;
  if (selection.depth) names.emplace_back("Z");
  if (selection.normal) names.insert(names.end(), {"N.X", "N.Y", "N.Z"});
  if (selection.motion) names.insert(names.end(), {"motion.X", "motion.Y"});
  if (selection.cryptomatte) {
    const std::vector<std::string> crypto = cryptomatte_channel_names(cryptomatte_object_layer);
    names.insert(names.end(), crypto.begin(), crypto.end());
    if (material_layer) {
      const std::vector<std::string> materials = cryptomatte_channel_names(cryptomatte_material_layer);
      names.insert(names.end(), materials.begin(), materials.end());
    }
  }
  return names;
}

}  // namespace pace::image
