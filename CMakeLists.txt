cmake_minimum_required(VERSION 3.25)
project(chutesim VERSION 0.2.0 LANGUAGES C CXX)

# Release by default: the physics is only meaningful to benchmark optimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Determinism contract (see docs/verification.md): no -march=native, no fast-math, no FMA contraction,
# so the same case gives the same bits on any x86-64 machine.
# No path of this machine in any binary: __FILE__ and the debug information name the sources from
# the project's root (an installed binary holds neither the source nor the build tree; issue 16).
add_compile_options(-ffile-prefix-map=${PROJECT_SOURCE_DIR}/=)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                    -ffp-contract=off -fno-fast-math)

# Sanitizers: -DCHUTESIM_SANITIZE=address,undefined builds everything instrumented, and any report
# aborts (no recovery), so a test that trips one fails.
set(CHUTESIM_SANITIZE "" CACHE STRING "Comma-separated sanitizers (address,undefined) for every target")
if(CHUTESIM_SANITIZE)
  add_compile_options(-fsanitize=${CHUTESIM_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${CHUTESIM_SANITIZE})
endif()

# Fuzzing (clang only): -DCHUTESIM_FUZZ=ON instruments everything for coverage with ASan and UBSan
# and builds the libFuzzer targets of tests/fuzz (tools/fuzz.sh runs them).
option(CHUTESIM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(CHUTESIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CHUTESIM_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# The Python interpreter of the module and of the test scripts: the first python3 on PATH that has
# numpy (a pyenv shim without it is passed over), unless Python_EXECUTABLE is given.
function(chutesim_python_has_numpy result candidate)
  execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  if(NOT status EQUAL 0)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
if(NOT Python_EXECUTABLE)
  find_program(CHUTESIM_PYTHON NAMES python3 VALIDATOR chutesim_python_has_numpy REQUIRED)
  set(Python_EXECUTABLE ${CHUTESIM_PYTHON} CACHE FILEPATH "Python interpreter (module and tests)")
endif()
set(Python3_EXECUTABLE ${Python_EXECUTABLE} CACHE FILEPATH "Python interpreter (module and tests)")
option(CHUTESIM_PYTHON_MODULE "Build the Python module (needs pybind11-dev and python3-dev)" ON)
# Every library goes into the Python module (a shared object), and a flight-software team may link
# chutesim::sdr into one of its own: position-independent code, without the cost of interposition.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

find_package(PkgConfig REQUIRED)
# Double-precision Bullet: flags and libs must come from the same module (engine-notes.md).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)
# JSON read back (campaign.json, stress.json, a run's summary.json) goes through a real parser.
find_package(nlohmann_json 3 REQUIRED)

include(GNUInstallDirs)
# The one version (chutesim/version.h): --version, a campaign's identity, the C interface, the
# CMake package and the Python module read it.
set(CHUTESIM_GENERATED_INCLUDE_DIR ${CMAKE_BINARY_DIR}/generated)
configure_file(cmake/version.h.in ${CHUTESIM_GENERATED_INCLUDE_DIR}/chutesim/version.h @ONLY)
include(cmake/modules.cmake)

# One library per module; PRIVATE links make the module graph of DESIGN.md a link-time check.
chutesim_module(core    PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
chutesim_module(aero    PUBLIC_DEPS chutesim_core)
chutesim_module(scene   PUBLIC_DEPS chutesim_core chutesim_aero PRIVATE_DEPS tinyxml2::tinyxml2 assimp::assimp)
chutesim_module(physics PUBLIC_DEPS chutesim_core PRIVATE_DEPS PkgConfig::BULLET)
# The flight software stands alone (issue 16): the C++ standard library and nothing else, so a
# flight-software team links chutesim::sdr without Eigen, Bullet or any other chutesim library.
chutesim_module(sdr     INSTALLED)
# The predictor's inner loop: no errno from the math library (sqrt inlines to one instruction, sin
# and cos of one angle fuse). Results are unchanged: IEEE sqrt is exact, and errno is never read.
target_compile_options(chutesim_sdr PRIVATE -fno-math-errno)
chutesim_module(nav     PUBLIC_DEPS chutesim_core chutesim_aero chutesim_sdr)
chutesim_module(mc      PUBLIC_DEPS chutesim_core chutesim_scene chutesim_aero chutesim_sim)
# A run's snapshots for drawing (header only): the executive fills them, the renderer reads them.
chutesim_module(snapshot PUBLIC_DEPS chutesim_core)
chutesim_module(sim     PUBLIC_DEPS chutesim_core chutesim_aero chutesim_scene chutesim_sdr chutesim_nav chutesim_snapshot
                        PRIVATE_DEPS chutesim_physics)
# The renderer (render/, DESIGN.md): OSMesa, FreeType and libpng. It sees snapshots, never Bullet.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/render/*.cpp)
add_library(chutesim_render STATIC ${RENDER_SOURCES})
target_include_directories(chutesim_render PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(chutesim_render PUBLIC chutesim_core chutesim_snapshot PRIVATE chutesim_scene PkgConfig::OSMESA PkgConfig::FREETYPE PkgConfig::PNG)
target_compile_definitions(chutesim_render PRIVATE GL_GLEXT_PROTOTYPES)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(chutesim ${CLI_SOURCES})
target_link_libraries(chutesim PRIVATE chutesim_render chutesim_mc chutesim_sim chutesim_scene chutesim_aero chutesim_core)
# The shipped data (scenes, assets, plot scripts) is found at run time beside the executable
# (src/cli/data_folder.h), never compiled in: share/chutesim/ of an installed prefix, or, in the
# build tree, share/chutesim/ linked here to the sources.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/chutesim)
foreach(folder scenes assets tools)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${CMAKE_BINARY_DIR}/share/chutesim/${folder} SYMBOLIC)
endforeach()

install(TARGETS chutesim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The manual page, written by the binary from the same tables as its --help.
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/chutesim.1 COMMAND chutesim man --out ${CMAKE_BINARY_DIR}/chutesim.1
                   DEPENDS chutesim COMMENT "Writing the manual page chutesim.1")
add_custom_target(chutesim_man ALL DEPENDS ${CMAKE_BINARY_DIR}/chutesim.1)
install(FILES ${CMAKE_BINARY_DIR}/chutesim.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY scenes assets DESTINATION ${CMAKE_INSTALL_DATADIR}/chutesim)
install(FILES tools/plot_campaign.py tools/plot_run.py tools/plot_stress.py DESTINATION ${CMAKE_INSTALL_DATADIR}/chutesim/tools)
# The flight software for other projects: find_package(chutesim CONFIG COMPONENTS sdr) gives
# chutesim::sdr, its headers (include/chutesim) and the version (examples/sdr_embed).
install(TARGETS chutesim_sdr EXPORT chutesim-sdr ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/chutesim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CHUTESIM_GENERATED_INCLUDE_DIR}/chutesim/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/chutesim)
set(CHUTESIM_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/chutesim)
install(EXPORT chutesim-sdr NAMESPACE chutesim:: FILE chutesim-sdr-targets.cmake DESTINATION ${CHUTESIM_PACKAGE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/chutesimConfig.cmake.in ${CMAKE_BINARY_DIR}/chutesimConfig.cmake
                              INSTALL_DESTINATION ${CHUTESIM_PACKAGE_DIR})
# Before 1.0 a minor release may change the interface: a request for 0.2 takes 0.2.x only.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/chutesimConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/chutesimConfig.cmake ${CMAKE_BINARY_DIR}/chutesimConfigVersion.cmake
        DESTINATION ${CHUTESIM_PACKAGE_DIR})

if(CHUTESIM_PYTHON_MODULE)
  add_subdirectory(python)
endif()

if(CHUTESIM_FUZZ)
  foreach(target scene_reader aero_table)
    add_executable(fuzz_${target} tests/fuzz/${target}_fuzz.cpp)
    target_link_libraries(fuzz_${target} PRIVATE chutesim_scene chutesim_aero chutesim_core)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
