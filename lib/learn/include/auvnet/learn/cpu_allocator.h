#pragma once
// A caching allocator for LibTorch's CPU tensors. A training step allocates and frees the same
// large activations (64 MiB each at the reference sizes) every time; glibc serves blocks that
// large with mmap, so every allocation page-faults its memory in afresh, which costs more than
// the elementwise operation that fills it. Blocks of at least 1 MiB freed by a tensor are kept
// and handed out again for a request of the same rounded size; smaller ones go to LibTorch's
// default allocator.
#include <cstddef>

namespace auvnet::learn {

// Makes the caching allocator the CPU allocator of the process (once; later calls do nothing).
// Tensors made before keep their own deleter, so this is safe at any time.
void use_caching_cpu_allocator();

// Bytes held in the cache (free blocks kept for reuse), and handed out and not yet returned.
struct CpuCacheStats {
  std::size_t cached = 0, in_use = 0;
};
CpuCacheStats cpu_cache_stats();

// Gives every cached block back to the system.
void release_cpu_cache();

}  // namespace auvnet::learn
