include(GoogleTest)

# One GoogleTest executable per test folder, linked only to the libraries it tests (so a folder
# builds while other subsystems are being edited); each test case becomes a CTest test. Suites
# whose name ends in Long get the label validate_long instead of the folder's label. After the
# libraries, ENVIRONMENT VAR=value... sets the tests' environment.
function(cargodyn_test_folder folder label)
  cmake_parse_arguments(arg "" "" "ENVIRONMENT" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "_" target "test_${folder}")
  add_executable(${target} ${sources})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${arg_UNPARSED_ARGUMENTS} GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    CARGODYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CARGODYN_BINARY="$<TARGET_FILE:cargodyn>")
  # a test suite named *Long (SphHydrostaticLong.*) runs only under `make validate`
  set(environment "")
  if(arg_ENVIRONMENT)
    set(environment ENVIRONMENT "${arg_ENVIRONMENT}")
  endif()
  gtest_discover_tests(${target} TEST_FILTER "-*Long.*" DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${label} ${environment})
  gtest_discover_tests(${target} TEST_FILTER "*Long.*" DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS validate_long ${environment})
endfunction()

# ctest -j runs folders side by side: every folder whose tests run threads gets one thread by
# default (the oversubscription the README warns about); a test that needs more (the thread
# independence tests) asks for them with omp_set_num_threads and checks that they ran
cargodyn_test_folder(unit/core unit cargodyn_core)
cargodyn_test_folder(unit/particles unit cargodyn_particles)
cargodyn_test_folder(unit/geometry unit cargodyn_geometry)
cargodyn_test_folder(unit/dem unit cargodyn_cargo ENVIRONMENT OMP_NUM_THREADS=1)
cargodyn_test_folder(unit/cargo unit cargodyn_cargo_models ENVIRONMENT OMP_NUM_THREADS=1)
cargodyn_test_folder(unit/io unit cargodyn_io)
cargodyn_test_folder(unit/scenario unit cargodyn_scenario)
cargodyn_test_folder(unit/sph unit cargodyn_sph)
# the settled-state key and the other setup the program runs before a cargo moves
cargodyn_test_folder(unit/setup unit cargodyn_setup)
cargodyn_test_folder(unit/cosim unit cargodyn_cosim cargodyn_cargo_models ENVIRONMENT OMP_NUM_THREADS=1)
cargodyn_test_folder(validation/dem validation cargodyn_cargo ENVIRONMENT OMP_NUM_THREADS=1)
# small quasi-2D scenes (at most 1,600 particles): one thread each, as ctest runs them side by side
cargodyn_test_folder(validation/sph validation cargodyn_cargo cargodyn_io
                     ENVIRONMENT OMP_NUM_THREADS=1)
cargodyn_test_folder(validation/cosim validation cargodyn_cosim cargodyn_cargo_models cargodyn_vehicle_scenario
                     ENVIRONMENT OMP_NUM_THREADS=1)
# the truck on the tilt table with liquid cargo: quasi-static, and the shipped SPH scenarios (*Long)
cargodyn_test_folder(validation/rollover validation cargodyn_setup cargodyn_cosim cargodyn_vehicle_scenario)
# the vehicle alone (MuJoCo, no particles); cargodyn_vehicle_scenario is defined in cmake/vehicle.cmake
cargodyn_test_folder(unit/vehicle unit cargodyn_vehicle_scenario)
cargodyn_test_folder(validation/vehicle validation cargodyn_vehicle_scenario)
# the reduced cargo models against exact results (docs/models/reduced_cargo.md)
cargodyn_test_folder(validation/reduced validation cargodyn_cargo)
cargodyn_test_folder(integration integration cargodyn_scenario cargodyn_io ENVIRONMENT OMP_NUM_THREADS=1)
# the cargo FMU through our importer (docs/fmu.md); the FMUs are built by the cargodyn program
cargodyn_test_folder(fmu integration cargodyn_fmu cargodyn_cosim cargodyn_vehicle_scenario ENVIRONMENT OMP_NUM_THREADS=1)
add_dependencies(test_fmu cargodyn)

# the FMU's whole life under valgrind: no byte lost, no invalid access (memcheck errors fail it),
# and nothing written to stdout (the importer's; fmu_leak_check itself prints only on failure)
add_executable(fmu_leak_check ${CMAKE_CURRENT_SOURCE_DIR}/fmu/fmu_leak_check.cpp)
target_link_libraries(fmu_leak_check PRIVATE cargodyn_fmi)
find_program(VALGRIND valgrind)
if(VALGRIND)
  set(leak_dir ${CMAKE_CURRENT_BINARY_DIR}/fmu_leak_check)
  foreach(version 3 2)
    add_test(NAME FmuLeakCheck.Fmi${version}FreesEveryByte
             COMMAND sh -c "rm -rf ${leak_dir}${version} && mkdir -p ${leak_dir}${version} && CARGODYN_CACHE_DIR=${leak_dir}${version}/cache $<TARGET_FILE:cargodyn> fmu -q ${CMAKE_CURRENT_SOURCE_DIR}/fmu/small_box.toml -o ${leak_dir}${version}/cargo.fmu --fmi ${version} && out=$(${VALGRIND} -q --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/fmu/valgrind.supp --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=1 $<TARGET_FILE:fmu_leak_check> ${leak_dir}${version}/cargo.fmu) && test -z \"$out\"")
    set_tests_properties(FmuLeakCheck.Fmi${version}FreesEveryByte PROPERTIES LABELS integration ENVIRONMENT OMP_NUM_THREADS=1)
  endforeach()
else()
  message(STATUS "valgrind not found: no FMU leak check (scripts/install-deps installs it)")
endif()

# modelDescription.xml, the archive and the binary's exports against the standard's rules, for
# both versions (tests/fmu/check_model_description.py cites the section of each rule)
add_test(NAME FmuModelDescription.FollowsTheFmiStandard
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fmu/check_model_description.py
                 --cargodyn $<TARGET_FILE:cargodyn>
                 --scenario ${CMAKE_CURRENT_SOURCE_DIR}/fmu/small_box.toml
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/fmu_model_description)
set_tests_properties(FmuModelDescription.FollowsTheFmiStandard PROPERTIES LABELS integration
                     ENVIRONMENT OMP_NUM_THREADS=1)
# docs/fmu.md's worked example: the ctypes master of examples/ brakes the tank through the FMU
set(master_dir ${CMAKE_CURRENT_BINARY_DIR}/fmu_ctypes_master)
foreach(version 3 2)
  add_test(NAME FmuPythonMaster.Fmi${version}Braking
           COMMAND sh -c "rm -rf ${master_dir}${version} && mkdir -p ${master_dir}${version} && CARGODYN_CACHE_DIR=${master_dir}${version}/cache $<TARGET_FILE:cargodyn> fmu -q ${CMAKE_CURRENT_SOURCE_DIR}/fmu/small_box.toml -o ${master_dir}${version}/cargo.fmu --fmi ${version} && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/fmu_ctypes_master.py ${master_dir}${version}/cargo.fmu --plot ${master_dir}${version}/braking.png")
  set_tests_properties(FmuPythonMaster.Fmi${version}Braking PROPERTIES LABELS integration
                       ENVIRONMENT OMP_NUM_THREADS=1)
endforeach()

# docs/validation.md names only tests that exist, every validation test has a row there, and every
# one records its figure through test::record_measured (scripts/validation-table writes the page's
# "measured" column from them); runs no test, only --gtest_list_tests and a read of the sources
add_test(NAME ValidationTable.PageNamesTheTestsAndEveryTestRecordsItsFigure
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/validation-table --check
                 --build ${CMAKE_BINARY_DIR})
set_tests_properties(ValidationTable.PageNamesTheTestsAndEveryTestRecordsItsFigure
                     PROPERTIES LABELS validation)

# The Python package (python/): the API against the program, the studies on the local pool (with
# the report in headless Chromium) and on a Dask scheduler with two workers on loopback; Debian's
# python3, the package from the build tree
foreach(suite api study study_dask)
  add_test(NAME Python.${suite} COMMAND /usr/bin/python3 -m unittest -v test_${suite}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.${suite} PROPERTIES LABELS integration TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CARGODYN_BUILD_DIR=${CMAKE_BINARY_DIR};OMP_NUM_THREADS=1")
endforeach()
