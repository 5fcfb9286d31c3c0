#include "auvnet/learn/data_parallel.h"

#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <cstdlib>
#include <functional>

#include "auvnet/learn/error.h"

namespace auvnet::learn {

namespace {

// The integer in environment variable `name`, which must lie in [lo, hi].
int environment_integer(const char* name, int lo, int hi) {
  const char* text = std::getenv(name);
  if (!text || !*text) throw LearnError(std::string("the environment sets WORLD_SIZE but not ") + name);
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end || value < lo || value > hi) {
    throw LearnError(std::string(name) + "='" + text + "' is not an integer from " + std::to_string(lo) + " to " +
                     std::to_string(hi));
  }
  return static_cast<int>(value);
}

// The transport device the way torch.distributed picks it: the interface GLOO_SOCKET_IFNAME names,
// else the loopback address for a group on this machine, else this host's own address.
std::shared_ptr<::gloo::transport::Device> gloo_device(const std::string& master) {
  if (const char* interface = std::getenv("GLOO_SOCKET_IFNAME"); interface && *interface) {
    return c10d::ProcessGroupGloo::createDeviceForInterface(interface);
  }
  if (master == "127.0.0.1" || master == "localhost") return c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1");
  return c10d::ProcessGroupGloo::createDefaultDevice();
}

}  // namespace

std::optional<ProcessGroupOptions> process_group_from_environment() {
  const char* world = std::getenv("WORLD_SIZE");
  if (!world || !*world) return std::nullopt;
  ProcessGroupOptions options;
  options.world_size = environment_integer("WORLD_SIZE", 1, 1 << 20);
  options.rank = environment_integer("RANK", 0, options.world_size - 1);
  const char* address = std::getenv("MASTER_ADDR");
  if (!address || !*address) throw LearnError("the environment sets WORLD_SIZE but not MASTER_ADDR");
  options.master_address = address;
  options.master_port = environment_integer("MASTER_PORT", 1, 65535);
  return options;
}

void parse_master(const std::string& text, ProcessGroupOptions& options) {
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) throw LearnError("--master '" + text + "': expected host:port");
  const std::string port = text.substr(colon + 1);
  char* end = nullptr;
  const long value = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end || value < 1 || value > 65535) {
    throw LearnError("--master '" + text + "': the port must be a number from 1 to 65535");
  }
  options.master_address = text.substr(0, colon);
  options.master_port = static_cast<int>(value);
}

struct DataParallel::Group {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> gloo;
};

namespace {

// Runs a collective; a peer that died or hung surfaces as a c10 error: said as this rank's.
void collective(const ProcessGroupOptions& o, const char* what, const std::function<void()>& run) {
  try {
    run();
  } catch (const std::exception& e) {  // c10 errors, and Gloo's own (a closed connection), which are not
    const auto* c10_error = dynamic_cast<const c10::Error*>(&e);
    throw LearnError("rank " + std::to_string(o.rank) + " of " + std::to_string(o.world_size) + ": " + what +
                     " failed; another rank stopped or cannot be reached (" +
                     (c10_error ? c10_error->what_without_backtrace() : e.what()) + ")");
  }
}

}  // namespace

void check_process_group(const ProcessGroupOptions& options) {
  if (options.world_size < 1 || options.rank < 0 || options.rank >= options.world_size) {
    throw LearnError("rank " + std::to_string(options.rank) + " is not in a group of " +
                     std::to_string(options.world_size) + " (ranks run from 0 to the world size - 1)");
  }
}

DataParallel::DataParallel(const ProcessGroupOptions& options) : options_(options), group_(std::make_unique<Group>()) {
  check_process_group(options);
  const std::string master = options.master_address + ":" + std::to_string(options.master_port);
  collective(options, ("joining the group at " + master).c_str(), [&] {
    c10d::TCPStoreOptions store;
    store.port = static_cast<std::uint16_t>(options.master_port);
    store.isServer = options.rank == 0;
    store.numWorkers = static_cast<size_t>(options.world_size);
    store.waitWorkers = true;
    store.timeout = options.timeout;
    group_->store = c10::make_intrusive<c10d::TCPStore>(options.master_address, store);
    auto gloo = c10d::ProcessGroupGloo::Options::create(options.timeout);
    gloo->devices.push_back(gloo_device(options.master_address));
    group_->gloo = c10::make_intrusive<c10d::ProcessGroupGloo>(group_->store, options.rank, options.world_size, gloo);
  });
}

DataParallel::~DataParallel() = default;

void DataParallel::broadcast_from_first(const std::vector<torch::Tensor>& tensors) {
  collective(options_, "broadcasting the parameters", [&] {
    for (const torch::Tensor& t : tensors) {
      std::vector<at::Tensor> one{t.detach()};
      group_->gloo->broadcast(one)->wait();
    }
  });
}

void DataParallel::sum(const std::vector<torch::Tensor>& tensors, size_t bucket_bytes) {
  collective(options_, "summing the gradients", [&] {
    size_t first = 0;
    while (first < tensors.size()) {
      // The next bucket: consecutive tensors of one type and device, up to bucket_bytes (at least one tensor).
      size_t last = first + 1, bytes = tensors[first].nbytes();
      while (last < tensors.size() && tensors[last].scalar_type() == tensors[first].scalar_type() &&
             tensors[last].device() == tensors[first].device() && bytes + tensors[last].nbytes() <= bucket_bytes) {
        bytes += tensors[last++].nbytes();
      }
      std::vector<torch::Tensor> flat_parts;
      for (size_t i = first; i < last; ++i) flat_parts.push_back(tensors[i].detach().reshape({-1}));
      std::vector<at::Tensor> bucket{torch::cat(flat_parts)};
      group_->gloo->allreduce(bucket)->wait();
      int64_t offset = 0;
      for (size_t i = first; i < last; ++i) {
        const int64_t n = tensors[i].numel();
        tensors[i].detach().copy_(bucket[0].slice(0, offset, offset + n).view(tensors[i].sizes()));
        offset += n;
      }
      first = last;
    }
  });
}

bool DataParallel::any(bool flag) {
  torch::Tensor t = torch::full({1}, flag ? 1.0f : 0.0f);
  sum({t});
  return t.item<float>() > 0;
}

}  // namespace auvnet::learn
