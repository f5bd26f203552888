#include "pace/trace/material_mattes.h"

#include <algorithm>

#include "pace/image/cryptomatte.h"

namespace pace::trace {

std::vector<std::string> material_matte_names(const std::vector<world::Prototype>& prototypes) {
  std::vector<std::string> names;
  for (const world::Prototype& prototype : prototypes)
    for (const world::Material& material : prototype.materials) names.push_back(material.name);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::vector<std::vector<float>> material_matte_ids(const std::vector<world::Prototype>& prototypes) {
  std::vector<std::vector<float>> ids(prototypes.size());
  for (std::size_t i = 0; i < prototypes.size(); ++i)
    for (const world::Material& material : prototypes[i].materials)
      ids[i].push_back(image::cryptomatte_id(material.name));
  return ids;
}

}  // namespace pace::trace
