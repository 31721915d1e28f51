/* Reading a recorded chutesim run for the flight software: the run's sdr_parameters.txt into the
 * plain parameters of chutesim/sdr.h, and its timeseries.csv into one chutesim_sdr_nav per
 * flight-software frame. Plain C99, shared by the C and the C++ replay programs. */
#ifndef SDR_EMBED_REPLAY_INPUT_H
#define SDR_EMBED_REPLAY_INPUT_H

#include <stdio.h>

#include "chutesim/sdr.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The parameters and the storage their tables point into. */
typedef struct replay_parameters {
  char strategy[32];
  chutesim_sdr_vehicle vehicle;
  chutesim_sdr_settings settings;
  double table_x[3][CHUTESIM_SDR_MAX_TABLE_POINTS];
  double table_y[3][CHUTESIM_SDR_MAX_TABLE_POINTS];
} replay_parameters;

/* 0 on success; otherwise -1 with a one-line reason in `error` (file and line). */
int replay_read_parameters(const char* path, replay_parameters* out, char* error, size_t error_size);

/* The nav_* columns of a time series: one frame each time nav_t_s changes. */
typedef struct replay_frames {
  FILE* file;
  char path[512];
  long line;
  int column[12];
  double last_t_s;
  char* buffer;
  size_t buffer_size;
} replay_frames;

int replay_open_frames(const char* path, replay_frames* frames, char* error, size_t error_size);
/* 1: the next frame is in *nav; 0: the end; -1: an error, described in `error`. */
int replay_next_frame(replay_frames* frames, chutesim_sdr_nav* nav, char* error, size_t error_size);
void replay_close_frames(replay_frames* frames);

#ifdef __cplusplus
}
#endif

#endif
