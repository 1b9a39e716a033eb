# A third-party drag law built against an installed ovoid.
cmake_minimum_required(VERSION 3.20)
project(ovoid_stokes_plugin LANGUAGES CXX)
find_package(ovoid REQUIRED)
ovoid_add_plugin(stokes SOURCES stokes.cpp)
