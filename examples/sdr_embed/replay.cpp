// The same replay as replay.c through the C++ interface: the factory (chutesim/sdr/strategy_factory.h)
// builds the strategy from the recorded run's plain parameters, and Strategy::step takes each frame.
//
//   sdr_replay_cpp RUN_DIR [STRATEGY]
//
// Its line is identical to sdr_replay_c's for the same run.
#include <cstdio>
#include <memory>
#include <string>

#include "chutesim/sdr/c_structs.h"
#include "chutesim/sdr/strategy_factory.h"
#include "replay_input.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: sdr_replay_cpp RUN_DIR [STRATEGY]\n");
    return 1;
  }
  const std::string run = argv[1];
  char error[640];
  auto parameters = std::make_unique<replay_parameters>();
  if (replay_read_parameters((run + "/sdr_parameters.txt").c_str(), parameters.get(), error, sizeof error) != 0) {
    std::fprintf(stderr, "sdr_replay_cpp: %s\n", error);
    return 1;
  }
  const std::string strategy = argc == 3 ? argv[2] : parameters->strategy;
  chutesim::sdr::BuiltStrategy built = chutesim::sdr::makeStrategy(strategy, parameters->vehicle, parameters->settings);
  if (!built.status.ok()) {
    std::fprintf(stderr, "sdr_replay_cpp: %s: %s %s\n", strategy.c_str(), chutesim_sdr_status_name(built.status.status),
                 built.status.bad_field);
    return 1;
  }
  chutesim::sdr::Strategy& sdr = *built.strategy;

  replay_frames frames;
  const int opened = replay_open_frames((run + "/timeseries.csv").c_str(), &frames, error, sizeof error);
  chutesim_sdr_nav nav{};
  chutesim::sdr::Decision decision;
  long stepped = 0;
  int got = opened == 0 ? 1 : -1;
  bool released = false;
  while (!released && opened == 0 && (got = replay_next_frame(&frames, &nav, error, sizeof error)) == 1) {
    const chutesim::sdr::NavState state = chutesim::sdr::navState(nav);
    decision = sdr.step(state);
    ++stepped;
    released = decision.release && state.window.open;  // honoured only in the window
  }
  replay_close_frames(&frames);
  if (got < 0) {
    std::fprintf(stderr, "sdr_replay_cpp: %s\n", error);
    return 1;
  }
  if (!released) {
    std::printf("%s: %ld frames, no release\n", strategy.c_str(), stepped);
    return 0;
  }
  std::printf("%s: %ld frames, release_command at %.6f s (%s)\n", strategy.c_str(), stepped, nav.t_s,
              chutesim::sdr::reasonName(decision.reason));
  return 0;
}
