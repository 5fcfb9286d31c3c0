// Debian builds Assimp 5.2.5 with its debug assertions on (ASSIMP_BUILD_DEBUG), and a failed one
// aborts the process: a PLY whose property line is damaged reaches TriangulateProcess's
// "numOut != pMesh->mNumFaces" (found by fuzz/ply_fuzzer). The library must refuse a bad file,
// never end its caller. That Assimp installs no hook to change this (no AssertHandler.h, no
// setAiAssertHandler in the library), so this file defines Assimp's assertion function itself.
// Assimp calls it through its procedure linkage table, and the dynamic linker binds such calls
// to the first definition in load order: this library's, as every program that imports through
// it loads it before libassimp. It throws instead of aborting; Assimp's Importer::ReadFile
// catches every std::exception, frees the half-built scene and returns null with the message, so
// load_mesh reports a GeometryError naming the file and the assertion.
#include <stdexcept>
#include <string>

namespace Assimp {

void aiAssertViolation(const char* expression, const char* file, int line);

void aiAssertViolation(const char* expression, const char* file, int line) {
  throw std::runtime_error(std::string("Assimp's internal check '") + expression + "' failed (" + file + ":" +
                           std::to_string(line) + ")");
}

}  // namespace Assimp
