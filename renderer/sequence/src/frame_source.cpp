#include "frame_source.h"

#include <unordered_map>
#include <utility>

namespace pace::sequence {

FrameSource::FrameSource(const scene::Scene& scene, const scene::ScenePrototypes& prototypes, double shutter,
                         bool with_next)
    : scene_(scene), prototypes_(prototypes), shutter_(shutter), with_next_(with_next) {}

FrameSource::Described FrameSource::describe(int frame) const {
  Described described;
  described.number = frame;
  described.description =
      scene::describe_frame(scene_, prototypes_, static_cast<double>(frame), shutter_, &described.objects);
  return described;
}

void FrameSource::advance(int frame) {
  if (following_ && following_->number == frame) {
    current_ = std::move(following_);
  } else {
    current_ = describe(frame);
  }
  following_.reset();
  if (!with_next_ || frame >= scene_.frame_end) return;
  following_ = describe(frame + 1);
  std::unordered_map<std::size_t, int> instance_of_object;
  for (std::size_t j = 0; j < following_->objects.size(); ++j)
    instance_of_object.emplace(following_->objects[j], static_cast<int>(j));
  next_.frame = &following_->description;
  next_.instance.assign(current_->objects.size(), -1);
  for (std::size_t i = 0; i < current_->objects.size(); ++i) {
    if (const auto found = instance_of_object.find(current_->objects[i]); found != instance_of_object.end())
      next_.instance[i] = found->second;
  }
}

}  // namespace pace::sequence
