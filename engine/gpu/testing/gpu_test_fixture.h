#pragma once
// GpuTest: each test gets a fresh headless lavapipe device under
// VK_LAYER_KHRONOS_validation (plus synchronization validation when
// PENUMBRA_SYNC_VALIDATION=1 or a subclass asks for it). TearDown destroys the
// device first -- so objects the test leaked are reported too -- and fails
// the test if the layer reported any error.
//
//   class MyTest : public penumbra::GpuTest {};
//   TEST_F(MyTest, Draws) { Buffer b = create_buffer(device(), ...); ...; destroy_buffer(device(), b); }
//
// Destroy what the test created before it returns. A test that provokes an
// error on purpose calls device().reset_validation_counts() afterwards.
#include <gtest/gtest.h>

#include <memory>

#include "gpu/device.h"

namespace penumbra {

// True when the environment asks for synchronization validation.
bool sync_validation_requested();

// True in AddressSanitizer builds, where LeakSanitizer checks at exit. Tests
// that leak on purpose, or that need synchronization validation -- whose
// Debian 12 layer (1.3.239) leaks its own command-buffer state -- skip there.
// (PENUMBRA_SYNC_VALIDATION=1 in such a build reports those layer leaks too;
// run it in a normal build.)
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kLeakSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kLeakSanitizer = true;
#else
inline constexpr bool kLeakSanitizer = false;
#endif
#else
inline constexpr bool kLeakSanitizer = false;
#endif

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  // Override to change the device, e.g. to force sync validation on.
  virtual DeviceOptions device_options() const;

  Device& device() { return *device_; }
  std::unique_ptr<Device> device_;
};

}  // namespace penumbra
