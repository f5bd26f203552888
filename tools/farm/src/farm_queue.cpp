#include "pace/farm/farm_queue.h"

#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/farm/slurm_queue.h"

namespace pace::farm {

const char* to_string(QueueState state) noexcept {
  switch (state) {
    case QueueState::pending: return "pending";
    case QueueState::running: return "running";
    case QueueState::completed: return "completed";
    case QueueState::failed: return "failed";
    case QueueState::cancelled: return "cancelled";
    case QueueState::unknown: break;
  }
  return "unknown";
}

std::unique_ptr<FarmQueue> make_farm_queue(const std::string& name) {
  // One line per scheduler pace can hand work to.
  if (name == "slurm") return std::make_unique<SlurmQueue>();
  throw base::InputError(fmt::format("scheduler \"{}\": expected slurm", name));
}

}  // namespace pace::farm
