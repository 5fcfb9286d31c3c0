add_executable(auv-export main.cpp)
target_include_directories(auv-export PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
target_link_libraries(auv-export PRIVATE auvnet::texture auvnet::common CLI11::CLI11 spdlog::spdlog)
install(TARGETS auv-export RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
