cmake_minimum_required(VERSION 3.25)
project(ambient VERSION 0.1.0 LANGUAGES C CXX)

# one executable, C++20, every dependency from Debian 12 packages
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

include(cmake/warnings.cmake)

# the layers, lowest first; a layer links only the layers below it
add_subdirectory(src/sim)
add_subdirectory(src/scene)
add_subdirectory(src/image)
add_subdirectory(src/viz)
add_subdirectory(src/render)
add_subdirectory(src/output)
add_subdirectory(src/app)

option(AMBIENT_BUILD_TESTS "Build the tests" ON)
if(AMBIENT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
