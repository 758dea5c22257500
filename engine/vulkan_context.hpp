#pragma once
// The Vulkan core a renderer (or a test) stands on: instance, device, memory, staging ring.
// Created in that order, destroyed in reverse after the device is idle.
#include <atomic>
#include <cstdint>
#include <memory>

#include "engine/device.hpp"
#include "engine/instance.hpp"
#include "engine/memory.hpp"
#include "engine/renderer.hpp"
#include "engine/staging.hpp"

namespace polis {

struct VulkanContext {
  std::atomic<uint32_t> validation_messages{0};  // written by the debug messenger
  Instance instance;
  Device device;
  MemoryAllocator allocator;
  StagingRing staging;

  VulkanContext() = default;
  VulkanContext(const VulkanContext&) = delete;  // the messenger holds &validation_messages
  VulkanContext& operator=(const VulkanContext&) = delete;
  ~VulkanContext();
};

// Validation when options.validate or POLIS_VALIDATE=1. Aborts with a message on failure.
std::unique_ptr<VulkanContext> createVulkanContext(const DeviceOptions& options,
                                                   VkDeviceSize staging_size = kStagingRingSize,
                                                   VkDeviceSize staging_chunk = kStagingChunkSize);

}  // namespace polis
