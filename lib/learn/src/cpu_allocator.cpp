#include "auvnet/learn/cpu_allocator.h"

#include <c10/core/CPUAllocator.h>
#include <c10/core/impl/alloc_cpu.h>

#include <map>
#include <mutex>
#include <unordered_map>

namespace auvnet::learn {

namespace {

constexpr std::size_t kSmallest = std::size_t{1} << 20;  // below this, glibc's heap is fast already
constexpr std::size_t kGranule = std::size_t{1} << 16;    // sizes are rounded up to this
// Free blocks beyond this go back to the system: a size asked for once (a preview, a bigger
// shape) must not stay resident for the rest of the run.
constexpr std::size_t kCacheLimit = std::size_t{3} << 30;

class CachingCpuAllocator final : public c10::Allocator {
 public:
  c10::DataPtr allocate(std::size_t bytes) const override {
    if (bytes < kSmallest) {
      // Not cached, but through the same deleter: oneDNN frees with raw_deleter().
      void* block = c10::alloc_cpu(bytes);
      return {block, block, &free_small, c10::Device(c10::DeviceType::CPU)};
    }
    const std::size_t rounded = (bytes + kGranule - 1) / kGranule * kGranule;
    void* block = nullptr;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      const auto hit = free_.find(rounded);
      if (hit != free_.end()) {
        block = hit->second;
        free_.erase(hit);
        cached_ -= rounded;
      }
    }
    if (block == nullptr) block = c10::alloc_cpu(rounded);  // throws c10::Error when out of memory
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      sizes_[block] = rounded;
      in_use_ += rounded;
    }
    return {block, block, &give_back, c10::Device(c10::DeviceType::CPU)};
  }

  c10::DeleterFnPtr raw_deleter() const override { return &give_back; }

  static CachingCpuAllocator& instance() {
    // Never destroyed: tensors that outlive main() still return their blocks here.
    static auto* allocator = new CachingCpuAllocator();
    return *allocator;
  }

  CpuCacheStats stats() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return {cached_, in_use_};
  }

  void release() {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [size, block] : free_) c10::free_cpu(block);
    free_.clear();
    cached_ = 0;
  }

 private:
  CachingCpuAllocator() = default;

  static void free_small(void* block) { c10::free_cpu(block); }
  static void give_back(void* block) { instance().keep(block); }

  void keep(void* block) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = sizes_.find(block);
    if (it == sizes_.end()) {  // a small block that came back through raw_deleter()
      c10::free_cpu(block);
      return;
    }
    const std::size_t size = it->second;
    sizes_.erase(it);
    in_use_ -= size;
    if (cached_ + size > kCacheLimit) {
      c10::free_cpu(block);
      return;
    }
    free_.emplace(size, block);
    cached_ += size;
  }

  mutable std::mutex mutex_;
  mutable std::multimap<std::size_t, void*> free_;      // rounded size -> block
  mutable std::unordered_map<void*, std::size_t> sizes_;  // blocks handed out
  mutable std::size_t cached_ = 0, in_use_ = 0;
};

}  // namespace

void use_caching_cpu_allocator() {
  static std::once_flag once;
  // Priority 1 outranks the default allocator's 0, so a later default registration cannot undo it.
  std::call_once(once, [] { c10::SetCPUAllocator(&CachingCpuAllocator::instance(), 1); });
}

CpuCacheStats cpu_cache_stats() { return CachingCpuAllocator::instance().stats(); }

void release_cpu_cache() { CachingCpuAllocator::instance().release(); }

}  // namespace auvnet::learn
