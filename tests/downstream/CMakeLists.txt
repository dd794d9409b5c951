# A downstream project of the installed package (tests/downstream/run.cmake builds it in the suite):
#   cmake -S tests/downstream -B build-downstream -DCMAKE_PREFIX_PATH=<erlangen's install prefix>
cmake_minimum_required(VERSION 3.25)
project(erlangen_downstream LANGUAGES CXX)
find_package(erlangen REQUIRED)
add_executable(genus2 main.cpp)
target_link_libraries(genus2 PRIVATE erlangen::erlangen erlangen::generate erlangen::render)
