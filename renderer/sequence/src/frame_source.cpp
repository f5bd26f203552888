#include "pace/sequence/frame_source.h"

#include <unordered_map>

#include "pace/image/cryptomatte.h"
#include "pace/sequence/still_objects.h"
#include "pace/trace/material_mattes.h"

namespace pace::sequence {

FrameSource::FrameSource(const scene::Scene& scene, const scene::ScenePrototypes& prototypes, double shutter,
                         const image::AovSelection& aovs)
    : scene_(scene), prototypes_(prototypes), shutter_(shutter), aovs_(aovs), still_(still_objects(scene)) {
  if (!aovs.cryptomatte) return;
  // The manifest names every object that can be drawn, so it is the same on every frame.
  std::vector<std::string> names;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    object_ids_.push_back(image::cryptomatte_id(scene.objects[i].name));
    if (prototypes.object_prototype[i] != scene::ScenePrototypes::no_prototype) names.push_back(scene.objects[i].name);
  }
  attributes_ = image::cryptomatte_attributes(image::cryptomatte_object_layer, names);
  if (const std::vector<std::string> materials = trace::material_matte_names(prototypes.prototypes);
      !materials.empty()) {
    const auto material_attributes = image::cryptomatte_attributes(image::cryptomatte_material_layer, materials);
    attributes_.insert(attributes_.end(), material_attributes.begin(), material_attributes.end());
  }
}

FrameSource::Described FrameSource::describe(int frame) const {
  Described described;
  described.number = frame;
  described.description =
      scene::describe_frame(scene_, prototypes_, static_cast<double>(frame), shutter_, &described.objects);
  mark_still_instances(described.description, described.objects, still_);
  return described;
}

void FrameSource::advance(int frame) {
  if (following_ && following_->number == frame) {
    current_ = std::move(following_);
  } else {
    current_ = describe(frame);
  }
  following_.reset();
  passes_.next = nullptr;
  passes_.next_instance.clear();
  passes_.object_ids.clear();
  if (aovs_.cryptomatte) {
    for (const std::size_t object : current_->objects) passes_.object_ids.push_back(object_ids_[object]);
  }
  if (!aovs_.motion || frame >= scene_.frame_end) return;
  following_ = describe(frame + 1);
  std::unordered_map<std::size_t, int> instance_of_object;
  for (std::size_t j = 0; j < following_->objects.size(); ++j)
    instance_of_object.emplace(following_->objects[j], static_cast<int>(j));
  passes_.next = &following_->description;
  passes_.next_instance.assign(current_->objects.size(), -1);
  for (std::size_t i = 0; i < current_->objects.size(); ++i) {
    if (const auto found = instance_of_object.find(current_->objects[i]); found != instance_of_object.end())
      passes_.next_instance[i] = found->second;
  }
}

void FrameSource::set_flat_colors(const std::vector<glm::vec3>& per_object) {
  std::vector<glm::vec3>& colors = current_->description.flat_colors;
  colors.clear();
  for (const std::size_t object : current_->objects) colors.push_back(per_object.at(object));
}

void FrameSource::annotate(image::Image& image) const {
  // Assigned, not appended: the image may reuse a written frame's memory (FrameWriter::spare_image).
  image.aov_attributes = attributes_;
}

}  // namespace pace::sequence
