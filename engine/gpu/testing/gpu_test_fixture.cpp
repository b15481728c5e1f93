#include "gpu/testing/gpu_test_fixture.h"

#include <cstdlib>
#include <cstring>
#include <string>

namespace penumbra {

bool sync_validation_requested() {
  const char* value = std::getenv("PENUMBRA_SYNC_VALIDATION");
  return value && std::strcmp(value, "1") == 0;
}

DeviceOptions GpuTest::device_options() const {
  DeviceOptions options;
  options.validate = true;
  options.sync_validation = sync_validation_requested();
  options.headless = true;
  return options;
}

void GpuTest::SetUp() {
  auto created = create_device(device_options());
  ASSERT_TRUE(created.ok()) << "create_device: " << created.error().message;
  device_ = std::move(created).value();
}

void GpuTest::TearDown() {
  if (!device_) return;
  destroy_device(*device_);  // leaks show up as errors at vkDestroyDevice
  const uint32_t errors = device_->validation_error_count();
  if (errors > 0) {
    std::string messages;
    for (const std::string& m : device_->validation_errors()) messages += "\n  " + m;
    ADD_FAILURE() << errors << " Vulkan validation error(s):" << messages;
  }
  device_.reset();
}

}  // namespace penumbra
