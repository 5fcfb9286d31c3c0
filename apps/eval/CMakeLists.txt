add_executable(auv-eval main.cpp)
target_include_directories(auv-eval PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
target_link_libraries(auv-eval PRIVATE auvnet::eval auvnet::texture auvnet::common CLI11::CLI11 spdlog::spdlog)
install(TARGETS auv-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
