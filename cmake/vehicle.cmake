# The vehicle subsystem: MuJoCo truck, tyres, brakes, driver, manoeuvres (issue 3), its scenario
# tables, tests and benchmark. Included from the top-level CMakeLists.txt.

find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)

# vehicle core: depends on cargodyn_core and MuJoCo only (no particle code)
file(GLOB vehicle_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cargodyn/vehicle/*.cpp)
add_library(cargodyn_vehicle STATIC ${vehicle_sources})
target_include_directories(cargodyn_vehicle PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(cargodyn_vehicle SYSTEM PUBLIC ${MUJOCO_INCLUDE_DIR})
target_link_libraries(cargodyn_vehicle PUBLIC cargodyn_core ${MUJOCO_LIBRARY})

# vehicle TOML tables and the vehicle run (timeseries.csv, summary.json, figures)
file(GLOB vehicle_scenario_sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/cargodyn/scenario/vehicle_*.cpp)
add_library(cargodyn_vehicle_scenario STATIC ${vehicle_scenario_sources})
target_include_directories(cargodyn_vehicle_scenario PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cargodyn_vehicle_scenario PUBLIC cargodyn_toml cargodyn_vehicle)

# a small driver to run one vehicle scenario end to end until `cargodyn run` knows vehicles
add_executable(cargodyn_vehicle_run ${PROJECT_SOURCE_DIR}/tests/validation/vehicle/vehicle_run_main.cpp)
target_link_libraries(cargodyn_vehicle_run PRIVATE cargodyn_vehicle_scenario)

# its tests (test_unit_vehicle, test_validation_vehicle) are registered in tests/CMakeLists.txt
# with the other folders, so the *Long rule holds for them too

# benchmark: vehicle alone, simulated seconds per wall-clock second
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/vehicle/vehicle_speed.cpp)
  add_executable(vehicle_speed_benchmark ${PROJECT_SOURCE_DIR}/bench/vehicle/vehicle_speed.cpp)
  target_link_libraries(vehicle_speed_benchmark PRIVATE cargodyn_vehicle_scenario benchmark::benchmark)
  target_compile_definitions(vehicle_speed_benchmark PRIVATE CARGODYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
