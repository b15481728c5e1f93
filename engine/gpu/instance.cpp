// Instance creation: layers, extensions and the validation messenger.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/log.h"
#include "gpu/device_setup.h"
#include "gpu/driver_pinning.h"
#include "gpu/vk_check.h"

namespace penumbra::detail {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr size_t kKeptErrorMessages = 16;

bool has_layer(const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
  std::vector<VkLayerProperties> layers(count);
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

bool has_instance_extension(const char* layer, const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceExtensionProperties(layer, &count, nullptr));
  std::vector<VkExtensionProperties> extensions(count);
  VK_CHECK(vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data()));
  return std::any_of(extensions.begin(), extensions.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                                const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* log = static_cast<ValidationLog*>(user);
  const char* message = data && data->pMessage ? data->pMessage : "(no message)";
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    log->errors.fetch_add(1);
    PENUMBRA_ERROR("vulkan: %s", message);
    std::lock_guard lock(log->mutex);
    if (log->first_errors.size() < kKeptErrorMessages) log->first_errors.emplace_back(message);
  } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    log->warnings.fetch_add(1);
    PENUMBRA_WARN("vulkan: %s", message);
  }
  return VK_FALSE;  // never abort the call: the test decides what an error means
}

VkDebugUtilsMessengerCreateInfoEXT messenger_info(ValidationLog* log) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = on_debug_message;
  info.pUserData = log;
  return info;
}

template <class Fn>
Fn instance_function(VkInstance instance, const char* name) {
  return reinterpret_cast<Fn>(vkGetInstanceProcAddr(instance, name));
}

}  // namespace

Status create_instance(Device& device, const DeviceOptions& options) {
  const bool validate = options.validate || options.sync_validation;
  pin_vulkan_driver_libraries();

  uint32_t api_version = 0;
  VK_CHECK(vkEnumerateInstanceVersion(&api_version));
  if (api_version < VK_API_VERSION_1_3)
    return Error{"the Vulkan loader supports version " + std::to_string(VK_API_VERSION_MAJOR(api_version)) + "." +
                 std::to_string(VK_API_VERSION_MINOR(api_version)) + "; Penumbra needs Vulkan 1.3"};

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  if (options.window) {
    uint32_t count = 0;
    const char** glfw_extensions = glfwGetRequiredInstanceExtensions(&count);
    if (!glfw_extensions) return Error{"GLFW reports no Vulkan surface support on this window system"};
    extensions.assign(glfw_extensions, glfw_extensions + count);
  }
  if (validate) {
    if (!has_layer(kValidationLayer))
      return Error{std::string(kValidationLayer) +
                   " is not installed (Debian package vulkan-validationlayers); run without validation or install it"};
    layers.push_back(kValidationLayer);
  }
  // Labels and object names help any capture tool, so take debug utils whenever it exists.
  device.extensions.debug_utils = has_instance_extension(nullptr, VK_EXT_DEBUG_UTILS_EXTENSION_NAME) ||
                                  (validate && has_instance_extension(kValidationLayer, VK_EXT_DEBUG_UTILS_EXTENSION_NAME));
  if (device.extensions.debug_utils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (validate && !device.extensions.debug_utils)
    return Error{"validation needs VK_EXT_debug_utils to report messages, and this loader lacks it"};

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "Penumbra";
  app.pEngineName = "Penumbra";
  app.apiVersion = VK_API_VERSION_1_3;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();

  // Chained at creation the messenger also sees vkCreateInstance and
  // vkDestroyInstance, which the persistent one below cannot.
  VkDebugUtilsMessengerCreateInfoEXT creation_messenger = messenger_info(&device.validation);
  VkValidationFeatureEnableEXT sync_feature = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT validation_features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  if (validate) {
    info.pNext = &creation_messenger;
    if (options.sync_validation) {
      if (!has_instance_extension(kValidationLayer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME))
        return Error{"synchronization validation needs VK_EXT_validation_features, which this validation layer lacks"};
      extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
      validation_features.enabledValidationFeatureCount = 1;
      validation_features.pEnabledValidationFeatures = &sync_feature;
      creation_messenger.pNext = &validation_features;
    }
  }
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VK_CHECK_RESULT(vkCreateInstance(&info, nullptr, &device.instance));
  device.validation_enabled = validate;
  device.sync_validation_enabled = options.sync_validation;

  if (device.extensions.debug_utils) {
    auto& fn = device.fn;
    fn.cmd_begin_label = instance_function<PFN_vkCmdBeginDebugUtilsLabelEXT>(device.instance, "vkCmdBeginDebugUtilsLabelEXT");
    fn.cmd_end_label = instance_function<PFN_vkCmdEndDebugUtilsLabelEXT>(device.instance, "vkCmdEndDebugUtilsLabelEXT");
    fn.cmd_insert_label = instance_function<PFN_vkCmdInsertDebugUtilsLabelEXT>(device.instance, "vkCmdInsertDebugUtilsLabelEXT");
    fn.set_object_name = instance_function<PFN_vkSetDebugUtilsObjectNameEXT>(device.instance, "vkSetDebugUtilsObjectNameEXT");
  }
  if (validate) {
    auto create = instance_function<PFN_vkCreateDebugUtilsMessengerEXT>(device.instance, "vkCreateDebugUtilsMessengerEXT");
    if (!create) return Error{"vkCreateDebugUtilsMessengerEXT is missing although VK_EXT_debug_utils is enabled"};
    VkDebugUtilsMessengerCreateInfoEXT persistent = messenger_info(&device.validation);
    VK_CHECK(create(device.instance, &persistent, nullptr, &device.messenger));
  }
  return Ok{};
}

}  // namespace penumbra::detail
