cmake_minimum_required(VERSION 3.20)
project(ovoid VERSION 0.1.0 DESCRIPTION "CFD-DEM for ellipsoidal particles" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OVOID_TESTS "Build the tests" ON)
set(OVOID_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined")

include(GNUInstallDirs)
# One layout for the build tree and the install: bin/ovoid finds its plugins
# in ../lib/ovoid/plugins without any flag or variable.
set(OVOID_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/ovoid/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(OVOID_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${OVOID_PLUGIN_SUBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem program_options)
find_package(spdlog REQUIRED)
find_package(OpenMP REQUIRED)
# nlohmann-json (Debian nlohmann-json3-dev) writes and reads summary.json, the plugin
# listings and the test checks: a small, well-kept header library beats a hand-made JSON writer.
find_package(nlohmann_json 3 REQUIRED)
include(cmake/ovoidPetsc.cmake)

add_compile_options(-Wall -Wextra -Wpedantic)
# ovoid never reads errno after a math call; without this, every std::sqrt is
# a branch to the library for negative input, which keeps the contact laws'
# batch loops from running in vector lanes.
add_compile_options(-fno-math-errno)
# The contact and rotation loops gain 10-15 % from the machine's own vector
# instructions and FMA (docs/performance.md). Turn off for a binary that must
# run on other x86-64 machines (a package).
option(OVOID_NATIVE "compile for the build machine's instruction set (-march=native)" ON)
if(OVOID_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native OVOID_HAS_MARCH_NATIVE)
  if(OVOID_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()
if(OVOID_SANITIZE)
  add_compile_options(-fsanitize=${OVOID_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${OVOID_SANITIZE})
endif()

include(cmake/ovoidPlugin.cmake)
if(OVOID_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(cmake/ovoidTesting.cmake)
endif()

add_subdirectory(kernel)

# Every plugin folder with a CMakeLists.txt is one plugin: adding a model is
# copying a folder, with no edit here.
file(GLOB OVOID_PLUGIN_DIRS LIST_DIRECTORIES true
     "${PROJECT_SOURCE_DIR}/plugins/*/*/CMakeLists.txt")
list(SORT OVOID_PLUGIN_DIRS)
foreach(listfile IN LISTS OVOID_PLUGIN_DIRS)
  get_filename_component(dir "${listfile}" DIRECTORY)
  add_subdirectory("${dir}")
endforeach()

if(OVOID_TESTS)
  add_subdirectory(tests)
  # The unit and integration tests alone (scripts/sanitize.sh builds just these).
  ovoid_tests_target(ovoid_unit_integration_tests unit integration)
endif()

# Benchmarks: executables that print figures (never timed tests).
file(GLOB OVOID_BENCH_DIRS "${PROJECT_SOURCE_DIR}/bench/*/CMakeLists.txt")
foreach(listfile IN LISTS OVOID_BENCH_DIRS)
  get_filename_component(dir "${listfile}" DIRECTORY)
  add_subdirectory("${dir}")
endforeach()

# CMake package for out-of-tree plugins: find_package(ovoid) + ovoid_add_plugin().
include(CMakePackageConfigHelpers)
set(OVOID_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/ovoid")
install(EXPORT ovoidTargets NAMESPACE ovoid:: DESTINATION "${OVOID_CMAKE_DIR}")
configure_package_config_file(cmake/ovoidConfig.cmake.in
  "${PROJECT_BINARY_DIR}/ovoidConfig.cmake" INSTALL_DESTINATION "${OVOID_CMAKE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/ovoidConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/ovoidConfig.cmake" "${PROJECT_BINARY_DIR}/ovoidConfigVersion.cmake"
  cmake/ovoidPlugin.cmake DESTINATION "${OVOID_CMAKE_DIR}")
install(DIRECTORY sims/ DESTINATION "${CMAKE_INSTALL_DATADIR}/ovoid/sims")
