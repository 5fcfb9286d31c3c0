// What the fuzzers of fuzz/ found (issue 21), each on its kept input (fuzz/regressions/NAME) or a
// hand-written one: the library refuses the file with its layer's error, naming the file and the
// problem, where it aborted, crashed or accepted a wrong value before. (ctest's fuzz_replay_NAME
// replays the same inputs through the fuzzers themselves.)
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "auvnet/eval/error.h"
#include "auvnet/eval/part_labels.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/import.h"
#include "auvnet/learn/error.h"
#include "message_of.h"
#include "test_meshes.h"
#include "run_files.h"

namespace fs = std::filesystem;
using auvnet::test::message_of;
using namespace auvnet;

namespace {

const fs::path kRegressions = AUVNET_FUZZ_REGRESSIONS_DIR;

// Writes `bytes` (from byte `skip` of a kept input: the fuzzer's selector byte is not the file's)
// and returns the file.
fs::path write(const fs::path& file, const std::string& bytes, size_t skip = 0) {
  auvnet::test::write_file(file, bytes.substr(skip));
  return file;
}

// Writes a kept input of the OBJ fuzzer (the OBJ, a "#--- model.mtl" line and the MTL, as
// fuzz/fuzz_obj.cpp splits it) into `folder` as model.obj and model.mtl; returns model.obj.
fs::path write_kept_obj(const std::string& kept_name, const fs::path& folder) {
  const std::string kept = auvnet::test::read_file(kRegressions / "obj" / kept_name);
  const std::string marker = "\n#--- model.mtl\n";
  const size_t split = kept.find(marker);
  if (split == std::string::npos) throw std::runtime_error(kept_name + ": no '#--- model.mtl' line");
  write(folder / "model.mtl", kept.substr(split + marker.size()));
  return write(folder / "model.obj", kept.substr(0, split + 1));
}

}  // namespace

// Debian's Assimp aborted the process on a failed internal assertion ("numOut != mNumFaces" in its
// triangulation) for this PLY, whose property line is damaged. The library's header check now
// refuses it before Assimp reads it; lib/geometry/src/assimp_asserts.cpp still turns such an
// assertion into an error, but no kept input reaches one past the header check any more.
TEST(FuzzFindings, PlyThatTrippedAssimpsAssertionIsRefusedNotAborted) {
  const fs::path ply = kRegressions / "ply" / "assimp-assertion-aborts.ply";
  const std::string message = message_of<geometry::GeometryError>([&] { geometry::load_mesh(ply); });
  EXPECT_NE(message.find(ply.string() + ": line 8: malformed header line 'property f:oat nx'"), std::string::npos)
      << message;
}

// Debian's Assimp read past damaged PLY header lines into a bad free and a bus error; the header
// is checked against PLY's grammar first (ply_checks.cpp).
TEST(FuzzFindings, PlyWithDamagedHeaderLinesIsRefusedNotCrashed) {
  const auvnet::test::ScratchDir scratch;
  for (const char* kept : {"assimp-bad-free.ply", "assimp-bus-error.ply"}) {
    const fs::path ply = kRegressions / "ply" / kept;
    const std::string message = message_of<geometry::GeometryError>([&] { geometry::load_mesh(ply); });
    EXPECT_NE(message.find(ply.string() + ": line "), std::string::npos) << message;
    EXPECT_NE(message.find("malformed header line"), std::string::npos) << message;
  }
  // Each kind of damage alone, in an otherwise good header.
  const std::string good = "ply\nformat ascii 1.0\ncomment fine\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const fs::path folder = scratch.path();
  EXPECT_NO_THROW(geometry::load_mesh(write(folder / "good.ply", good)));
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"property float y", "propertyfloat y"},
                                 {"property float y", "property flaot y"}, {"comment fine", "pours and normals"},
                                 {"format ascii 1.0", "format text 1.0"}, {"element face 1", "element face 1 2"}}) {
    std::string damaged = good;
    damaged.replace(damaged.find(from), from.size(), to);
    const fs::path ply = write(folder / "damaged.ply", damaged);
    EXPECT_NE(message_of<geometry::GeometryError>([&] { geometry::load_mesh(ply); }).find("malformed header line '" + to),
              std::string::npos)
        << to;
  }
}

// Assimp's PLY reader indexed the vertices with whatever a face said, read an ASCII element line
// that was cut short on into the next lines (past 2 GB), made faces on a vertex element without z
// (bus errors), ran into a bus error on a face of no corners and read past an "end_header" with a
// control character after it (a hang); all found by the UBSan-only fuzz tree. The header is now
// checked for x, y and z and for control characters, and the body read once as the header
// declares it, one element per ASCII line.
TEST(FuzzFindings, PlyBodyThatDoesNotMatchItsHeaderIsRefused) {
  for (const auto& [kept, problem] : {
           std::pair<std::string, std::string>{"ascii-body-word-that-is-no-number-bus-error.ply",
                                               "vertex 2 of 72: its line holds 4 values more than its properties"},
           {"ascii-vertex-line-cut-short-out-of-memory.ply", "vertex 18 of 72: 'nx' is cut off or not a number"},
           {"vertex-without-z-bus-error.ply", "the vertex element has no property 'x'"},
           {"end-header-with-a-control-character-hang.ply", "line 3: malformed header line 'comment CyCreate"},
           {"binary-face-of-no-corners-bus-error.ply", "face 0 of 24: a face of 0 corners"}}) {
    const fs::path ply = kRegressions / "ply" / kept;
    const std::string message = message_of<geometry::GeometryError>([&] { geometry::load_mesh(ply); });
    EXPECT_EQ(message.rfind(ply.string() + ": " + problem, 0), 0u) << message;
  }
  const auvnet::test::ScratchDir scratch;
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& [body, problem] : {std::pair<std::string, std::string>{"0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
                                                                          "face 0 of 1: vertex index 3 outside the 3"},
                                      {"0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "face 0 of 1: 'vertex_indices' is cut off"},
                                      {"0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n", "face 0 of 1: a list of -3"},
                                      {"0 0 0\n1 0 0\n0 one 0\n3 0 1 2\n", "vertex 2 of 3: 'y' is cut off or not"},
                                      {"0 0 0\n1 0\n0 0 1 0\n3 0 1 2\n", "vertex 1 of 3: 'z' is cut off"},
                                      {"0 0 0 7\n1 0 0\n0 1 0\n3 0 1 2\n", "vertex 0 of 3: its line holds 1 values more"},
                                      {"0 0 0\n1 0 0\n0 1 0\n\n\n", "face 0 of 1: the file ends before it"}}) {
    const fs::path ply = write(scratch.path() / "bad.ply", header + body);
    EXPECT_NE(message_of<geometry::GeometryError>([&] { geometry::load_mesh(ply); }).find(problem), std::string::npos)
        << problem;
  }
  // The same triangle in big-endian binary is read; an index past the vertices is refused.
  std::string binary = header;
  binary.replace(binary.find("ascii"), 5, "binary_big_endian");
  auto big_endian_float = [](float f) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    return std::string{char(bits >> 24), char(bits >> 16), char(bits >> 8), char(bits)};
  };
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) binary += big_endian_float(c);
  const std::string face = std::string{char(3)} + std::string("\0\0\0\0\0\0\0\1\0\0\0\2", 12);
  EXPECT_EQ(geometry::load_mesh(write(scratch.path() / "big.ply", binary + face)).F.rows(), 1);
  std::string past = face;
  past.back() = char(9);
  const fs::path ply = write(scratch.path() / "past.ply", binary + past);
  EXPECT_NE(message_of<geometry::GeometryError>([&] { geometry::load_mesh(ply); }).find("vertex index 9 outside"),
            std::string::npos);
}

// Assimp's glTF reader reads from address 1 for a mimeType without '/' (gltf_checks.cpp).
TEST(FuzzFindings, GlbImageMimeTypeWithoutSlashIsRefused) {
  const fs::path glb = kRegressions / "gltf" / "mimetype-without-slash.glb";
  const std::string message = message_of<geometry::GeometryError>([&] { geometry::load_mesh(glb); });
  EXPECT_NE(message.find(glb.string()), std::string::npos) << message;
  EXPECT_NE(message.find("mimeType \"headerpng\""), std::string::npos) << message;
}

// The same check in a one-file glTF, where the JSON is the whole file.
TEST(FuzzFindings, GltfImageMimeTypeWithoutSlashIsRefused) {
  const auvnet::test::ScratchDir scratch;
  const fs::path gltf = write(scratch.path() / "image.gltf",
                              R"({"asset":{"version":"2.0"},"images":[{"uri":"a.png"},{"mimeType":"png","bufferView":0}]})");
  const std::string message = message_of<geometry::GeometryError>([&] { geometry::load_mesh(gltf); });
  EXPECT_NE(message.find(gltf.string() + ": image 1 has the mimeType \"png\""), std::string::npos) << message;
}

// Assimp's MTL reader crashed (SIGSEGV) on a texture statement before the first "newmtl"; the
// OBJ check reads each material library first (obj_checks.cpp). The kept input is the OBJ, a
// "#--- model.mtl" line and the MTL, as fuzz/fuzz_obj.cpp splits it.
TEST(FuzzFindings, MtlWithATextureBeforeAnyMaterialIsRefusedNotCrashed) {
  const auvnet::test::ScratchDir scratch;
  const fs::path folder = scratch.path();
  const fs::path obj = write_kept_obj("mtl-texture-before-newmtl", folder), mtl = folder / "model.mtl";
  const std::string message = message_of<geometry::GeometryError>([&] { geometry::load_mesh(obj); });
  EXPECT_NE(message.find(mtl.string() + ": line "), std::string::npos) << message;
  EXPECT_NE(message.find("a material statement before any 'newmtl'"), std::string::npos) << message;
  // The same library with its texture under a material is read.
  write(mtl, "newmtl m0\nmap_Kd texture.png\n");
  write(folder / "tiny.obj", "mtllib model.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m0\nf 1 2 3\n");
  EXPECT_NO_THROW(geometry::load_mesh(folder / "tiny.obj"));
}

// The same crash through two ways past the check, found by the UBSan-only throughput tree
// (fuzz/README.md): the "mtllib" came after a NUL byte, which Assimp takes for a line end and the
// check did not, and it named a missing file, for which Assimp reads the MTL of the OBJ's own name
// (model.mtl) instead. The check now splits lines as Assimp does and reads that fallback too.
TEST(FuzzFindings, MtlThatAssimpFallsBackToIsCheckedToo) {
  const auvnet::test::ScratchDir scratch;
  const fs::path folder = scratch.path();
  const fs::path obj = write_kept_obj("mtl-fallback-after-a-nul", folder), mtl = folder / "model.mtl";
  const std::string message = message_of<geometry::GeometryError>([&] { geometry::load_mesh(obj); });
  EXPECT_NE(message.find(mtl.string() + ": line 2: a material statement before any 'newmtl'"), std::string::npos)
      << message;
  // Each way alone: the statement after a lone '\r', and a missing library named on a line of its own.
  for (const std::string& text : {"v 0 0 0\rmtllib model.mtl\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                                  "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}) {
    write(obj, text);
    EXPECT_NE(message_of<geometry::GeometryError>([&] { geometry::load_mesh(obj); }).find(mtl.string()),
              std::string::npos)
        << text;
  }
  write(folder / "model.mtl", "newmtl m0\nKd 1 0 0\n");
  std::vector<std::string> warnings;
  write(folder / "model.obj", "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m0\nf 1 2 3\n");
  geometry::ImportOptions options;
  options.warn = [&](const std::string& w) { warnings.push_back(w); };
  const geometry::Mesh mesh = geometry::load_mesh(folder / "model.obj", options);
  EXPECT_EQ(mesh.F.rows(), 1);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("material library 'gone.mtl' not found; its materials are read from model.mtl instead"),
            std::string::npos)
      << warnings[0];
}

// Assimp's MTL reader sends a line to its texture reader by its first letters and matches the
// texture keywords as prefixes, so "bumpy" before any "newmtl" crashed it as "bump" did
// (fuzz/regressions/obj/mtl-bump-prefix-before-newmtl), and "a..." (anisotropy) crashed it too
// (mtl-a-line-before-newmtl). The statements it checks for a material first pass.
TEST(FuzzFindings, MtlLinesAssimpReadsAsTexturesBeforeAnyMaterialAreRefused) {
  const auvnet::test::ScratchDir scratch;
  const fs::path obj = write(scratch.path() / "model.obj", "mtllib model.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  for (const std::string line : {"bumpy.png", "map_Kd t.png", "refl t.png", "disp t.png", "norm t.png", "No t.png", "aniso 1"}) {
    write(scratch.path() / "model.mtl", "# by hand\n" + line + "\nnewmtl m0\n");
    const std::string message = message_of<geometry::GeometryError>([&] { geometry::load_mesh(obj); });
    EXPECT_NE(message.find("model.mtl: line 2: a material statement before any 'newmtl'"), std::string::npos) << message;
  }
  for (const std::string line : {"Kd 1 0 0", "illum 2", "d 0.5", "Ns 10"}) {
    write(scratch.path() / "model.mtl", "# by hand\n" + line + "\nnewmtl m0\nmap_Kd t.png\n");
    EXPECT_NO_THROW(geometry::load_mesh(obj)) << line;
  }
}

// A material library or texture name longer than the system allows in a path component made
// std::filesystem throw filesystem_error (ENAMETOOLONG), which escaped load_mesh as no GeometryError
// (fuzz/regressions/obj/mtllib-name-too-long-for-the-system). Such a file is not there, as to Assimp.
TEST(FuzzFindings, NamesTooLongForTheSystemAreMissingFiles) {
  const auvnet::test::ScratchDir scratch;
  const std::string too_long(300, 'a');
  const fs::path obj = write(scratch.path() / "long.obj", "mtllib " + too_long + ".mtl\nmtllib ok.mtl\n"
                             "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m0\nf 1 2 3\n");
  write(scratch.path() / "ok.mtl", "newmtl m0\nKd 1 0 0\nmap_Kd " + too_long + ".png\n");
  std::vector<std::string> warnings;
  geometry::ImportOptions options;
  options.warn = [&](const std::string& w) { warnings.push_back(w); };
  EXPECT_EQ(geometry::load_mesh(obj, options).F.rows(), 1);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("material library '" + too_long + ".mtl' not found"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("texture '" + too_long + ".png' of material 'm0' not found"), std::string::npos)
      << warnings[1];
}

// The OBJ check compared a cut last face with the face before it, and took std::out_of_range
// when there was none (the file's only face cut short).
TEST(FuzzFindings, ObjWhoseOnlyFaceIsCutShortIsRefused) {
  const auvnet::test::ScratchDir scratch;
  const fs::path obj = write(scratch.path() / "cut.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/");
  const std::string message = message_of<geometry::GeometryError>([&] { geometry::load_mesh(obj); });
  EXPECT_EQ(message, obj.string() + ": line 4: the file ends inside a face (cut short?): 'f 1/1 2/'");
}

// Assimp's JSON parser takes invalid UTF-8, which the mimeType check could not read: such a GLB
// reached the same crash (fuzz/regressions/gltf/invalid-utf8-json.glb).
TEST(FuzzFindings, GlbWithInvalidJsonIsRefused) {
  const fs::path glb = kRegressions / "gltf" / "invalid-utf8-json.glb";
  const std::string message = message_of<geometry::GeometryError>([&] { geometry::load_mesh(glb); });
  EXPECT_NE(message.find(glb.string() + ": its glTF JSON is not valid"), std::string::npos) << message;
}

// 14 bytes of text named .gltf reached another of Assimp's readers, which read past its buffer.
TEST(FuzzFindings, GltfThatIsNeitherGlbNorAJsonObjectIsRefused) {
  const auvnet::test::ScratchDir scratch;
  const fs::path text = write(scratch.path() / "text.gltf",
                              auvnet::test::read_file(kRegressions / "gltf" / "not-gltf-overruns-another-assimp-reader"));
  EXPECT_EQ(message_of<geometry::GeometryError>([&] { geometry::load_mesh(text); }),
            text.string() + ": not glTF: neither a GLB (which starts with \"glTF\") nor glTF JSON (an object)");
  const fs::path array = write(scratch.path() / "array.gltf", "[1, 2]");
  EXPECT_EQ(message_of<geometry::GeometryError>([&] { geometry::load_mesh(array); }),
            array.string() + ": not glTF: its JSON is array, not an object");
}

// obj_face_centroids let std::stol's std::invalid_argument escape on a corner that is not a number.
TEST(FuzzFindings, ObjFaceCornerThatIsNotANumberIsAnEvalError) {
  const auvnet::test::ScratchDir scratch;
  const fs::path folder = scratch.path();
  const fs::path kept = write(folder / "kept.obj", auvnet::test::read_file(kRegressions / "part_labels" / "obj-corner-not-a-number"), 1);
  EXPECT_NE(message_of<eval::EvalError>([&] { eval::obj_face_centroids(kept); }).find(kept.string()), std::string::npos);
  const fs::path obj = write(folder / "model.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 x 3\n");
  EXPECT_EQ(message_of<eval::EvalError>([&] { eval::obj_face_centroids(obj); }),
            obj.string() + ":5: face corner 'x' does not start with a vertex index");
}

// get<int>() wrapped 4294967296 to the valid label 0 (found reading the parser for the fuzzer).
TEST(FuzzFindings, PartLabelBeyondIntIsRefusedNotWrapped) {
  const auvnet::test::ScratchDir scratch;
  const fs::path json = write(scratch.path() / "parts.json",
                              R"({"part_names": ["body", "glass"], "face_labels": [0, 1, 4294967296]})");
  const std::string message = message_of<eval::EvalError>([&] { eval::read_part_labels(json); });
  EXPECT_NE(message.find(json.string() + ": face_labels[2] = 4294967296 is not -1 or an index"), std::string::npos)
      << message;
}

// run.json's values were taken by json's get<>(): a seed of -1 became 2^64 - 1, a float seed was
// truncated, an epochs_scale of 0 or below was accepted.
TEST(FuzzFindings, RunSettingsOfTheWrongRangeAreRefused) {
  const std::string start = R"({"dataset": "/d", "preset": "p", )";
  EXPECT_EQ(learn::parse_run_settings(start + R"("epochs_scale": 0.5, "seed": 7})", "run.json").seed, 7u);
  EXPECT_EQ(message_of<learn::LearnError>([&] { learn::parse_run_settings(start + R"("epochs_scale": 1, "seed": -1})", "run.json"); }),
            "run.json: 'seed' must be an integer from 0 to 2^64 - 1");
  EXPECT_EQ(message_of<learn::LearnError>([&] { learn::parse_run_settings(start + R"("epochs_scale": 1, "seed": 1.5})", "run.json"); }),
            "run.json: 'seed' must be an integer from 0 to 2^64 - 1");
  EXPECT_EQ(message_of<learn::LearnError>([&] { learn::parse_run_settings(start + R"("epochs_scale": 0, "seed": 1})", "run.json"); }),
            "run.json: 'epochs_scale' must be a positive number");
}

// An epoch of 1e300 went through get<int>(): a float-to-int conversion out of range, undefined
// behaviour. Now a damaged line (refused before the last line, dropped as the last).
TEST(FuzzFindings, LogEpochThatIsNotASmallIntegerIsADamagedLine) {
  const std::string good = R"({"epoch": 0, "total": 1})" "\n";
  EXPECT_EQ(learn::kept_log_lines(good + good, 5, "losses.jsonl", {}), good + good);
  const std::string message = message_of<learn::LearnError>(
      [&] { learn::kept_log_lines(std::string(R"({"epoch": 1e300})") + "\n" + good, 5, "losses.jsonl", {}); });
  EXPECT_EQ(message, "losses.jsonl: line 1 is not a log entry ('epoch' is not an integer from 0 up)");
  std::string warned;
  EXPECT_EQ(learn::kept_log_lines(good + R"({"epoch": -3})" "\n", 5, "losses.jsonl",
                                  [&](const std::string& w) { warned = w; }),
            good);
  EXPECT_NE(warned.find("its last line is incomplete"), std::string::npos);
}
