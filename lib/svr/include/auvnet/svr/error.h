#pragma once
// The single-view reconstruction layer's one exception type: a message a user can act on (what,
// where, why).
#include <stdexcept>

namespace auvnet::svr {

class SvrError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace auvnet::svr
