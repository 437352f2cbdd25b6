# Unit tests of the rbfQuaternion core (plain C++: Eigen, nanoflann, no
# OpenFOAM), with GoogleTest through CTest.
#
#     cmake -S tests -B build/tests && cmake --build build/tests && \
#     ctest --test-dir build/tests --output-on-failure
#
# (tests/Alltest does this.)

cmake_minimum_required(VERSION 3.13)
project(rbfQuaternionCoreTests CXX)

set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)

set(CORE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../src/core)

# Every core source: the same files wmake compiles into the library.
# An OBJECT library, so that self-registering kernels and weights are never
# dropped by the linker.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CORE_DIR}/*.C)
file(GLOB_RECURSE CORE_HEADERS CONFIGURE_DEPENDS ${CORE_DIR}/*.H)
set(CORE_INCLUDE_DIRS "")
foreach(h ${CORE_HEADERS})
    get_filename_component(d ${h} DIRECTORY)
    list(APPEND CORE_INCLUDE_DIRS ${d})
endforeach()
list(REMOVE_DUPLICATES CORE_INCLUDE_DIRS)

add_library(rbfqCore OBJECT ${CORE_SOURCES})
target_include_directories(rbfqCore PUBLIC ${CORE_INCLUDE_DIRS}
    ${NANOFLANN_INCLUDE_DIR})
target_link_libraries(rbfqCore PUBLIC Eigen3::Eigen)
target_compile_options(rbfqCore PRIVATE -Wall -Wextra)

file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.C)
add_executable(coreTests ${UNIT_SOURCES} $<TARGET_OBJECTS:rbfqCore>)
target_include_directories(coreTests PRIVATE ${CORE_INCLUDE_DIRS}
    ${NANOFLANN_INCLUDE_DIR})
target_link_libraries(coreTests PRIVATE Eigen3::Eigen GTest::gtest GTest::gtest_main
    Threads::Threads)

enable_testing()
include(GoogleTest)
gtest_discover_tests(coreTests DISCOVERY_TIMEOUT 60)
