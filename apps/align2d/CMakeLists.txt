add_executable(auv-align2d main.cpp)
target_include_directories(auv-align2d PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
target_link_libraries(auv-align2d PRIVATE auvnet::learn_io CLI11::CLI11 spdlog::spdlog)
install(TARGETS auv-align2d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
