#pragma once
// Data-parallel training over processes (issue 20): c10d's Gloo process group (the engine
// torch.distributed runs on CPUs; a CUDA LibTorch could take NCCL through the same calls). Each
// rank trains its share of every step's shapes; their gradients are summed by all-reduce, so every
// rank takes the same Adam step and the parameters stay identical. LibTorch has no C++
// DistributedDataParallel, so the trainer calls these collectives itself.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <torch/torch.h>

namespace auvnet::learn {

struct ProcessGroupOptions {
  int rank = 0;
  int world_size = 1;
  std::string master_address = "127.0.0.1";  // where rank 0 listens (its TCP store)
  int master_port = 29500;
  std::chrono::seconds timeout{120};  // a collective or the start-up waiting longer fails
};

// The group torchrun describes in the environment (MASTER_ADDR, MASTER_PORT, WORLD_SIZE, RANK;
// LOCAL_RANK is not needed on CPUs), or nullopt when WORLD_SIZE is not set. Throws LearnError
// naming the variable when one is missing or not a number in range.
std::optional<ProcessGroupOptions> process_group_from_environment();

// "host:port" (the form of auv-fit --master) into options. Throws LearnError when malformed.
void parse_master(const std::string& text, ProcessGroupOptions& options);

// Throws LearnError unless 0 <= rank < world_size (and world_size >= 1).
void check_process_group(const ProcessGroupOptions& options);

class DataParallel {
 public:
  // Joins the group: rank 0 opens the TCP store at the master's port, every rank connects to it
  // and to each other; returns once all world_size ranks are there. Throws LearnError (with this
  // rank, the master and the cause) when they do not all arrive within the timeout.
  explicit DataParallel(const ProcessGroupOptions& options);
  ~DataParallel();
  DataParallel(const DataParallel&) = delete;
  DataParallel& operator=(const DataParallel&) = delete;

  int rank() const { return options_.rank; }
  int world_size() const { return options_.world_size; }

  // Every rank's tensors take rank 0's values, in place (parameters at the start and after a
  // resume, so the ranks cannot drift apart from differing files or seeds).
  void broadcast_from_first(const std::vector<torch::Tensor>& tensors);
  // Each tensor becomes the sum of its values over the ranks, in place. The tensors (same sizes
  // and types on every rank) travel as few flat buffers of at most `bucket_bytes` each, as DDP
  // buckets gradients: one all-reduce per bucket instead of one per tensor.
  void sum(const std::vector<torch::Tensor>& tensors, size_t bucket_bytes = 16u << 20);
  // Whether `flag` is true on any rank (a collective: every rank must call it).
  bool any(bool flag);

 private:
  struct Group;
  ProcessGroupOptions options_;
  std::unique_ptr<Group> group_;
};

}  // namespace auvnet::learn
