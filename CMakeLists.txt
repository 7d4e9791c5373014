# furlab: real-time shell fur, tuned live. Top-level build: one static library per
# module (io, params, renderer, live, ui, presets, app), the furlab executable, and the tests.
cmake_minimum_required(VERSION 3.25)
project(furlab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
include(GNUInstallDirs)

option(FURLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FURLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
find_package(glm REQUIRED)

# Where the shader files are found at run time when --shaders is not given: the
# source tree first (a developer's build), then the installed data directory.
set(FURLAB_SOURCE_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders")
set(FURLAB_INSTALL_SHADER_DIR "${CMAKE_INSTALL_FULL_DATADIR}/furlab/shaders")

add_subdirectory(io)
add_subdirectory(params)
add_subdirectory(geometry)
add_subdirectory(assets)
add_subdirectory(groom)
add_subdirectory(renderer)
add_subdirectory(live)
add_subdirectory(ui)
add_subdirectory(presets)
add_subdirectory(app)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

install(DIRECTORY shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/furlab/shaders)
install(DIRECTORY presets/library/ DESTINATION ${CMAKE_INSTALL_DATADIR}/furlab/presets)
