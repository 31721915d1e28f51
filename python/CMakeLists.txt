# The Python module `chutesim` (issue 16): the native part _chutesim (pybind11, Debian's
# pybind11-dev) and the package around it. In the build tree the package is build/python/chutesim
# (PYTHONPATH=build/python); installed, it goes to lib/pythonX.Y/site-packages of the prefix (with
# --prefix ~/.local, the user's site folder, on sys.path without PYTHONPATH).
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(package_dir ${CMAKE_BINARY_DIR}/python/chutesim)
pybind11_add_module(chutesim_python chutesim_python.cpp)
set_target_properties(chutesim_python PROPERTIES OUTPUT_NAME _chutesim LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_include_directories(chutesim_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(chutesim_python PRIVATE chutesim_mc chutesim_sim chutesim_scene chutesim_aero chutesim_sdr chutesim_core)
# The package's Python files beside the native part, copied again whenever one is edited.
add_custom_command(OUTPUT ${package_dir}/__init__.py
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/chutesim/__init__.py ${package_dir}/__init__.py
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/chutesim/__init__.py)
add_custom_target(chutesim_python_package ALL DEPENDS ${package_dir}/__init__.py)

set(CHUTESIM_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages
    CACHE STRING "Where cmake --install puts the Python package, relative to the prefix")
install(TARGETS chutesim_python LIBRARY DESTINATION ${CHUTESIM_PYTHON_INSTALL_DIR}/chutesim)
install(FILES chutesim/__init__.py DESTINATION ${CHUTESIM_PYTHON_INSTALL_DIR}/chutesim)
