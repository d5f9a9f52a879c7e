# A downstream project that uses an installed mdock through find_package.
cmake_minimum_required(VERSION 3.22)
project(mdock_consumer LANGUAGES CXX)
find_package(mdock REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mdock::core mdock::config)
