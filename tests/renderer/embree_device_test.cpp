#include "renderer/embree_device.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace hashire::render {
namespace {

TEST(EmbreeDevice, ErrorsBecomeExceptionsWithEmbreesMessage) {
  EmbreeDevice device;
  EXPECT_NO_THROW(device.throwIfError());
  // 100 is no geometry type (they are 0–52, 120, 121): Embree reports it through the callback.
  RTCGeometry g = rtcNewGeometry(device.handle(), static_cast<RTCGeometryType>(100));
  EXPECT_EQ(g, nullptr);
  try {
    device.throwIfError();
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "Embree: unknown error: invalid geometry type");
  }
  EXPECT_NO_THROW(device.throwIfError());  // reported once
}

}  // namespace
}  // namespace hashire::render
