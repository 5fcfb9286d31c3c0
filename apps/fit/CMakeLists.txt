add_executable(auv-fit main.cpp)
target_include_directories(auv-fit PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
target_link_libraries(auv-fit PRIVATE auvnet::learn_io CLI11::CLI11 spdlog::spdlog)
install(TARGETS auv-fit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
