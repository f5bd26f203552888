# A project that uses an installed pace: tests/install/install_consumer_test.sh builds it.
# It sets no C++ standard on purpose: pace::anim must bring the C++20 its headers need, and glm.
cmake_minimum_required(VERSION 3.25)
project(pace_consumer LANGUAGES CXX)

find_package(pace REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pace::anim)
