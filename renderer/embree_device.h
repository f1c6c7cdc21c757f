#pragma once
// One Embree device per process (or per sweep), with an error callback that turns Embree's errors into
// exceptions carrying its message, so that a bad buffer or an out-of-memory never passes silently.

#include <memory>

#include <embree3/rtcore.h>

namespace hashire::render {

class EmbreeDevice {
 public:
  EmbreeDevice();
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice handle() const { return device_; }

  // Throws std::runtime_error if Embree recorded an error since the last call (the callback cannot
  // throw through Embree's C frames, so it records and we rethrow at the next API boundary).
  void throwIfError() const;

 private:
  struct ErrorRecord;
  std::unique_ptr<ErrorRecord> errors_;  // owned here so that each device reports its own errors
  RTCDevice device_ = nullptr;
};

}  // namespace hashire::render
