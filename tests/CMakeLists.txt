chutesim_test(core    LIBS chutesim_core)
chutesim_test(aero    LIBS chutesim_aero chutesim_core)
chutesim_test(scene   LIBS chutesim_scene chutesim_aero chutesim_core)
chutesim_test(physics LIBS chutesim_physics chutesim_scene chutesim_core PkgConfig::BULLET)
chutesim_test(sdr     LIBS chutesim_sdr chutesim_core)
chutesim_test(nav     LIBS chutesim_nav chutesim_aero chutesim_sdr chutesim_core)
chutesim_test(mc      LIBS chutesim_mc chutesim_sim chutesim_scene chutesim_aero chutesim_core)
chutesim_test(sim     LIBS chutesim_sim chutesim_scene chutesim_aero chutesim_core)
chutesim_test(render  LIBS chutesim_render chutesim_scene chutesim_core)

# The command line end to end: the issue's "done when" figures, the run's files, determinism through
# the file writer, bad input, and --help for every verb.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/check_cli.py
                 $<TARGET_FILE:chutesim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cli_work)

# Campaigns end to end: threads, kill -9 and resume, shards and merge, the Slurm script.
add_test(NAME mc_cli
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/check_mc.py
                 $<TARGET_FILE:chutesim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mc_work)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mc_work)

# Rendering end to end: video checked with ffprobe, PNG frames, side by side, a recorded run, names.
add_test(NAME render_cli
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/check_render.py
                 $<TARGET_FILE:chutesim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/render_work)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/render_work)

# Riser-contact sweeps end to end: the files, threads, resume and bad options; and the sweep's
# figures from synthetic folders (the plot script alone).
add_test(NAME stress_cli
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/check_stress.py
                 $<TARGET_FILE:chutesim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/stress_work)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/stress_work)
add_test(NAME stress_plots
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/check_plot_stress.py ${CMAKE_CURRENT_BINARY_DIR}/plot_stress_work)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plot_stress_work)

# Faults: a full disk (an LD_PRELOAD shim that fails writes with ENOSPC past a byte budget) in run,
# mc, merge and stress; torn appended files; every failure one line naming the file, exit 1, and no
# finished row lost (issue 13).
# The shim is never instrumented: it is preloaded ahead of the sanitizer runtime.
add_library(chutesim_full_disk_shim SHARED ${PROJECT_SOURCE_DIR}/tests/fault/full_disk_shim.cpp)
target_link_libraries(chutesim_full_disk_shim PRIVATE ${CMAKE_DL_LIBS})
set_property(TARGET chutesim_full_disk_shim PROPERTY COMPILE_OPTIONS "")
set_property(TARGET chutesim_full_disk_shim PROPERTY LINK_OPTIONS "")
add_test(NAME write_faults
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/check_write_faults.py
                 $<TARGET_FILE:chutesim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/write_faults_work
                 $<TARGET_FILE:chutesim_full_disk_shim>)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/write_faults_work)

# What is read back (issue 13): campaigns identified by content (another checkout is the same
# campaign, an edited scene or table is not), and every number and JSON file read back checked with
# its file, line and column; every JSON output strict JSON.
add_test(NAME campaign_inputs
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/check_campaign_inputs.py
                 $<TARGET_FILE:chutesim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/campaign_inputs_work)

# Reference check cases (JSBSim's RunCheckCases idea): shipped scenes flown and compared per column
# with tests/reference/*.csv within the tolerances tools/reference_cases.py states and measures.
add_test(NAME reference_cases
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/reference_cases.py $<TARGET_FILE:chutesim>)

# The installed tree (issue 16): install, move the prefix, fly, plot and render from it.
set(install_flavour release)
if(CHUTESIM_SANITIZE)
  set(install_flavour sanitized)
endif()
add_test(NAME install
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/check_install.py ${CMAKE_COMMAND}
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_work
                 ${install_flavour})

# The drogue release as a library (issue 16): examples/sdr_embed against the installed package.
add_test(NAME sdr_embed
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/check_sdr_embed.py ${CMAKE_COMMAND}
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sdr_embed_work
                 ${install_flavour})

# The Python module (issue 16): its pytest suite against the build and against a moved install.
if(CHUTESIM_PYTHON_MODULE)
  set(asan_runtime none)
  if(CHUTESIM_SANITIZE MATCHES address)
    # ASan first, then the C++ runtime: the interpreter links no libstdc++, and ASan's throw
    # interceptor must find it loaded when ASan starts.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_so
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE cxx_so
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(asan_runtime ${asan_so}:${cxx_so})
  endif()
  add_test(NAME python
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/check_python.py ${CMAKE_COMMAND}
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/python_work
                   ${CHUTESIM_PYTHON_INSTALL_DIR} ${asan_runtime})
endif()

# A real one-node Slurm cluster and GNU parallel (issue 16): `ctest -L cluster` runs it alone. The
# Release suite's only: it exercises the scheduler and the shards, not instrumented code.
if(NOT CHUTESIM_SANITIZE)
  add_test(NAME cluster
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/check_cluster.py ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cluster_work)
  set_tests_properties(cluster PROPERTIES LABELS cluster)
endif()

# The first hour of a new user (issue 17): help and up-front checks of the command line.
add_test(NAME first_hour
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/check_first_hour.py $<TARGET_FILE:chutesim>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/first_hour_work)

# A Release-only end-to-end script (the tour, the second vehicle): the chutesim binary, the source
# tree and a work folder of its own, under a ctest label.
function(chutesim_release_script NAME SCRIPT LABEL)
  if(NOT CHUTESIM_SANITIZE)
    add_test(NAME ${NAME}
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/${SCRIPT} $<TARGET_FILE:chutesim>
                     ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${NAME}_work)
    set_tests_properties(${NAME} PROPERTIES LABELS ${LABEL})
  endif()
endfunction()

# The README's ten-minute tour run as written, its quick start, pictures and links (issue 17):
# `ctest -L tour`. The Release suite's only: it flies a campaign, a sweep and a video, at length
# under the sanitizers, and every path it takes is in the suites both builds run.
chutesim_release_script(readme_tour check_readme.py tour)

# The module graph on every #include (docs/architecture.md): header-only edges the link cannot see.
add_test(NAME module_graph COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/check_module_graph.py ${PROJECT_SOURCE_DIR})

# A second vehicle end to end (issue 18): the vehicle files drive both generators to the committed
# bytes; the Apollo-like set validates, flies every strategy, runs and plots a campaign, renders its
# own mesh and sweeps riser contact on zones named its own way. `ctest -L vehicle`. The Release
# suite's only, like the tour: it flies the same code as the shipped vehicle, and what is new for
# another mesh (the contact shape's and the renderer's zone rules) is in the unit suites both builds run.
chutesim_release_script(second_vehicle check_second_vehicle.py vehicle)
