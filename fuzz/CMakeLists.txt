# The fuzzers of issue 21 (fuzz/README.md). This file serves two trees:
#  - the fuzz tree (AUVNET_FUZZ, clang-16): each fuzz_NAME.cpp becomes a libFuzzer program
#    NAME_fuzzer over the instrumented libraries, and make_seeds writes the seed corpora generated
#    from data/samples into seeds/NAME;
#  - the main build (tests on): each becomes NAME_replay (replay_main.cpp), and ctest replays the
#    seeds and every kept crash input (fuzz_replay_NAME), then runs the fuzz tree's fuzzer for a
#    few seconds (fuzz_smoke_NAME, skipped with its reason when the fuzz tree is not built).
if(NOT TARGET auvnet::geometry)
  return()  # a learner-only build
endif()
find_package(nlohmann_json CONFIG REQUIRED)
find_package(nanoflann CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)
find_package(tomlplusplus CONFIG REQUIRED)

# Seed corpora made from data/samples (make_seeds.cpp): small files, written into the build tree.
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE auvnet::geometry assimp::assimp opencv_imgcodecs opencv_imgproc
  nlohmann_json::nlohmann_json)
target_compile_options(fuzz_make_seeds PRIVATE -Wall -Wextra)
set(AUVNET_FUZZ_SEEDS ${CMAKE_CURRENT_BINARY_DIR}/seeds)

set(AUVNET_FUZZERS)
# auvnet_fuzzer(NAME [LIBRARIES targets...] [WITHOUT_LIBRARY sources... INCLUDES dirs... LINK targets...])
# LIBRARIES: what the fuzzer calls. Where one of them is not built (the fuzz tree without Torch
# builds only the geometry layer), the parser's own source files of that library are compiled in
# instead: WITHOUT_LIBRARY lists them, with the include folders and libraries they need. They are
# the library's files themselves, so the fuzzer exercises the same code.
function(auvnet_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBRARIES;WITHOUT_LIBRARY;INCLUDES;LINK" ${ARGN})
  set(sources fuzz_${name}.cpp)
  set(libraries auvnet::geometry)
  foreach(library IN LISTS F_LIBRARIES)
    if(TARGET ${library})
      list(APPEND libraries ${library})
    else()
      list(TRANSFORM F_WITHOUT_LIBRARY PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE parser_sources)
      list(APPEND sources ${parser_sources})
      list(APPEND libraries ${F_LINK})
    endif()
  endforeach()
  list(TRANSFORM F_INCLUDES PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE includes)
  if(AUVNET_FUZZ)
    set(target ${name}_fuzzer)
    add_executable(${target} ${sources} sanitizer_suppressions.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target ${name}_replay)
    add_executable(${target} ${sources} replay_main.cpp)
  endif()
  # One file per fuzzer: a unity batch would gain nothing and merge the parsers' anonymous namespaces.
  set_target_properties(${target} PROPERTIES UNITY_BUILD OFF)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${includes})
  target_link_libraries(${target} PRIVATE ${libraries} opencv_core)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  set(AUVNET_FUZZERS ${AUVNET_FUZZERS} ${name} PARENT_SCOPE)
endfunction()

# The geometry layer: mesh import (OBJ + MTL, PLY, glTF/GLB, Assimp's other formats), textures,
# the dataset store (HDF5 shape files, manifest.json) and the presets' [dataset] table.
foreach(name obj ply gltf assimp texture shape manifest dataset_preset)
  auvnet_fuzzer(${name})
endforeach()
# Part labels (lib/eval) and checkpoint checksums (lib/learn): parsers without Torch in libraries
# that need it.
auvnet_fuzzer(part_labels LIBRARIES auvnet::eval
  WITHOUT_LIBRARY lib/eval/src/part_labels.cpp lib/eval/src/nearest.cpp
  INCLUDES lib/eval/include lib/eval/src LINK nanoflann::nanoflann nlohmann_json::nlohmann_json)
auvnet_fuzzer(checkpoint_zip LIBRARIES auvnet::learn
  WITHOUT_LIBRARY lib/learn/src/zip_checksums.cpp INCLUDES lib/learn/include)
auvnet_fuzzer(run_files LIBRARIES auvnet::learn_io
  WITHOUT_LIBRARY lib/learn/io/src/run_files.cpp INCLUDES lib/learn/include lib/learn/io/src
  LINK nlohmann_json::nlohmann_json)
auvnet_fuzzer(chart_frames LIBRARIES auvnet::texture
  WITHOUT_LIBRARY lib/texture/src/chart_frames_file.cpp INCLUDES lib/texture/include
  LINK nlohmann_json::nlohmann_json)
# The preset's header holds Torch's types (TrainingOptions): its files are compiled with
# LibTorch's headers and the fuzzer links LibTorch, uninstrumented.
if(TARGET torch)
  auvnet_fuzzer(learn_preset LIBRARIES auvnet::learn_io
    WITHOUT_LIBRARY lib/learn/io/src/preset_file.cpp lib/learn/io/src/text_file.cpp lib/learn/src/model_options.cpp
                    lib/learn/src/precision.cpp lib/learn/src/schedule.cpp
    INCLUDES lib/learn/include lib/learn/io/include lib/learn/io/src LINK torch auvnet::common tomlplusplus::tomlplusplus)
endif()

# Where each fuzzer's inputs are: the generated seeds, the committed hand-made seeds
# (corpus/NAME) and the kept crash inputs (regressions/NAME), and for the presets the real ones.
set(AUVNET_GENERATED_SEEDS obj ply gltf assimp texture shape manifest part_labels)  # what make_seeds writes
function(auvnet_fuzz_inputs name seeds out)
  set(folders)
  if(name IN_LIST AUVNET_GENERATED_SEEDS)
    list(APPEND folders ${seeds}/${name})
  endif()
  foreach(folder corpus/${name} regressions/${name})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
      list(APPEND folders ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
    endif()
  endforeach()
  if(name STREQUAL "dataset_preset" OR name STREQUAL "learn_preset")
    list(APPEND folders ${PROJECT_SOURCE_DIR}/data/configs)
  endif()
  set(${out} ${folders} PARENT_SCOPE)
endfunction()

if(AUVNET_FUZZ)
  # The seeds are made as part of the build, so the fuzz tree is ready to run once built.
  add_custom_command(OUTPUT ${AUVNET_FUZZ_SEEDS}/made
    COMMAND fuzz_make_seeds ${PROJECT_SOURCE_DIR}/data/samples ${AUVNET_FUZZ_SEEDS}
    COMMAND ${CMAKE_COMMAND} -E touch ${AUVNET_FUZZ_SEEDS}/made
    DEPENDS fuzz_make_seeds COMMENT "Fuzz seeds from data/samples")
  add_custom_target(fuzz_seeds ALL DEPENDS ${AUVNET_FUZZ_SEEDS}/made)
  return()
endif()

# Main build: replay every input (any machine), then a short run of each built fuzzer.
set(AUVNET_FUZZ_TREE ${PROJECT_SOURCE_DIR}/build-fuzz CACHE PATH
  "The fuzz tree whose fuzzers ctest's fuzz_smoke_* tests run (scripts/setup.sh builds it)")
# Mutated inputs per fuzzer in ctest's fuzz_smoke_* tests: a few seconds each on the 2 shared
# cores (docs/results.md, "Fuzzing": the mesh readers run at 15 to 500 inputs a second under ASan,
# the others at thousands), times AUVNET_FUZZ_SMOKE_SCALE.
set(AUVNET_FUZZ_SMOKE_SCALE 1 CACHE STRING "Multiplies the mutated inputs of each fuzz_smoke_* test")
set(AUVNET_FUZZ_SMOKE_RUNS obj=40 ply=500 gltf=1000 assimp=300 shape=150 texture=10000 manifest=8000
    dataset_preset=10000 learn_preset=10000 part_labels=8000 chart_frames=10000 run_files=10000 checkpoint_zip=8000)
add_test(NAME fuzz_seeds COMMAND fuzz_make_seeds ${PROJECT_SOURCE_DIR}/data/samples ${AUVNET_FUZZ_SEEDS})
set_tests_properties(fuzz_seeds PROPERTIES FIXTURES_SETUP fuzz_seeds)
foreach(name IN LISTS AUVNET_FUZZERS)
  auvnet_fuzz_inputs(${name} ${AUVNET_FUZZ_SEEDS} replayed)
  add_test(NAME fuzz_replay_${name} COMMAND ${name}_replay ${replayed})
  set_tests_properties(fuzz_replay_${name} PROPERTIES FIXTURES_REQUIRED fuzz_seeds)
  # The fuzz tree's own seeds (its make_seeds ran when it was built).
  auvnet_fuzz_inputs(${name} ${AUVNET_FUZZ_TREE}/fuzz/seeds fuzzed)
  set(runs ${AUVNET_FUZZ_SMOKE_RUNS})
  list(FILTER runs INCLUDE REGEX "^${name}=")
  string(REGEX REPLACE "^${name}=" "" runs "${runs}")
  math(EXPR runs "${runs} * ${AUVNET_FUZZ_SMOKE_SCALE}")
  add_test(NAME fuzz_smoke_${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh ${AUVNET_FUZZ_TREE}/fuzz/${name}_fuzzer
            ${CMAKE_CURRENT_BINARY_DIR}/smoke/${name} ${runs} ${fuzzed})
  set_tests_properties(fuzz_smoke_${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS fuzz
    TIMEOUT 120)
endforeach()
