# Embedding chutesim's drogue release in flight software: a C and a C++ program built against the
# installed package alone (chutesim::sdr needs the C++ standard library and nothing else).
#
#   cmake -S examples/sdr_embed -B build-embed -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-embed
#   build-embed/sdr_replay_c RUN_DIR        (a folder of chutesim run)
cmake_minimum_required(VERSION 3.25)
project(sdr_embed LANGUAGES C CXX)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(chutesim 0.2 CONFIG REQUIRED COMPONENTS sdr)

# The ground side that reads a recorded run (C, shared by both programs).
add_library(replay_input STATIC replay_input.c)
target_link_libraries(replay_input PUBLIC chutesim::sdr)
target_link_libraries(replay_input PRIVATE m)

add_executable(sdr_replay_c replay.c)
target_link_libraries(sdr_replay_c PRIVATE replay_input chutesim::sdr)
add_executable(sdr_replay_cpp replay.cpp)
target_link_libraries(sdr_replay_cpp PRIVATE replay_input chutesim::sdr)
