#include "embree_device.h"

#include <stdexcept>

#include <fmt/core.h>

namespace pace::trace {
namespace {

const char* error_name(RTCError code) noexcept {
  switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "unrecognised error code";
}

}  // namespace

void EmbreeDevice::record_error(void* log, RTCError code, const char* message) {
  // Called by Embree from any thread; it cannot throw through C code, so remember the message
  // for the next check().
  auto* errors = static_cast<ErrorLog*>(log);
  const std::lock_guard lock(errors->mutex);
  errors->last_message = fmt::format("{} ({})", message != nullptr ? message : "", error_name(code));
}

EmbreeDevice::EmbreeDevice(const std::string& config) : errors_(std::make_unique<ErrorLog>()) {
  RTCDevice device = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (device == nullptr) {
    // No device to register a callback on: the error is reported per thread with a null device.
    throw std::runtime_error(fmt::format("Embree device creation failed: {}", error_name(rtcGetDeviceError(nullptr))));
  }
  device_ = EmbreeHandle<RTCDevice, rtcReleaseDevice>(device);
  rtcSetDeviceErrorFunction(device, &EmbreeDevice::record_error, errors_.get());
}

void EmbreeDevice::check(std::string_view what) const {
  const RTCError code = rtcGetDeviceError(device_.get());
  if (code == RTC_ERROR_NONE) return;
  std::string message;
  {
    const std::lock_guard lock(errors_->mutex);
    message = std::exchange(errors_->last_message, std::string());
  }
  if (message.empty()) message = error_name(code);
  throw std::runtime_error(fmt::format("{}: Embree: {}", what, message));
}

EmbreeScene EmbreeDevice::new_scene() const {
  EmbreeScene scene(rtcNewScene(device_.get()));
  check("creating an Embree scene");
  return scene;
}

EmbreeGeometry EmbreeDevice::new_geometry(RTCGeometryType type) const {
  EmbreeGeometry geometry(rtcNewGeometry(device_.get(), type));
  check("creating an Embree geometry");
  return geometry;
}

}  // namespace pace::trace
