# libFuzzer harnesses over the description loader and the expression parser (scripts/fuzz.sh).
# A project of its own, built with clang into build-fuzz:
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14
cmake_minimum_required(VERSION 3.25)
project(mechgen_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: -DCMAKE_CXX_COMPILER=clang++-14")
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8)
find_package(yaml-cpp REQUIRED)

set(sanitize -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(generator ${CMAKE_CURRENT_SOURCE_DIR}/../generator)
# The loader and the parser, instrumented (fuzzer-no-link: coverage without a second main).
include(${generator}/loader_sources.cmake)
list(TRANSFORM MECHGEN_LOADER_SOURCES PREPEND ${generator}/)
add_library(fuzz_loader STATIC ${MECHGEN_LOADER_SOURCES})
target_include_directories(fuzz_loader PUBLIC ${generator})
target_link_libraries(fuzz_loader PUBLIC PkgConfig::GINAC yaml-cpp)
target_compile_options(fuzz_loader PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

foreach(name fuzz_description fuzz_expression)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fuzz_loader)
  target_compile_options(${name} PRIVATE ${sanitize})
  target_link_options(${name} PRIVATE ${sanitize})
endforeach()
