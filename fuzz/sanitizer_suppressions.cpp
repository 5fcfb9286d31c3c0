// Linked into every fuzzer: what the sanitizers are not to report, because it happens inside
// Debian's libraries, out of our code's reach (each found by the fuzzers, named below, and listed
// as open in docs/results.md, "Fuzzing"). Allocations and accesses of our own code stay checked.

// Leaks on the libraries' own error paths, where no caller can free anything
// (fuzz/regressions/{obj,assimp,shape}). Matched by the module that allocated: these libraries
// are built without frame pointers, so the stack LeakSanitizer records ends in them, before any
// caller's name.
extern "C" const char* __lsan_default_suppressions() {
  return
      // Assimp's importers (OBJ, X3D) give up on a bad file without freeing what they had built;
      // the Importer that load_mesh destroys does not own it.
      "leak:libassimp.so\n"
      // HDF5's H5Fopen keeps 56 bytes of a corrupt file's superblock when it fails (and returns
      // no file id that hdf5_file.cpp could close).
      "leak:libhdf5_serial.so\n";
}

// HDF5 1.10.8 copies a variable-length string out of a file's global heap with the length the
// file states, without checking it against the heap collection it read: a corrupt heap makes
// H5Aread read past a heap buffer (memcpy in H5HG_read; fuzz/known/shape). Only newer HDF5 checks
// this; our reader cannot see the heap through HDF5's API. The store writes fixed-length strings
// now, so only files written before, or damaged into variable-length types, reach it. Not
// reported, so that the shape fuzzer can look for anything else; the defect stays open.
extern "C" const char* __asan_default_suppressions() { return "interceptor_via_lib:libhdf5_serial.so\n"; }

// A request for more memory than exists gets a null pointer, as from glibc's malloc, instead of
// ending the process: the libraries check for it (HDF5 asks for 2^60 bytes for a corrupt
// dataset's size, fuzz/known/shape, and reports an error when refused).
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1"; }
