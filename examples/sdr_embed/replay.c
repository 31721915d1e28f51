/* A C flight-software application's use of chutesim's drogue release (chutesim/sdr.h), replayed
 * on the ground: the strategy is created once from a recorded run's parameters
 * (RUN_DIR/sdr_parameters.txt), then stepped frame by frame with the navigated states of its
 * timeseries.csv until it commands release.
 *
 *   sdr_replay_c RUN_DIR [STRATEGY]
 *
 * Prints one line: the strategy, the frames stepped and the time and reason of the release
 * command (the run's events.csv has the same "release_command" time when the strategy is the
 * run's own). Exit 0 on success, 1 on any error, named on stderr. */
#include <stdio.h>
#include <string.h>

#include "chutesim/sdr.h"
#include "replay_input.h"

static replay_parameters parameters; /* static: its tables are large for a stack */

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    fprintf(stderr, "usage: sdr_replay_c RUN_DIR [STRATEGY]\n");
    return 1;
  }
  char path[1024], error[640];
  snprintf(path, sizeof path, "%s/sdr_parameters.txt", argv[1]);
  if (replay_read_parameters(path, &parameters, error, sizeof error) != 0) {
    fprintf(stderr, "sdr_replay_c: %s\n", error);
    return 1;
  }
  const char* strategy = argc == 3 ? argv[2] : parameters.strategy;

  chutesim_sdr* sdr = NULL;
  const char* bad_field = "";
  const int created = chutesim_sdr_create(strategy, &parameters.vehicle, &parameters.settings, &sdr, &bad_field);
  if (created != CHUTESIM_SDR_OK) {
    fprintf(stderr, "sdr_replay_c: %s: %s %s\n", strategy, chutesim_sdr_status_name(created), bad_field);
    return 1;
  }

  replay_frames frames;
  snprintf(path, sizeof path, "%s/timeseries.csv", argv[1]);
  if (replay_open_frames(path, &frames, error, sizeof error) != 0) {
    fprintf(stderr, "sdr_replay_c: %s\n", error);
    replay_close_frames(&frames);
    chutesim_sdr_destroy(sdr);
    return 1;
  }
  chutesim_sdr_nav nav;
  chutesim_sdr_decision decision;
  long stepped = 0;
  int got = 0, released = 0;
  while (!released && (got = replay_next_frame(&frames, &nav, error, sizeof error)) == 1) {
    chutesim_sdr_step(sdr, &nav, &decision);
    ++stepped;
    /* The executive honours a release only while the window is open. */
    released = decision.release && nav.window_open;
  }
  replay_close_frames(&frames);
  chutesim_sdr_destroy(sdr);
  if (got < 0) {
    fprintf(stderr, "sdr_replay_c: %s\n", error);
    return 1;
  }
  if (!released) {
    printf("%s: %ld frames, no release\n", strategy, stepped);
    return 0;
  }
  printf("%s: %ld frames, release_command at %.6f s (%s)\n", strategy, stepped, nav.t_s,
         chutesim_sdr_reason_name(decision.reason));
  return 0;
}
