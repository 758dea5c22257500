#include "engine/modules/module_slot.hpp"

#include "engine/staging.hpp"

namespace polis {

void ModuleSlot::replace(std::unique_ptr<RenderModule> content) {
  if (content_) waitStaging(gpu_.staging, flushStaging(gpu_.staging));
  content_ = std::move(content);
}

}  // namespace polis
