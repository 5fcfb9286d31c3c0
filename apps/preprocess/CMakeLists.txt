add_executable(auv-preprocess main.cpp)
target_include_directories(auv-preprocess PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
target_link_libraries(auv-preprocess PRIVATE auvnet::geometry auvnet::common CLI11::CLI11 spdlog::spdlog)
install(TARGETS auv-preprocess RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
