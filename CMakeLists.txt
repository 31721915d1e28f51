cmake_minimum_required(VERSION 3.25)
project(chutesim VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the physics is only meaningful to benchmark optimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Determinism contract (see README): no -march=native, no fast-math, no FMA contraction,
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

find_package(PkgConfig REQUIRED)
# Double-precision Bullet: flags and libs must come from the same module (engine-notes.md).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)
# JSON read back (campaign.json, stress.json, a run's summary.json) goes through a real parser.
find_package(nlohmann_json 3 REQUIRED)

include(cmake/modules.cmake)

# One library per module; PRIVATE links make the module graph of DESIGN.md a link-time check.
chutesim_module(core    PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
# The program version is part of a campaign's identity (mc/campaign_manifest), so the core holds it.
target_compile_definitions(chutesim_core PUBLIC CHUTESIM_VERSION="${PROJECT_VERSION}")
chutesim_module(aero    PUBLIC_DEPS chutesim_core)
chutesim_module(scene   PUBLIC_DEPS chutesim_core chutesim_aero PRIVATE_DEPS tinyxml2::tinyxml2 assimp::assimp)
chutesim_module(physics PUBLIC_DEPS chutesim_core PRIVATE_DEPS PkgConfig::BULLET)
chutesim_module(sdr     PUBLIC_DEPS chutesim_core)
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

include(GNUInstallDirs)
install(TARGETS chutesim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY scenes assets DESTINATION ${CMAKE_INSTALL_DATADIR}/chutesim)
install(FILES tools/plot_campaign.py tools/plot_stress.py DESTINATION ${CMAKE_INSTALL_DATADIR}/chutesim/tools)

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
