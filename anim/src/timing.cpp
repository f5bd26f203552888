#include "pace/anim/timing.h"

#include <stdexcept>

namespace pace::anim {

void TimingRegistry::set(std::string name, ParameterTiming timing) {
  if (name.empty()) {
    global_ = std::move(timing);
    return;
  }
  named_.insert_or_assign(std::move(name), std::move(timing));
}

bool TimingRegistry::remove(std::string_view name) {
  if (name.empty()) {
    global_ = ParameterTiming::identity();
    return true;
  }
  const auto found = named_.find(name);
  if (found == named_.end()) return false;
  named_.erase(found);
  return true;
}

bool TimingRegistry::contains(std::string_view name) const noexcept {
  return name.empty() || named_.find(name) != named_.end();
}

const ParameterTiming& TimingRegistry::find(std::string_view name) const {
  if (name.empty()) return global_;
  const auto found = named_.find(name);
  if (found == named_.end()) throw std::invalid_argument("unknown timing curve \"" + std::string(name) + "\"");
  return found->second;
}

const ParameterTiming& TimingRegistry::resolve(const TimingBinding& binding) const {
  if (binding.own) return *binding.own;
  return find(binding.shared_name);
}

std::vector<std::string> TimingRegistry::names() const {
  std::vector<std::string> result;
  result.reserve(named_.size());
  for (const auto& [name, timing] : named_) result.push_back(name);
  return result;
}

}  // namespace pace::anim
