#pragma once
// Per-frame options that belong to one render module, carried in FrameOptions::modules by
// type: the engine hands them on without knowing them, and the module reads its own (e.g.
// FacadeFrameOptions, engine/modules/facade_module.hpp). A type never set reads as T{}.
#include <memory>
#include <vector>

namespace polis {

class ModuleOptions {
 public:
  template <typename T>
  void set(const T& options) {
    for (Entry& e : entries_)
      if (e.key == key<T>()) {
        e.value = std::make_shared<const T>(options);
        return;
      }
    entries_.push_back({key<T>(), std::make_shared<const T>(options)});
  }

  template <typename T>
  const T& get() const {
    for (const Entry& e : entries_)
      if (e.key == key<T>()) return *static_cast<const T*>(e.value.get());
    static const T defaults{};
    return defaults;
  }

 private:
  // One address per type: a key without RTTI.
  template <typename T>
  static const void* key() {
    static const char tag = 0;
    return &tag;
  }
  struct Entry {
    const void* key;
    std::shared_ptr<const void> value;  // copies of FrameOptions share the values
  };
  std::vector<Entry> entries_;
};

}  // namespace polis
