add_executable(auv-transfer main.cpp)
target_include_directories(auv-transfer PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
target_link_libraries(auv-transfer PRIVATE auvnet::texture auvnet::learn auvnet::geometry CLI11::CLI11 spdlog::spdlog opencv_imgcodecs)
install(TARGETS auv-transfer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
