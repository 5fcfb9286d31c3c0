#pragma once
// What the fuzzers share: a scratch folder for the readers that take a path (most of ours do,
// and Assimp and HDF5 pick their reader by the file), input split into several files, and checks
// on what a reader returns. Each fuzzer catches its layer's error and nothing else: any other
// exception escapes to std::terminate, an abort that libFuzzer records as a crash, because a bad
// file must end in that error, naming the file, and in nothing else.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>

#include "auvnet/geometry/mesh.h"

namespace auvnet::fuzz {

// /dev/shm/auvnet-fuzz-PID: one per process (libFuzzer's -jobs start several), removed at exit.
// In memory where Linux offers it (tmpfs): on this project's disk each input written and read
// back cost some 4 ms, ten times the work of the small readers. Else $TMPDIR or /tmp.
inline const std::filesystem::path& scratch_folder() {
  struct Folder {
    std::filesystem::path path;
    Folder() {
      const char* tmp = std::getenv("TMPDIR");
      const std::filesystem::path base = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : tmp && *tmp ? tmp : "/tmp";
      path = base / ("auvnet-fuzz-" + std::to_string(getpid()));
      std::filesystem::create_directories(path);
    }
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder;
  return folder.path;
}

// Writes `bytes` to scratch_folder()/name and returns that path.
inline std::filesystem::path write_scratch(const std::string& name, std::string_view bytes) {
  const std::filesystem::path file = scratch_folder() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out.flush()) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", file.c_str());
    std::abort();
  }
  return file;
}

inline std::string_view as_text(const std::uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Input holding two files: the bytes before the first `marker` line and those after it (empty
// when there is no marker). Mutations that break the marker still give a first file to read.
inline std::pair<std::string_view, std::string_view> split_at(std::string_view input, std::string_view marker) {
  const size_t at = input.find(marker);
  if (at == std::string_view::npos) return {input, {}};
  return {input.substr(0, at), input.substr(at + marker.size())};
}

// Stops the fuzzer (a crash libFuzzer keeps) when a reader returned something its contract rules out.
[[noreturn]] inline void broken_contract(const char* what) {
  std::fprintf(stderr, "fuzz: the reader returned %s\n", what);
  std::abort();
}

// What load_mesh promises of a mesh it returns (mesh.h): every index in range, finite positions,
// at least one face and one material.
inline void check_mesh_contract(const geometry::Mesh& m) {
  if (m.F.rows() == 0 || m.materials.empty()) broken_contract("a mesh without faces or materials");
  if (!m.V.allFinite()) broken_contract("non-finite vertex positions");
  if (m.F.minCoeff() < 0 || m.F.maxCoeff() >= m.V.rows()) broken_contract("face indices outside V");
  if (m.FM.size() != m.F.rows() || m.FM.minCoeff() < 0 || m.FM.maxCoeff() >= static_cast<int>(m.materials.size())) {
    broken_contract("face materials outside the material list");
  }
  if (m.FUV.rows() > 0 && (m.FUV.rows() != m.F.rows() || m.FUV.minCoeff() < 0 || m.FUV.maxCoeff() >= m.UV.rows())) {
    broken_contract("UV indices outside UV");
  }
  if (m.FN.rows() > 0 && (m.FN.rows() != m.F.rows() || m.FN.minCoeff() < 0 || m.FN.maxCoeff() >= m.N.rows())) {
    broken_contract("normal indices outside N");
  }
  for (const geometry::Material& material : m.materials) {
    if (!material.texture.empty() && material.texture.type() != CV_8UC4) broken_contract("a texture that is not RGBA8");
  }
}

}  // namespace auvnet::fuzz
