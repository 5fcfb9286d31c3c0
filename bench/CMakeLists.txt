# Benchmarks that print figures for docs/results.md.
option(AUVNET_BUILD_BENCH "Build the benchmark programs" ON)
if(NOT AUVNET_BUILD_BENCH)
  return()
endif()

# Seconds per training step at the reference sizes; LibTorch only, so it builds in a learner-only
# build too (a CUDA machine).
add_executable(train_step train_step.cpp)
target_link_libraries(train_step PRIVATE auvnet::learn)
target_compile_options(train_step PRIVATE -Wall -Wextra)

# The geometry layer is absent from a learner-only build (AUVNET_LEARN_ONLY).
if(NOT TARGET auvnet::geometry)
  return()
endif()
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

# One shape fitted in each precision (issue 8): loss reached and seconds per step.
add_executable(precision_fit precision_fit.cpp)
target_link_libraries(precision_fit PRIVATE auvnet::learn_io auvnet::common CLI11::CLI11)
target_compile_options(precision_fit PRIVATE -Wall -Wextra)

# Simplification and baking over the shared VDrift cars (issue 9), with preview renders.
add_executable(simplify_cars simplify_cars.cpp)
target_link_libraries(simplify_cars PRIVATE auvnet::geometry auvnet::texture auvnet::common opencv_imgproc opencv_imgcodecs CLI11::CLI11)
target_compile_options(simplify_cars PRIVATE -Wall -Wextra)

# Aligned texture export over a run's cars (issue 5): time and fidelity, raster against splat.
add_executable(export_cars export_cars.cpp)
target_link_libraries(export_cars PRIVATE auvnet::texture auvnet::geometry auvnet::common CLI11::CLI11)
target_compile_options(export_cars PRIVATE -Wall -Wextra)

# The fold-free step over a run's cars (issue 17): flipped area, overlap, displacement, seconds.
if(TARGET auvnet::eval)
  add_executable(untangle_cars untangle_cars.cpp)
  target_link_libraries(untangle_cars PRIVATE auvnet::eval auvnet::texture auvnet::geometry CLI11::CLI11)
  target_compile_options(untangle_cars PRIVATE -Wall -Wextra)
endif()

# Texture synthesis (issue 18): KID, memorisation and diversity of auv-synth's models on held-out cars.
if(TARGET auvnet::synth)
  add_executable(synth_quality synth_quality.cpp)
  target_link_libraries(synth_quality PRIVATE auvnet::synth auvnet::texture auvnet::common opencv_imgproc opencv_imgcodecs CLI11::CLI11)
  target_compile_options(synth_quality PRIVATE -Wall -Wextra)
endif()
