# A separate project that uses every layer of the installed package (no COMPONENTS: all of them).
cmake_minimum_required(VERSION 3.25)
project(auvnet_full_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(auvnet 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE auvnet::eval auvnet::learn_io auvnet::learn)
