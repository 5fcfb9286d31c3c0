#include "auvnet/learn/zip_checksums.h"

#include <array>
#include <fstream>
#include <iterator>
#include <vector>

#include "auvnet/learn/error.h"

namespace fs = std::filesystem;

namespace auvnet::learn {

namespace {

// ZIP record signatures and sizes (PKWARE's APPNOTE.TXT, sections 4.3.7 to 4.3.16).
constexpr std::uint32_t kLocalHeader = 0x04034b50, kCentralHeader = 0x02014b50, kEnd = 0x06054b50;
constexpr std::uint32_t kEnd64 = 0x06064b50, kEnd64Locator = 0x07064b50;
constexpr size_t kEndSize = 22, kCentralSize = 46, kLocalSize = 30, kEnd64LocatorSize = 20;
constexpr std::uint32_t kSaturated32 = 0xFFFFFFFFu;

// Little-endian reads that throw when they would run past the end of the archive.
class Bytes {
 public:
  Bytes(const std::vector<unsigned char>& data, const fs::path& file) : data_(data), file_(file) {}

  std::uint64_t read(std::uint64_t at, int width) const {
    if (at > data_.size() || static_cast<std::uint64_t>(width) > data_.size() - at) fail("truncated archive");
    std::uint64_t value = 0;
    for (int i = width - 1; i >= 0; --i) value = value << 8 | data_[at + static_cast<std::uint64_t>(i)];
    return value;
  }
  std::uint32_t u16(std::uint64_t at) const { return static_cast<std::uint32_t>(read(at, 2)); }
  std::uint32_t u32(std::uint64_t at) const { return static_cast<std::uint32_t>(read(at, 4)); }
  std::uint64_t u64(std::uint64_t at) const { return read(at, 8); }
  size_t size() const { return data_.size(); }
  const unsigned char* at(std::uint64_t offset) const { return data_.data() + offset; }

  [[noreturn]] void fail(const std::string& what) const {
    throw LearnError(file_.string() + ": damaged file (" + what + ")");
  }

 private:
  const std::vector<unsigned char>& data_;
  const fs::path& file_;
};

struct Directory {
  std::uint64_t entries = 0, offset = 0;
};

// The end-of-central-directory record is the last thing in the file (before an optional comment).
Directory find_directory(const Bytes& b) {
  if (b.size() < kEndSize) b.fail("too short for a ZIP archive");
  const std::uint64_t lowest = b.size() > kEndSize + 0xFFFF ? b.size() - kEndSize - 0xFFFF : 0;
  for (std::uint64_t at = b.size() - kEndSize + 1; at-- > lowest;) {
    if (b.u32(at) != kEnd) continue;
    Directory d{b.u16(at + 10), b.u32(at + 16)};
    if ((d.entries == 0xFFFF || d.offset == kSaturated32) && at >= kEnd64LocatorSize &&
        b.u32(at - kEnd64LocatorSize) == kEnd64Locator) {
      const std::uint64_t end64 = b.u64(at - kEnd64LocatorSize + 8);
      if (b.u32(end64) != kEnd64) b.fail("bad ZIP64 directory record");
      d = {b.u64(end64 + 32), b.u64(end64 + 48)};
    }
    return d;
  }
  b.fail("no ZIP directory at its end: not a LibTorch archive, or cut short");
}

}  // namespace

std::uint32_t crc32(const unsigned char* bytes, size_t size) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) crc = table[(crc ^ bytes[i]) & 0xFF] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}

void verify_zip_checksums(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LearnError(file.string() + ": cannot read");
  const std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Bytes b(data, file);
  const Directory directory = find_directory(b);
  std::uint64_t at = directory.offset;
  for (std::uint64_t e = 0; e < directory.entries; ++e) {
    if (b.u32(at) != kCentralHeader) b.fail("bad directory entry " + std::to_string(e));
    const std::uint32_t method = b.u16(at + 10), crc = b.u32(at + 16);
    std::uint64_t stored = b.u32(at + 20), size = b.u32(at + 24), local = b.u32(at + 42);
    const std::uint32_t name_length = b.u16(at + 28), extra_length = b.u16(at + 30), comment = b.u16(at + 32);
    if (at + kCentralSize + name_length > b.size()) b.fail("truncated archive");
    const std::string name(reinterpret_cast<const char*>(b.at(at + kCentralSize)), name_length);
    // ZIP64: the saturated 32-bit fields follow in the extra field 0x0001, in this order.
    for (std::uint64_t x = at + kCentralSize + name_length; x + 4 <= at + kCentralSize + name_length + extra_length;) {
      const std::uint32_t id = b.u16(x), length = b.u16(x + 2);
      std::uint64_t field = x + 4;
      if (id == 1) {
        if (size == kSaturated32) size = b.u64(field), field += 8;
        if (stored == kSaturated32) stored = b.u64(field), field += 8;
        if (local == kSaturated32) local = b.u64(field);
      }
      x += 4 + length;
    }
    if (b.u32(local) != kLocalHeader) b.fail("member '" + name + "': bad local header");
    const std::uint64_t begin = local + kLocalSize + b.u16(local + 26) + b.u16(local + 28);
    if (begin > b.size() || stored > b.size() - begin) b.fail("member '" + name + "' runs past the end of the file");
    // LibTorch deflates only the small TorchScript sources (code/*.py, about 1 % of the bytes);
    // their inflater fails on a damaged stream. The tensors and the pickles are stored: checked.
    if (method == 0) {
      if (stored != size) b.fail("member '" + name + "': stored and recorded sizes differ");
      if (crc32(b.at(begin), size) != crc) b.fail("member '" + name + "' fails its CRC-32 checksum");
    } else if (method != 8) {
      b.fail("member '" + name + "' uses ZIP method " + std::to_string(method) + ", which LibTorch never writes");
    }
    at += kCentralSize + name_length + extra_length + comment;
  }
}

}  // namespace auvnet::learn
