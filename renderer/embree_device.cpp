#include "renderer/embree_device.h"

#include <mutex>
#include <stdexcept>
#include <string>

namespace hashire::render {

namespace {

const char* errorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "none";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "unrecognised error";
}

}  // namespace

// Embree calls the error function from inside its C API; an exception must not unwind through it, so
// the first message is kept and rethrown by throwIfError().
struct EmbreeDevice::ErrorRecord {
  std::mutex mutex;
  std::string message;

  static void record(void* user, RTCError code, const char* str) {
    auto* self = static_cast<ErrorRecord*>(user);
    std::lock_guard lock(self->mutex);
    if (self->message.empty()) self->message = std::string("Embree: ") + errorName(code) + ": " + (str ? str : "");
  }
};

EmbreeDevice::EmbreeDevice() : errors_(std::make_unique<ErrorRecord>()) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw std::runtime_error(std::string("Embree: cannot create device: ") + errorName(rtcGetDeviceError(nullptr)));
  rtcSetDeviceErrorFunction(device_, &ErrorRecord::record, errors_.get());
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

void EmbreeDevice::throwIfError() const {
  std::lock_guard lock(errors_->mutex);
  if (errors_->message.empty()) return;
  std::string message;
  std::swap(message, errors_->message);
  throw std::runtime_error(message);
}

}  // namespace hashire::render
