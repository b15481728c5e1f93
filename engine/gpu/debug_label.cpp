#include "gpu/debug_label.h"

namespace penumbra {

void begin_label(const Device& device, VkCommandBuffer cmd, const char* name, std::array<float, 4> color) {
  if (!device.fn.cmd_begin_label) return;
  VkDebugUtilsLabelEXT label{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
  label.pLabelName = name;
  for (int i = 0; i < 4; ++i) label.color[i] = color[static_cast<size_t>(i)];
  device.fn.cmd_begin_label(cmd, &label);
}

void end_label(const Device& device, VkCommandBuffer cmd) {
  if (device.fn.cmd_end_label) device.fn.cmd_end_label(cmd);
}

void insert_label(const Device& device, VkCommandBuffer cmd, const char* name) {
  if (!device.fn.cmd_insert_label) return;
  VkDebugUtilsLabelEXT label{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
  label.pLabelName = name;
  device.fn.cmd_insert_label(cmd, &label);
}

void set_object_name(const Device& device, VkObjectType type, uint64_t handle, const char* name) {
  if (!device.fn.set_object_name || !handle) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name;
  (void)device.fn.set_object_name(device.device, &info);  // only fails when out of host memory; a name is optional
}

}  // namespace penumbra
