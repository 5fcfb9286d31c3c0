// Linked into every fuzzer: the leaks LeakSanitizer is not to report, because they are inside
// Debian's libraries on their own error paths, where no caller can free anything (found by the
// fuzzers: fuzz/regressions/{obj,assimp,shape}). Matched by the module that allocated: these
// libraries are built without frame pointers, so the stack LeakSanitizer records at an allocation
// ends in them, before any caller's name. Allocations made by our own code stay reported.
extern "C" const char* __lsan_default_suppressions() {
  return
      // Assimp's importers (OBJ, X3D) give up on a bad file without freeing what they had built;
      // the Importer that load_mesh destroys does not own it.
      "leak:libassimp.so\n"
      // HDF5's H5Fopen keeps 56 bytes of a corrupt file's superblock when it fails (and returns
      // no file id that hdf5_file.cpp could close).
      "leak:libhdf5_serial.so\n";
}
