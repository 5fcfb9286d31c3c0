# Included by the top-level CMakeLists.txt when AUVNET_FUZZ is on, before the libraries: every
# library of the fuzz tree is compiled with libFuzzer's coverage hooks and AddressSanitizer and
# UBSan checks; fuzz/CMakeLists.txt links each fuzzer with -fsanitize=fuzzer,... (its main()).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR CMAKE_CXX_COMPILER_VERSION VERSION_LESS 16)
  message(FATAL_ERROR "AUVNET_FUZZ needs clang 16 (Debian 12: apt-get install clang-16 libclang-rt-16-dev), "
    "configured with -DCMAKE_C_COMPILER=clang-16 -DCMAKE_CXX_COMPILER=clang++-16; this is "
    "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
endif()
# A second tree may trade AddressSanitizer for speed (-DAUVNET_FUZZ_SANITIZERS=undefined): Assimp's
# OBJ reader fills a fresh 16 MB buffer for every file, which ASan's allocator maps and page-faults
# anew each time, where glibc's malloc reuses it. What that tree misses is said in fuzz/README.md.
set(AUVNET_FUZZ_SANITIZERS address,undefined CACHE STRING
  "sanitizers of the fuzz tree: address,undefined (the default) or undefined (throughput runs)")
set(AUVNET_SANITIZERS ${AUVNET_FUZZ_SANITIZERS})
# -fno-sanitize-recover: UBSan stops at the first undefined behaviour, so libFuzzer sees a crash
# and keeps the input, instead of a message scrolling by. -UNDEBUG keeps assert() and Eigen's
# index checks on whatever the build type; -O1 and line tables only keep the build quick while the
# stack traces still name files and lines.
add_compile_options(-fsanitize=fuzzer-no-link,${AUVNET_SANITIZERS} -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -O1 -gline-tables-only -UNDEBUG)
add_link_options(-fsanitize=${AUVNET_SANITIZERS})
