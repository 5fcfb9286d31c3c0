add_executable(auv-svr main.cpp)
target_include_directories(auv-svr PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
target_link_libraries(auv-svr PRIVATE auvnet::svr auvnet::texture auvnet::common opencv_imgcodecs CLI11::CLI11
  spdlog::spdlog)
install(TARGETS auv-svr RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
