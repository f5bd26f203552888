#pragma once
// RAII ownership of Embree 3 handles, and the one device whose error callback turns Embree's
// diagnostics into exceptions. Only renderer sources include this (it pulls in Embree).

#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>

#include <embree3/rtcore.h>

namespace pace::trace {

// Owns one reference to an Embree handle (RTCDevice, RTCScene, RTCGeometry); move-only.
template <typename Handle, void (*release)(Handle)>
class EmbreeHandle {
 public:
  EmbreeHandle() noexcept = default;
  explicit EmbreeHandle(Handle handle) noexcept : handle_(handle) {}
  EmbreeHandle(EmbreeHandle&& other) noexcept : handle_(std::exchange(other.handle_, nullptr)) {}
  EmbreeHandle& operator=(EmbreeHandle&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, nullptr);
    }
    return *this;
  }
  EmbreeHandle(const EmbreeHandle&) = delete;
  EmbreeHandle& operator=(const EmbreeHandle&) = delete;
  ~EmbreeHandle() { reset(); }

  [[nodiscard]] Handle get() const noexcept { return handle_; }
  explicit operator bool() const noexcept { return handle_ != nullptr; }
  void reset() noexcept {
    if (handle_ != nullptr) release(std::exchange(handle_, nullptr));
  }

 private:
  Handle handle_ = nullptr;
};

using EmbreeScene = EmbreeHandle<RTCScene, rtcReleaseScene>;
using EmbreeGeometry = EmbreeHandle<RTCGeometry, rtcReleaseGeometry>;

// The Embree device. Its error callback, registered once at construction, records the latest
// message; check() turns a pending device error into std::runtime_error carrying that message.
class EmbreeDevice {
 public:
  // `config` is Embree's device configuration string ("" = defaults). Throws std::runtime_error
  // with Embree's message if the device cannot be created.
  explicit EmbreeDevice(const std::string& config = "");

  [[nodiscard]] RTCDevice get() const noexcept { return device_.get(); }

  // Throws std::runtime_error "<what>: <Embree's message>" if an Embree call on this device
  // failed since the last check; otherwise does nothing.
  void check(std::string_view what) const;

  // New handles, checked: throw std::runtime_error if Embree refuses.
  [[nodiscard]] EmbreeScene new_scene() const;
  [[nodiscard]] EmbreeGeometry new_geometry(RTCGeometryType type) const;

 private:
  struct ErrorLog {
    std::mutex mutex;
    std::string last_message;
  };
  static void record_error(void* log, RTCError code, const char* message);

  std::unique_ptr<ErrorLog> errors_;  // stable address: Embree keeps a pointer to it
  EmbreeHandle<RTCDevice, rtcReleaseDevice> device_;
};

}  // namespace pace::trace
