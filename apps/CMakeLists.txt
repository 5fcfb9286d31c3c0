find_package(CLI11 CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
add_subdirectory(preprocess)
add_subdirectory(fit)
