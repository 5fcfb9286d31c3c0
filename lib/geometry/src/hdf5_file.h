#pragma once
// A small RAII layer over the HDF5 C API: typed whole-array datasets and string/integer
// attributes, errors as GeometryError naming the file. Not thread-safe by itself: HDF5 is one
// library-wide state, so callers hold hdf5_lock() around every use.
#include <hdf5.h>

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace auvnet::geometry::hdf5 {

std::mutex& hdf5_lock();

class File {
 public:
  // Creates (in memory until close() writes it) or opens read-only.
  static File create(const std::filesystem::path& path);
  static File open(const std::filesystem::path& path);
  File(File&& other) noexcept;
  File& operator=(File&&) = delete;
  ~File();

  // Writes a dense row-major array of `dims`; compressed (shuffle + deflate) and without
  // modification times, so the same data gives byte-identical files.
  void write(const std::string& name, const float* data, const std::vector<hsize_t>& dims);
  void write(const std::string& name, const double* data, const std::vector<hsize_t>& dims);
  void write(const std::string& name, const std::int32_t* data, const std::vector<hsize_t>& dims);

  bool has(const std::string& name) const;
  std::vector<hsize_t> dims(const std::string& name) const;
  // Reads a whole array; throws when absent or when its rank differs from `rank`.
  std::vector<float> read_floats(const std::string& name, int rank, std::vector<hsize_t>& dims) const;
  std::vector<double> read_doubles(const std::string& name, int rank, std::vector<hsize_t>& dims) const;
  std::vector<std::int32_t> read_ints(const std::string& name, int rank, std::vector<hsize_t>& dims) const;

  void set_attribute(const std::string& name, const std::string& value);
  void set_attribute(const std::string& name, long value);
  std::string string_attribute(const std::string& name) const;
  long int_attribute(const std::string& name) const;

  // Ends the file; for a created one, writes it to its path (throws GeometryError when the disk
  // is full: nothing of a failed write is left open in HDF5).
  void close();
  const std::filesystem::path& path() const { return path_; }

 private:
  File(hid_t id, std::filesystem::path path) : id_(id), path_(std::move(path)) {}
  void write_array(const std::string& name, hid_t type, const void* data, const std::vector<hsize_t>& dims);
  template <typename T>
  std::vector<T> read_array(const std::string& name, hid_t type, int rank, std::vector<hsize_t>& dims) const;
  [[noreturn]] void fail(const std::string& what) const;

  hid_t id_ = H5I_INVALID_HID;
  std::filesystem::path path_;
  bool in_memory_ = false;  // made by create(): close() writes its image to path_
};

}  // namespace auvnet::geometry::hdf5
