#pragma once
// A registered module whose content is replaced whole (terrain, ground layers, trees, the flat
// ground, buildings, facades): Renderer::module<T>() creates it empty, T's own methods build
// the content module from the data given, and every hook goes to that content. Empty, it takes
// part in no pass, so a slot placed early (a facade shader set before any building) changes
// nothing.
#include <memory>

#include "engine/memory.hpp"
#include "engine/render_module.hpp"

namespace polis {

class ModuleSlot : public RenderModule {
 public:
  // `name` must be a string literal (kept by pointer): the slot's registration name.
  ModuleSlot(GpuContext& gpu, const char* name) : gpu_(gpu), name_(name) {}

  const char* name() const override { return name_; }
  uint32_t passes() const override { return content_ ? content_->passes() : 0; }
  void update() override {
    if (content_) content_->update();
  }
  void prepare(FrameContext& frame) override {
    if (content_) content_->prepare(frame);
  }
  void cull(FrameContext& frame) override { content_->cull(frame); }
  void declareUses(uint32_t pass, const FrameContext& frame, FrameUses& uses) const override {
    if (content_) content_->declareUses(pass, frame, uses);
  }
  void depth(PassContext& pass) override { content_->depth(pass); }
  void color(PassContext& pass) override { content_->color(pass); }
  void transparent(PassContext& pass) override { content_->transparent(pass); }
  void reportCulling(std::vector<CullCount>& counts) const override {
    if (content_) content_->reportCulling(counts);
  }
  void frameRequests(const FrameOptions& options, FrameRequests& requests) const override {
    if (content_) content_->frameRequests(options, requests);
  }
  void reportStatistics(const gpu::FrameCounters& counters, const FrameOptions& options,
                        std::vector<ModuleStatistic>& out) const override {
    if (content_) content_->reportStatistics(counters, options, out);
  }
  void afterColor(FrameContext& frame) override { content_->afterColor(frame); }
  void detail(PassContext& pass) override { content_->detail(pass); }

  bool empty() const { return content_ == nullptr; }

 protected:
  // Replaces the content (nullptr: empty). The old content's buffers may still be the
  // destination of staged copies: they go once those finished.
  void replace(std::unique_ptr<RenderModule> content);
  RenderModule* content() const { return content_.get(); }

  GpuContext& gpu_;

 private:
  const char* name_;
  std::unique_ptr<RenderModule> content_;
};

}  // namespace polis
