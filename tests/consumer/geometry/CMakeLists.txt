# A separate project, as a mesh tool would be: it finds only the installed geometry component, and
# the test configures it with Torch hidden (CMAKE_DISABLE_FIND_PACKAGE_Torch), so that component
# must not need LibTorch.
cmake_minimum_required(VERSION 3.25)
project(auvnet_geometry_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(auvnet 0.1 REQUIRED COMPONENTS geometry)
if(TARGET auvnet::learn)
  message(FATAL_ERROR "COMPONENTS geometry loaded the learner's targets too")
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE auvnet::geometry)
