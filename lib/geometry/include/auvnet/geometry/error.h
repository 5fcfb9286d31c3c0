#pragma once
// The geometry layer's one exception type. Its message names the file (or shape) and what is wrong
// with it, so a CLI can print it as it is and a user can act on it.
#include <stdexcept>

namespace auvnet::geometry {

class GeometryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace auvnet::geometry
