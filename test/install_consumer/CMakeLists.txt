# A tiny outside project: finds the installed package and links its target.
cmake_minimum_required(VERSION 3.16)
project(psx_install_consumer LANGUAGES CXX)
find_package(CGAL_Point_set_processing_ext REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Point_set_processing_ext)
