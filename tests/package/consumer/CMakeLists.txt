# A project of its own that uses an installed bitsim: find_package(bitsim) and the library API.
# tests/cli/install.sh builds it against a prefix `cmake --install` filled.
cmake_minimum_required(VERSION 3.18)
project(bitsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(bitsim 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE bitsim::engines bitsim::core)
