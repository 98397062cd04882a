# The cargodyn Python package: the native module _core (pybind11) and the pure-Python parts
# (cargodyn/*.py), assembled in <build>/python/cargodyn so that PYTHONPATH=<build>/python imports
# it from the build tree; `make install` puts the package where Debian's python3 finds it.
# Debian's python3, which sees Debian's NumPy, Matplotlib and Dask (not a python3 first on PATH)
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(package_dir ${CMAKE_BINARY_DIR}/python/cargodyn)
pybind11_add_module(cargodyn_python MODULE ${CMAKE_CURRENT_SOURCE_DIR}/bindings.cpp)
target_link_libraries(cargodyn_python PRIVATE cargodyn_app)
set_target_properties(cargodyn_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir})

file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cargodyn/*.py)
set(copied "")
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name} DEPENDS ${source}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${package_dir}/${name})
  list(APPEND copied ${package_dir}/${name})
endforeach()
add_custom_target(cargodyn_python_sources ALL DEPENDS ${copied})
add_dependencies(cargodyn_python cargodyn_python_sources)

# Debian's python3 looks in /usr/local/lib/python3.X/dist-packages for a /usr/local prefix and in
# /usr/lib/python3/dist-packages for /usr
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(python_install_dir lib/python3/dist-packages)
else()
  set(python_install_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
install(TARGETS cargodyn_python LIBRARY DESTINATION ${python_install_dir}/cargodyn)
install(FILES ${package_sources} DESTINATION ${python_install_dir}/cargodyn)
