#pragma once
// A checkpoint (and any other LibTorch archive: auv-synth's and auv-svr's model files) is a ZIP
// archive whose members carry CRC-32 checksums that LibTorch's reader, built without them, never
// compares. No Torch here: the fuzz tree builds this alone.
// Checking them ourselves turns a damaged file (a disk error, bytes overwritten) into a refusal
// instead of NaN or silently wrong weights.
#include <cstdint>
#include <filesystem>
#include <string>

namespace auvnet::learn {

// The standard CRC-32 (ZIP, PNG: reflected polynomial 0xEDB88320) of `size` bytes.
std::uint32_t crc32(const unsigned char* bytes, size_t size);

// Reads the whole archive and compares every stored member's bytes with its recorded checksum and
// size (the deflated TorchScript sources are only bounds-checked). Throws LearnError naming the
// file and the first damaged member, or what is wrong with the archive's directory (truncated
// file, not a ZIP archive).
void verify_zip_checksums(const std::filesystem::path& file);

}  // namespace auvnet::learn
