cmake_minimum_required(VERSION 3.22)
project(cargodyn VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unknown-pragmas)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# One static library per subsystem, linked only to what it may depend on (architecture.md), so the
# one-way dependencies are enforced by the linker as well as by review. A subsystem may be split
# into a base part (files listed in BASE) with fewer dependencies.
function(cargodyn_library target folder)
  cmake_parse_arguments(arg "" "" "FILES;EXCLUDE;DEPS" ${ARGN})
  if(arg_FILES)
    set(sources "")
    foreach(f ${arg_FILES})
      list(APPEND sources ${PROJECT_SOURCE_DIR}/src/cargodyn/${folder}/${f}.cpp)
    endforeach()
  else()
    file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cargodyn/${folder}/*.cpp)
    foreach(f ${arg_EXCLUDE})
      list(FILTER sources EXCLUDE REGEX "/${f}\\.cpp$")
    endforeach()
  endif()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${arg_DEPS})
  set_target_properties(${target} PROPERTIES LINKER_LANGUAGE CXX)
endfunction()

set(io_base_files csv_writer json_writer run_directory)
set(toml_files table_reader)
cargodyn_library(cargodyn_core core DEPS Eigen3::Eigen fmt::fmt OpenMP::OpenMP_CXX)
cargodyn_library(cargodyn_io_base io FILES ${io_base_files} DEPS cargodyn_core)
cargodyn_library(cargodyn_toml scenario FILES ${toml_files} DEPS cargodyn_core PkgConfig::TOMLPP)
cargodyn_library(cargodyn_particles particles DEPS cargodyn_core)
cargodyn_library(cargodyn_geometry geometry DEPS cargodyn_core)
cargodyn_library(cargodyn_dem dem DEPS cargodyn_particles cargodyn_geometry)
cargodyn_library(cargodyn_cargo cargo DEPS cargodyn_dem)
cargodyn_library(cargodyn_io io EXCLUDE ${io_base_files} DEPS cargodyn_io_base cargodyn_cargo)
cargodyn_library(cargodyn_scenario scenario EXCLUDE ${toml_files} "vehicle_.*"
  DEPS cargodyn_toml cargodyn_cargo)

add_executable(cargodyn ${PROJECT_SOURCE_DIR}/apps/cargodyn/main.cpp)
file(GLOB app_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/cargodyn/*.cpp)
target_sources(cargodyn PRIVATE ${app_sources})
target_link_libraries(cargodyn PRIVATE cargodyn_scenario cargodyn_io CLI11::CLI11)
# The vehicle subsystem (MuJoCo) is added by vehicle/CMakeLists.txt once it exists.
target_compile_definitions(cargodyn PRIVATE
  CARGODYN_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)

# The vehicle side (MuJoCo truck, tyres, driver, manoeuvres): its libraries and tests.
include(${PROJECT_SOURCE_DIR}/cmake/vehicle.cmake OPTIONAL)
