#include "hdf5_file.h"

#include <algorithm>
#include <fstream>
#include <numeric>

#include "auvnet/geometry/error.h"

namespace auvnet::geometry::hdf5 {

namespace {

// Closes an HDF5 id when it goes out of scope.
class Id {
 public:
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() {
    if (id_ >= 0) close_(id_);
  }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// Our errors carry the message; HDF5's own error stack printing would only add noise.
bool silence_hdf5() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  return true;
}

constexpr hsize_t kChunkElements = 1 << 16;

}  // namespace

std::mutex& hdf5_lock() {
  static std::mutex mutex;
  static const bool silenced = silence_hdf5();
  (void)silenced;
  return mutex;
}

File File::create(const std::filesystem::path& path) {
  const Id fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Pset_obj_track_times(fcpl, false);
  // Built in memory (the core driver, no backing store) and written out whole by close(): when
  // HDF5's own writer meets a full disk, its failed close leaves the file in the library's tables
  // and the library's exit handler crashes on it (auv-preprocess ended in SIGSEGV after the error).
  const Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_core(fapl, size_t{1} << 20, false);
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
  if (id < 0) throw GeometryError(path.string() + ": cannot create the HDF5 file");
  File file(id, path);
  file.in_memory_ = true;
  return file;
}

File File::open(const std::filesystem::path& path) {
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw GeometryError(path.string() + ": cannot open as an HDF5 file");
  return File(id, path);
}

File::File(File&& other) noexcept : id_(other.id_), path_(std::move(other.path_)), in_memory_(other.in_memory_) {
  other.id_ = H5I_INVALID_HID;
}

File::~File() {
  if (id_ >= 0) H5Fclose(id_);
}

void File::close() {
  if (id_ < 0) return;
  const hid_t id = id_;
  id_ = H5I_INVALID_HID;
  if (!in_memory_) {
    if (H5Fclose(id) < 0) fail("cannot close the HDF5 file");
    return;
  }
  std::vector<char> image;
  // The image is taken from the driver's buffer: the metadata (the superblock's end of file, the
  // root group's entries) must be flushed into it first.
  ssize_t size = H5Fflush(id, H5F_SCOPE_LOCAL) < 0 ? -1 : H5Fget_file_image(id, nullptr, 0);
  if (size > 0) {
    image.resize(static_cast<size_t>(size));
    size = H5Fget_file_image(id, image.data(), image.size());
  }
  const bool closed = H5Fclose(id) >= 0;  // in memory: nothing of it is on disk yet
  if (size <= 0 || !closed) fail("cannot assemble the HDF5 file in memory");
  std::ofstream out(path_, std::ios::binary | std::ios::trunc);
  out.write(image.data(), static_cast<std::streamsize>(image.size()));
  out.close();
  if (!out) fail("cannot write (disk full or no permission?)");
}

void File::fail(const std::string& what) const { throw GeometryError(path_.string() + ": " + what); }

void File::write_array(const std::string& name, hid_t type, const void* data, const std::vector<hsize_t>& dims) {
  const Id space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  const Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl, false);
  const hsize_t total = std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
  if (total > 0) {
    // Chunks of whole rows along the first axis, about kChunkElements values each.
    std::vector<hsize_t> chunk = dims;
    const hsize_t row = total / dims[0];
    chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(dims[0], kChunkElements / std::max<hsize_t>(row, 1)));
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, 1);
  }
  const Id set(H5Dcreate2(id_, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
  if (!set.valid() || (total > 0 && H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)) {
    fail("cannot write dataset '" + name + "'");
  }
}

void File::write(const std::string& name, const float* data, const std::vector<hsize_t>& dims) {
  write_array(name, H5T_NATIVE_FLOAT, data, dims);
}
void File::write(const std::string& name, const double* data, const std::vector<hsize_t>& dims) {
  write_array(name, H5T_NATIVE_DOUBLE, data, dims);
}
void File::write(const std::string& name, const std::int32_t* data, const std::vector<hsize_t>& dims) {
  write_array(name, H5T_NATIVE_INT32, data, dims);
}

bool File::has(const std::string& name) const { return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0; }

std::vector<hsize_t> File::dims(const std::string& name) const {
  if (!has(name)) fail("no dataset '" + name + "'");
  const Id set(H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose);
  const Id space(H5Dget_space(set), H5Sclose);
  std::vector<hsize_t> dims(static_cast<size_t>(std::max(0, H5Sget_simple_extent_ndims(space))));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

template <typename T>
std::vector<T> File::read_array(const std::string& name, hid_t type, int rank, std::vector<hsize_t>& dims) const {
  dims = this->dims(name);
  if (static_cast<int>(dims.size()) != rank) {
    fail("dataset '" + name + "' has rank " + std::to_string(dims.size()) + ", expected " + std::to_string(rank));
  }
  const Id set(H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose);
  // A damaged header can claim any size: the element count must not overflow, and the data must
  // fit in what the file stores for it, at most 1032 times over (deflate's largest expansion),
  // plus room for a small dataset written with no storage yet (HDF5 returns fill values).
  const hsize_t stored = H5Dget_storage_size(set), allowed = (stored + (hsize_t{1} << 20)) * 1032 / sizeof(T);
  hsize_t total = 1;
  for (const hsize_t d : dims) {
    if (d != 0 && total > allowed / d) {
      fail("dataset '" + name + "' claims more elements than the file stores for it (corrupt file?)");
    }
    total *= d;
  }
  std::vector<T> values(total);
  if (total > 0 && H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    fail("cannot read dataset '" + name + "' (corrupt file?)");
  }
  return values;
}

std::vector<float> File::read_floats(const std::string& name, int rank, std::vector<hsize_t>& dims) const {
  return read_array<float>(name, H5T_NATIVE_FLOAT, rank, dims);
}
std::vector<double> File::read_doubles(const std::string& name, int rank, std::vector<hsize_t>& dims) const {
  return read_array<double>(name, H5T_NATIVE_DOUBLE, rank, dims);
}
std::vector<std::int32_t> File::read_ints(const std::string& name, int rank, std::vector<hsize_t>& dims) const {
  return read_array<std::int32_t>(name, H5T_NATIVE_INT32, rank, dims);
}

void File::set_attribute(const std::string& name, const std::string& value) {
  // A fixed-length UTF-8 string, stored in the attribute itself. A variable-length one would live
  // in the file's global heap, which HDF5 1.10.8 reads without bounds checks: a damaged heap
  // makes it read past its buffer or loop for minutes (fuzz/known/shape). h5py reads it as bytes.
  const Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, std::max<std::size_t>(value.size(), 1));  // HDF5 has no string of size 0
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const Id space(H5Screate(H5S_SCALAR), H5Sclose);
  const Id attribute(H5Acreate2(id_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const std::string stored = value.empty() ? std::string(1, '\0') : value;
  if (!attribute.valid() || H5Awrite(attribute, type, stored.data()) < 0) fail("cannot write attribute '" + name + "'");
}

void File::set_attribute(const std::string& name, long value) {
  const Id space(H5Screate(H5S_SCALAR), H5Sclose);
  const Id attribute(H5Acreate2(id_, name.c_str(), H5T_NATIVE_LONG, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attribute.valid() || H5Awrite(attribute, H5T_NATIVE_LONG, &value) < 0) {
    fail("cannot write attribute '" + name + "'");
  }
}

std::string File::string_attribute(const std::string& name) const {
  if (H5Aexists(id_, name.c_str()) <= 0) fail("no attribute '" + name + "'");
  const Id attribute(H5Aopen(id_, name.c_str(), H5P_DEFAULT), H5Aclose);
  const Id stored(H5Aget_type(attribute), H5Tclose);
  const Id space(H5Aget_space(attribute), H5Sclose);
  if (!stored.valid() || H5Tget_class(stored) != H5T_STRING || H5Sget_simple_extent_npoints(space) != 1) {
    fail("attribute '" + name + "' is not one string");
  }
  const Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_cset(type, H5T_CSET_UTF8);
  if (H5Tis_variable_str(stored) > 0) {
    // Files written before fixed-length strings: read through the global heap (see set_attribute).
    H5Tset_size(type, H5T_VARIABLE);
    char* text = nullptr;
    if (H5Aread(attribute, type, &text) < 0 || text == nullptr) fail("cannot read attribute '" + name + "'");
    std::string value(text);
    H5free_memory(text);
    return value;
  }
  const std::size_t size = H5Tget_size(stored);
  constexpr std::size_t kLargest = std::size_t{1} << 24;  // settings are kilobytes; a larger size is damage
  if (size == 0 || size > kLargest) fail("attribute '" + name + "' has an impossible size");
  H5Tset_size(type, size);
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  std::string value(size, '\0');
  if (H5Aread(attribute, type, value.data()) < 0) fail("cannot read attribute '" + name + "'");
  value.resize(value.find('\0') == std::string::npos ? size : value.find('\0'));
  return value;
}

long File::int_attribute(const std::string& name) const {
  if (H5Aexists(id_, name.c_str()) <= 0) fail("no attribute '" + name + "'");
  const Id attribute(H5Aopen(id_, name.c_str(), H5P_DEFAULT), H5Aclose);
  long value = 0;
  if (H5Aread(attribute, H5T_NATIVE_LONG, &value) < 0) fail("cannot read attribute '" + name + "'");
  return value;
}

}  // namespace auvnet::geometry::hdf5
