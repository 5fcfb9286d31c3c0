#pragma once
// The synthesis layer's one exception type: a message a user can act on (what, where, why).
#include <stdexcept>

namespace auvnet::synth {

class SynthError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace auvnet::synth
