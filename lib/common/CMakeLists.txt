# auvnet::common — header-only helpers shared by every layer, with no dependencies, so that the
# learner can also be built alone (AUVNET_LEARN_ONLY).
add_library(auvnet_common INTERFACE)
add_library(auvnet::common ALIAS auvnet_common)
set_target_properties(auvnet_common PROPERTIES EXPORT_NAME common)
target_include_directories(auvnet_common INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS auvnet_common EXPORT auvnet_commonTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
