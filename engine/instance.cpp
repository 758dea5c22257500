#include "engine/instance.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "engine/vk_check.hpp"

namespace polis {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool layerAvailable(const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
  std::vector<VkLayerProperties> layers(count);
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
  for (const VkLayerProperties& layer : layers)
    if (std::strcmp(layer.layerName, name) == 0) return true;
  return false;
}

bool instanceExtensionAvailable(const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> extensions(count);
  VK_CHECK(vkEnumerateInstanceExtensionProperties(nullptr, &count, extensions.data()));
  for (const VkExtensionProperties& extension : extensions)
    if (std::strcmp(extension.extensionName, name) == 0) return true;
  return false;
}

// Driver (not validation) messages about valid input, matched narrowly so that everything else
// still counts:
// - Mesa 22.3's SPIR-V parser warns on `invariant gl_Position` (glslang decorates the
//   gl_PerVertex member). The warning comes from the type-level pass; the variable-level pass
//   applies the decoration, so invariance holds (the prepass/EQUAL image tests rely on it).
constexpr const char* kKnownDriverNoise[] = {
    "Decoration not allowed on struct members: SpvDecorationInvariant",
};

bool isKnownDriverNoise(VkDebugUtilsMessageTypeFlagsEXT types, const char* message) {
  if (types != VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT || !message) return false;
  for (const char* noise : kKnownDriverNoise)
    if (std::strstr(message, noise)) return true;
  return false;
}

VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                             VkDebugUtilsMessageTypeFlagsEXT types,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data,
                                             void* user_data) {
  if (isKnownDriverNoise(types, data->pMessage)) return VK_FALSE;
  const bool error = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  std::fprintf(stderr, "[vulkan %s] %s\n", error ? "error" : "warning",
               data->pMessage ? data->pMessage : "(no message)");
  if (user_data) static_cast<std::atomic<uint32_t>*>(user_data)->fetch_add(1);
  // VK_FALSE: the call that triggered the message proceeds as it would without the layer.
  return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(std::atomic<uint32_t>* message_count) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = debugCallback;
  info.pUserData = message_count;
  return info;
}

}  // namespace

bool validationWanted(bool requested) {
  const char* env = std::getenv("POLIS_VALIDATE");
  return requested || (env && std::strcmp(env, "1") == 0);
}

Instance createInstance(bool validate, std::atomic<uint32_t>* message_count,
                        const std::vector<std::string>& window_extensions) {
  uint32_t api_version = 0;
  VK_CHECK(vkEnumerateInstanceVersion(&api_version));
  ENGINE_REQUIRE(api_version >= VK_API_VERSION_1_3, "the Vulkan loader is older than 1.3");

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "polis";
  app.pEngineName = "polis";
  app.apiVersion = VK_API_VERSION_1_3;

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  // Chained into instance creation too, so messages from vkCreateInstance/vkDestroyInstance
  // (object leaks among them) are counted as well.
  VkDebugUtilsMessengerCreateInfoEXT messenger_info = messengerInfo(message_count);
  VkValidationFeatureEnableEXT enables[] = {
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  features.pNext = &messenger_info;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  if (validate) {
    if (!layerAvailable(kValidationLayer))
      ENGINE_FATAL(
          "validation requested but VK_LAYER_KHRONOS_validation is not installed "
          "(Debian: apt-get install vulkan-validationlayers)");
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    info.pNext = &features;
  }
  for (const std::string& name : window_extensions) {
    if (!instanceExtensionAvailable(name.c_str()))
      ENGINE_FATAL(("the window system needs instance extension " + name +
                    ", which the Vulkan loader does not offer")
                       .c_str());
    extensions.push_back(name.c_str());
  }
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();

  Instance result;
  result.validation = validate;
  VK_CHECK(vkCreateInstance(&info, nullptr, &result.instance));

  if (validate) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(result.instance, "vkCreateDebugUtilsMessengerEXT"));
    ENGINE_REQUIRE(create, "vkCreateDebugUtilsMessengerEXT missing although the extension is on");
    VK_CHECK(create(result.instance, &messenger_info, nullptr, &result.messenger));
  }
  return result;
}

void destroyInstance(Instance& instance) {
  if (instance.messenger) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance.instance, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance.instance, instance.messenger, nullptr);
  }
  if (instance.instance) vkDestroyInstance(instance.instance, nullptr);
  instance = {};
}

}  // namespace polis
