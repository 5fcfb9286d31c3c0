add_executable(auv-synth main.cpp)
target_include_directories(auv-synth PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
target_link_libraries(auv-synth PRIVATE auvnet::synth auvnet::common CLI11::CLI11 spdlog::spdlog)
install(TARGETS auv-synth RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
