# naowbc._core, the compiled WBOSC core and orientation EKF (cpp/), built by scikit-build-core.
# Pinocchio is used header-only: its headers, Boost's and Eigen's come from the cmeel
# wheels the build environment installs (pin, cmeel-eigen; pyproject.toml), and no
# libpinocchio is linked. No -march: the wheel runs on any x86-64 CPU.
cmake_minimum_required(VERSION 3.18...3.30)
project(naowbc_core LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Python 3.10 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT COMMAND_ERROR_IS_FATAL ANY)
find_package(nanobind CONFIG REQUIRED)

# the cmeel prefixes on the build environment's path (one line each)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -m cmeel cmake
  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE CMEEL_PREFIXES ERROR_QUIET
  COMMAND_ERROR_IS_FATAL ANY)
string(REPLACE ":" ";" CMEEL_PREFIXES "${CMEEL_PREFIXES}")
string(REPLACE "\n" ";" CMEEL_PREFIXES "${CMEEL_PREFIXES}")
foreach(prefix IN LISTS CMEEL_PREFIXES)
  list(APPEND CMEEL_INCLUDE_HINTS "${prefix}/include" "${prefix}/include/eigen3")
endforeach()
find_path(PINOCCHIO_INCLUDE_DIR pinocchio/config.hpp HINTS ${CMEEL_INCLUDE_HINTS} REQUIRED NO_DEFAULT_PATH)
find_path(EIGEN_INCLUDE_DIR Eigen/Core HINTS ${CMEEL_INCLUDE_HINTS} REQUIRED NO_DEFAULT_PATH)
find_path(BOOST_INCLUDE_DIR boost/version.hpp HINTS ${CMEEL_INCLUDE_HINTS} REQUIRED NO_DEFAULT_PATH)
message(STATUS "naowbc._core: pinocchio ${PINOCCHIO_INCLUDE_DIR}, eigen ${EIGEN_INCLUDE_DIR}")

# NOMINSIZE: optimise for speed (-O3 of the Release build), not nanobind's default -Os
nanobind_add_module(_core NOMINSIZE cpp/core.cpp cpp/model.cpp cpp/ekf.cpp cpp/plant.cpp)
target_include_directories(_core SYSTEM PRIVATE
  ${PINOCCHIO_INCLUDE_DIR} ${EIGEN_INCLUDE_DIR} ${BOOST_INCLUDE_DIR})
# what Pinocchio's own CMake target asks of its users (pinocchioTargets.cmake); without
# PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION the algorithms are compiled here from the headers
target_compile_definitions(_core PRIVATE
  BOOST_MPL_LIMIT_LIST_SIZE=30 BOOST_MPL_LIMIT_VECTOR_SIZE=30
  BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS BOOST_FUSION_INVOKE_MAX_ARITY=12)
install(TARGETS _core LIBRARY DESTINATION naowbc)
