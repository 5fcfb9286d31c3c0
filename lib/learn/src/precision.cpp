#include "auvnet/learn/precision.h"

#include "auvnet/learn/error.h"

namespace auvnet::learn {

std::string precision_name(Precision p) {
  switch (p) {
    case Precision::fp32: return "fp32";
    case Precision::bf16: return "bf16";
    case Precision::fp16: return "fp16";
  }
  return "fp32";
}

Precision parse_precision(const std::string& name) {
  for (Precision p : {Precision::fp32, Precision::bf16, Precision::fp16}) {
    if (precision_name(p) == name) return p;
  }
  throw LearnError("precision '" + name + "': expected fp32, bf16 or fp16");
}

}  // namespace auvnet::learn
