// A checkpoint's ZIP directory and member checksums through verify_zip_checksums
// (lib/learn/src/zip_checksums.cpp), which runs before LibTorch reads any checkpoint.
#include "auvnet/learn/error.h"
#include "fuzz_support.h"
#include "auvnet/learn/zip_checksums.h"

using namespace auvnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    learn::verify_zip_checksums(fuzz::write_scratch("checkpoint.pt", fuzz::as_text(data, size)));
  } catch (const learn::LearnError&) {
  }
  return 0;
}
