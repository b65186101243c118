# A project using an installed whirl: find_package and one target linked to whirl::whirl.
cmake_minimum_required(VERSION 3.20)
project(whirl_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(whirl 0.1 CONFIG REQUIRED)
add_executable(onset onset.cc)
target_link_libraries(onset PRIVATE whirl::whirl)
