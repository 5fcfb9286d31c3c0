# auvnet::learn — the LibTorch learner: the boxes of the paper's Fig. 4, losses, schedule, trainer.
# Needs only LibTorch (and auvnet::common), so it builds alone on a machine with a CUDA LibTorch:
# cmake -DAUVNET_LEARN_ONLY=ON -DTorch_DIR=... (see CONTRIBUTING.md).
add_library(auvnet_learn SHARED
  src/auv_net.cpp
  src/basis_generator.cpp
  src/batch.cpp
  src/encoder.cpp
  src/losses.cpp
  src/masker.cpp
  src/mlp.cpp
  src/model_options.cpp
  src/schedule.cpp
  src/trainer.cpp
  src/training_shape.cpp
  src/uv_mapper.cpp
)
add_library(auvnet::learn ALIAS auvnet_learn)
set_target_properties(auvnet_learn PROPERTIES EXPORT_NAME learn
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(auvnet_learn PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(auvnet_learn PRIVATE -Wall -Wextra)
target_link_libraries(auvnet_learn PUBLIC torch auvnet::common)
install(TARGETS auvnet_learn EXPORT auvnetTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
