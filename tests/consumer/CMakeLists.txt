# A separate project, as another mesh tool would be: it finds the installed auvnet package.
cmake_minimum_required(VERSION 3.25)
project(auvnet_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(auvnet 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE auvnet::geometry)
