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
  if (name == "auto") return cpu_has_bf16() ? Precision::bf16 : Precision::fp32;
  for (Precision p : {Precision::fp32, Precision::bf16, Precision::fp16}) {
    if (precision_name(p) == name) return p;
  }
  throw LearnError("precision '" + name + "': expected fp32, bf16, fp16 or auto");
}

bool cpu_has_bf16() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512bf16") != 0;
#else
  return false;  // other CPUs: fp32 unless a preset asks for bf16
#endif
}

}  // namespace auvnet::learn
