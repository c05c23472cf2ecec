# A downstream project of an installed haff (tests/install/check_install.py builds it).
cmake_minimum_required(VERSION 3.25)
project(haff_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(haff 0.1 REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE haff::md haff::theory haff::validation)
