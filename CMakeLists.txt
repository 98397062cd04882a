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
# every library also goes into the cargo FMU's shared objects (fmu/), so all code is
# position-independent; without semantic interposition (nothing of ours is meant to be
# interposed) GCC optimises it as it does code for an executable (docs/benchmarks.md, "The cargo
# FMU"). Not hidden symbols throughout: OpenVDB's templates instantiated hidden in the
# free-surface code crash it; the FMU's binaries hide everything with --exclude-libs instead.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
add_compile_options(-Wall -Wextra -Wno-unknown-pragmas)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)  # FMU archives
find_package(pugixml REQUIRED)                             # FMU model descriptions

# One static library per subsystem, linked only to what it may depend on (architecture.md), so the
# one-way dependencies are enforced by the linker as well as by review. A subsystem may be split
# into a base part (files listed in BASE) with fewer dependencies.
function(cargodyn_library target folder)
  cmake_parse_arguments(arg "" "" "FILES;EXCLUDE;DEPS" ${ARGN})
  if(arg_FILES)
    set(sources "")
    foreach(f ${arg_FILES})
      if(EXISTS ${PROJECT_SOURCE_DIR}/src/cargodyn/${folder}/${f}.cpp)
        list(APPEND sources ${PROJECT_SOURCE_DIR}/src/cargodyn/${folder}/${f}.cpp)
      endif()
    endforeach()
  else()
    file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cargodyn/${folder}/*.cpp)
    foreach(f ${arg_EXCLUDE})
      list(FILTER sources EXCLUDE REGEX "/${f}\\.cpp$")
    endforeach()
  endif()
  if(NOT sources)  # a subsystem that is headers only (so far)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${target} INTERFACE ${arg_DEPS})
    return()
  endif()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${arg_DEPS})
  set_target_properties(${target} PROPERTIES LINKER_LANGUAGE CXX)
endfunction()

set(io_base_files csv_writer json_writer run_directory vtk_writer)
set(toml_files table_reader)
cargodyn_library(cargodyn_core core DEPS Eigen3::Eigen fmt::fmt OpenMP::OpenMP_CXX)
include(GNUInstallDirs)
target_compile_definitions(cargodyn_core PRIVATE
  CARGODYN_SOURCE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools"
  CARGODYN_INSTALLED_TOOLS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/cargodyn/tools")
cargodyn_library(cargodyn_io_base io FILES ${io_base_files} DEPS cargodyn_core)
# io_base needs only core; vtk_writer takes plain spans
cargodyn_library(cargodyn_toml scenario FILES ${toml_files} DEPS cargodyn_core PkgConfig::TOMLPP)
cargodyn_library(cargodyn_particles particles DEPS cargodyn_core)
cargodyn_library(cargodyn_geometry geometry DEPS cargodyn_core)
cargodyn_library(cargodyn_dem dem DEPS cargodyn_particles cargodyn_geometry)
# the batched pair law: no fused multiply-add (each SIMD lane rounds as the scalar loop does, the
# two are tested bit for bit) and no errno from sqrt (so that it vectorises)
set_source_files_properties(src/cargodyn/dem/pair_batch.cpp
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
cargodyn_library(cargodyn_sph sph DEPS cargodyn_particles cargodyn_geometry)
# OpenVDB (libopenvdb-dev) for the liquid's free-surface mesh in the output, found by hand (its
# FindOpenVDB module wants Boost components we do not use); without it the rest builds and
# extract_free_surface() says what is missing
find_path(OPENVDB_INCLUDE_DIR openvdb/openvdb.h)
find_library(OPENVDB_LIBRARY openvdb)
find_library(TBB_LIBRARY tbb)
find_library(IMATH_LIBRARY NAMES Imath-3_1 Imath)
if(OPENVDB_INCLUDE_DIR AND OPENVDB_LIBRARY AND TBB_LIBRARY AND IMATH_LIBRARY)
  target_include_directories(cargodyn_sph SYSTEM PRIVATE ${OPENVDB_INCLUDE_DIR})
  target_link_libraries(cargodyn_sph PRIVATE ${OPENVDB_LIBRARY} ${TBB_LIBRARY} ${IMATH_LIBRARY})
  target_compile_definitions(cargodyn_sph PRIVATE CARGODYN_HAVE_OPENVDB)
else()
  message(STATUS "OpenVDB not found: no free-surface meshes (scripts/install-deps installs it)")
endif()
# cargo: the cargo interface, the engines' wrappers, fills and motions (base); the cargo models
# that save their state as checkpoints sit above io (cargo_models)
set(cargo_model_files granular_cargo_model liquid_cargo_model)
cargodyn_library(cargodyn_cargo cargo EXCLUDE ${cargo_model_files} DEPS cargodyn_dem cargodyn_sph cargodyn_io_base)
# fmi: an FMI 3.0 / 2.0 importer (archives, model descriptions, the binary's C API)
cargodyn_library(cargodyn_fmi fmi DEPS cargodyn_core PkgConfig::LIBZIP pugixml::pugixml ${CMAKE_DL_LIBS})
cargodyn_library(cargodyn_cosim cosim DEPS cargodyn_cargo cargodyn_vehicle cargodyn_fmi)
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)
target_include_directories(cargodyn_cosim PUBLIC ${ASIO_INCLUDE_DIR})
cargodyn_library(cargodyn_io io EXCLUDE ${io_base_files} DEPS cargodyn_io_base cargodyn_cargo)
cargodyn_library(cargodyn_cargo_models cargo FILES ${cargo_model_files} DEPS cargodyn_cargo cargodyn_io)
cargodyn_library(cargodyn_scenario scenario EXCLUDE ${toml_files} "vehicle_.*"
  DEPS cargodyn_toml cargodyn_cargo cargodyn_vehicle_scenario)

# from a scenario to its runnable cargo (settled state, cache, cargo model): every entry point's
cargodyn_library(cargodyn_setup setup DEPS cargodyn_scenario cargodyn_cargo_models)

# fmu: the scenario's cargo as a co-simulation FMU (docs/fmu.md): the instance and the builder in
# a library, and one shared object per FMI version, whose only exported symbols are the
# standard's functions; -z nodelete keeps it loaded after dlclose, as OpenMP's worker threads
# (libgomp's pool) outlive an instance
cargodyn_library(cargodyn_fmu fmu EXCLUDE fmi3_functions fmi2_functions DEPS cargodyn_setup cargodyn_fmi)
set(fmu_binary_dir ${CMAKE_BINARY_DIR}/lib/cargodyn)
foreach(version 3 2)
  add_library(cargodyn_cargo_fmi${version} MODULE ${PROJECT_SOURCE_DIR}/src/cargodyn/fmu/fmi${version}_functions.cpp)
  target_link_libraries(cargodyn_cargo_fmi${version} PRIVATE cargodyn_fmu)
  set_target_properties(cargodyn_cargo_fmi${version} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY ${fmu_binary_dir})
  # the run path $ORIGIN (as DT_RPATH, which also serves the libraries' own dependencies) finds
  # the libraries `cargodyn fmu --portable` puts beside the binary; without them, the system's
  target_link_options(cargodyn_cargo_fmi${version} PRIVATE
    -Wl,--exclude-libs,ALL -Wl,-z,nodelete -Wl,--no-undefined -Wl,--as-needed -Wl,--disable-new-dtags)
  set_target_properties(cargodyn_cargo_fmi${version} PROPERTIES BUILD_RPATH "\$ORIGIN")
endforeach()

# the program's subcommands as a library (apps/cargodyn but main.cpp), which the program and the
# Python module (python/) both call
file(GLOB app_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/cargodyn/*.cpp)
list(FILTER app_sources EXCLUDE REGEX "/main\\.cpp$")
# the version and the commit the program is built from, refreshed at every build
set(version_source ${CMAKE_BINARY_DIR}/generated/version.cpp)
add_custom_target(cargodyn_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${version_source}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${version_source})
add_library(cargodyn_app STATIC ${app_sources} ${version_source})
target_include_directories(cargodyn_app PUBLIC ${PROJECT_SOURCE_DIR}/apps/cargodyn)
add_dependencies(cargodyn_app cargodyn_version)
target_link_libraries(cargodyn_app PUBLIC cargodyn_setup cargodyn_fmu)

add_executable(cargodyn ${PROJECT_SOURCE_DIR}/apps/cargodyn/main.cpp)
target_link_libraries(cargodyn PRIVATE cargodyn_app CLI11::CLI11)
# `cargodyn fmu` packs these; they sit in lib/cargodyn beside the program (fmu_binary_dir)
add_dependencies(cargodyn cargodyn_cargo_fmi3 cargodyn_cargo_fmi2)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)

# The vehicle side (MuJoCo truck, tyres, driver, manoeuvres): its libraries and tests.
include(${PROJECT_SOURCE_DIR}/cmake/vehicle.cmake)
target_link_libraries(cargodyn_app PUBLIC cargodyn_vehicle_scenario cargodyn_cosim)

# The Python module (python/): the scenario, the runs and the studies from Python.
add_subdirectory(python)

# `make install`: the program with the FMU binaries where it looks for them (../lib/cargodyn), the
# figure scripts (share/cargodyn/tools, tools_dir()), and the Python package (python/CMakeLists.txt)
install(TARGETS cargodyn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS cargodyn_cargo_fmi3 cargodyn_cargo_fmi2 LIBRARY DESTINATION lib/cargodyn)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cargodyn/tools
        FILES_MATCHING PATTERN "*.py")
