/* See replay_input.h. The ground side of the replay: it reads files, so it may allocate; the
 * flight software it feeds does not. */
#include "replay_input.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The recorder writes degrees as rad * (180 / pi) with this pi (chutesim/math_constants.h);
 * dividing by the same factor gives back the navigated radians (to the last bit but for rare
 * round-offs, which move a decision by far less than navigation's resolution). */
static const double kRadToDeg = 180.0 / 3.14159265358979323846;

static int fail(char* error, size_t size, const char* path, long line, const char* what) {
  snprintf(error, size, "%s:%ld: %s", path, line, what);
  return -1;
}

/* A whole field as a double ("" and trailing junk refused). */
static int number(const char* text, double* out) {
  char* end = NULL;
  errno = 0;
  *out = strtod(text, &end);
  return end != text && errno == 0 && (*end == '\0' || *end == '\n' || *end == '\r' || *end == ' ');
}

typedef struct scalar_field {
  const char* name;
  double* value;
  int32_t* integer;
} scalar_field;

int replay_read_parameters(const char* path, replay_parameters* p, char* error, size_t error_size) {
  memset(p, 0, sizeof *p);
  chutesim_sdr_default_settings(&p->settings);
  chutesim_sdr_vehicle* v = &p->vehicle;
  chutesim_sdr_settings* s = &p->settings;
  const scalar_field fields[] = {
      {"vehicle.reference_area_m2", &v->reference_area_m2, NULL},
      {"vehicle.reference_length_m", &v->reference_length_m, NULL},
      {"vehicle.ixx_kgm2", &v->ixx_kgm2, NULL},
      {"vehicle.iyy_kgm2", &v->iyy_kgm2, NULL},
      {"vehicle.izz_kgm2", &v->izz_kgm2, NULL},
      {"vehicle.drogue_drag_area_m2", &v->drogue_drag_area_m2, NULL},
      {"vehicle.alpha_trim_rad", &v->alpha_trim_rad, NULL},
      {"vehicle.beta_trim_rad", &v->beta_trim_rad, NULL},
      {"vehicle.cm_alpha_per_rad", &v->cm_alpha_per_rad, NULL},
      {"vehicle.cn_beta_per_rad", &v->cn_beta_per_rad, NULL},
      {"settings.rate_hz", &s->rate_hz, NULL},
      {"settings.release_latency_s", &s->release_latency_s, NULL},
      {"settings.trigger_pct", &s->trigger_pct, NULL},
      {"settings.pitch_band_pct", &s->pitch_band_pct, NULL},
      {"settings.pitch_rate_increasing", NULL, &s->pitch_rate_increasing},
      {"settings.fallback_after_s", &s->fallback_after_s, NULL},
      {"settings.predictor_step_s", &s->predictor_step_s, NULL},
      {"settings.predictor_max_steps", NULL, &s->predictor_max_steps},
      {"settings.predictor_march_step_s", &s->predictor_march_step_s, NULL},
      {"settings.free_flight_horizon_s", &s->free_flight_horizon_s, NULL},
      {"settings.robust_ride_step_s", &s->robust_ride_step_s, NULL},
      {"settings.robust_candidate_spacing_s", &s->robust_candidate_spacing_s, NULL},
      {"settings.robust_free_step_s", &s->robust_free_step_s, NULL},
      {"settings.robust_max_candidates", NULL, &s->robust_max_candidates},
  };
  const char* tables[3] = {"vehicle.cm_alpha", "vehicle.cn_beta", "vehicle.cmq_alpha_total"};
  chutesim_sdr_table* table_of[3] = {&v->cm_alpha, &v->cn_beta, &v->cmq_alpha_total};

  FILE* f = fopen(path, "r");
  if (f == NULL) return fail(error, error_size, path, 0, strerror(errno));
  char line[512];
  long n = 0;
  int status = 0;
  while (status == 0 && fgets(line, sizeof line, f) != NULL) {
    ++n;
    if (line[0] == '#' || line[0] == '\n') continue;
    char key[64];
    int used = 0;
    if (sscanf(line, "%63s %n", key, &used) != 1) {
      status = fail(error, error_size, path, n, "no name");
      break;
    }
    const char* rest = line + used;
    if (strcmp(key, "strategy") == 0) {
      if (sscanf(rest, "%31s", p->strategy) != 1) status = fail(error, error_size, path, n, "strategy: no name");
      continue;
    }
    if (strcmp(key, "vehicle.drogue_attach_arm_m") == 0) {
      if (sscanf(rest, "%lf %lf %lf", &v->drogue_attach_arm_m[0], &v->drogue_attach_arm_m[1], &v->drogue_attach_arm_m[2]) != 3) {
        status = fail(error, error_size, path, n, "vehicle.drogue_attach_arm_m: needs three numbers");
      }
      continue;
    }
    if (strcmp(key, "table") == 0) {
      char name[64];
      int points = 0, which = -1;
      if (sscanf(rest, "%63s %d", name, &points) != 2) {
        status = fail(error, error_size, path, n, "table: needs a name and a count");
        break;
      }
      for (int t = 0; t < 3; ++t) {
        if (strcmp(name, tables[t]) == 0) which = t;
      }
      if (which < 0 || points < 0 || points > CHUTESIM_SDR_MAX_TABLE_POINTS) {
        status = fail(error, error_size, path, n, "table: unknown name or too many points");
        break;
      }
      for (int i = 0; i < points && status == 0; ++i) {
        ++n;
        if (fgets(line, sizeof line, f) == NULL ||
            sscanf(line, "%lf %lf", &p->table_x[which][i], &p->table_y[which][i]) != 2) {
          status = fail(error, error_size, path, n, "table: a row needs x and y");
        }
      }
      table_of[which]->x_rad = p->table_x[which];
      table_of[which]->y = p->table_y[which];
      table_of[which]->points = points;
      continue;
    }
    int known = 0;
    for (size_t k = 0; k < sizeof fields / sizeof fields[0]; ++k) {
      if (strcmp(key, fields[k].name) != 0) continue;
      double value = 0;
      known = 1;
      if (!number(rest, &value)) {
        status = fail(error, error_size, path, n, "not a number");
      } else if (fields[k].value != NULL) {
        *fields[k].value = value;
      } else {
        *fields[k].integer = (int32_t)value;
      }
    }
    if (!known) status = fail(error, error_size, path, n, "unknown name");
  }
  if (status == 0 && ferror(f)) status = fail(error, error_size, path, n, strerror(errno));
  fclose(f);
  return status;
}

/* The columns read, in the order of replay_frames.column. */
static const char* const kColumns[12] = {"nav_t_s", "nav_alt_m", "nav_alpha_deg", "nav_beta_deg",
                                         "nav_p_dps", "nav_q_dps", "nav_r_dps", "nav_qbar_Pa",
                                         "nav_speed_mps", "nav_window_open", "nav_window_elapsed_s",
                                         "nav_window_left_s"};

/* The next line into the buffer (grown to fit); 0 at the end. */
static int next_line(replay_frames* r) {
  size_t used = 0;
  for (;;) {
    if (r->buffer_size - used < 2) {
      size_t size = r->buffer_size * 2;
      char* grown = (char*)realloc(r->buffer, size);
      if (grown == NULL) return -1;
      r->buffer = grown;
      r->buffer_size = size;
    }
    if (fgets(r->buffer + used, (int)(r->buffer_size - used), r->file) == NULL) return used > 0;
    used += strlen(r->buffer + used);
    if (used > 0 && r->buffer[used - 1] == '\n') {
      r->buffer[used - 1] = '\0';
      ++r->line;
      return 1;
    }
  }
}

int replay_open_frames(const char* path, replay_frames* r, char* error, size_t error_size) {
  memset(r, 0, sizeof *r);
  snprintf(r->path, sizeof r->path, "%s", path);
  r->last_t_s = NAN;
  r->buffer_size = 4096;
  r->buffer = (char*)malloc(r->buffer_size);
  r->file = fopen(path, "r");
  if (r->buffer == NULL || r->file == NULL) return fail(error, error_size, path, 0, r->file ? "no memory" : strerror(errno));
  if (next_line(r) != 1) return fail(error, error_size, path, 1, "no header");
  for (int c = 0; c < 12; ++c) r->column[c] = -1;
  int index = 0;
  for (char* field = strtok(r->buffer, ","); field != NULL; field = strtok(NULL, ","), ++index) {
    for (int c = 0; c < 12; ++c) {
      if (strcmp(field, kColumns[c]) == 0) r->column[c] = index;
    }
  }
  for (int c = 0; c < 12; ++c) {
    if (r->column[c] < 0) {
      char what[96];
      snprintf(what, sizeof what, "no column %s (recorded by chutesim 0.2 or later)", kColumns[c]);
      return fail(error, error_size, path, 1, what);
    }
  }
  return 0;
}

int replay_next_frame(replay_frames* r, chutesim_sdr_nav* nav, char* error, size_t error_size) {
  double value[12];
  for (;;) {
    const int got = next_line(r);
    if (got == 0) return 0;
    if (got < 0) return fail(error, error_size, r->path, r->line, "no memory");
    /* Split in place; an empty cell is a frame not yet computed. */
    int found = 0, empty = 0, index = 0;
    char* cell = r->buffer;
    for (;;) {
      char* comma = strchr(cell, ',');
      if (comma != NULL) *comma = '\0';
      for (int c = 0; c < 12; ++c) {
        if (r->column[c] != index) continue;
        ++found;
        if (*cell == '\0') {
          empty = 1;
        } else if (!number(cell, &value[c])) {
          return fail(error, error_size, r->path, r->line, "a nav cell is not a number");
        }
      }
      if (comma == NULL) break;
      cell = comma + 1;
      ++index;
    }
    if (found != 12) return fail(error, error_size, r->path, r->line, "a short row");
    if (empty || value[0] == r->last_t_s) continue;
    r->last_t_s = value[0];
    memset(nav, 0, sizeof *nav);
    nav->t_s = value[0];
    nav->altitude_m = value[1];
    nav->alpha_rad = value[2] / kRadToDeg;
    nav->beta_rad = value[3] / kRadToDeg;
    nav->p_radps = value[4] / kRadToDeg;
    nav->q_radps = value[5] / kRadToDeg;
    nav->r_radps = value[6] / kRadToDeg;
    nav->qbar_Pa = value[7];
    nav->vinf_mps = value[8];
    nav->window_open = value[9] != 0.0;
    nav->time_since_open_s = value[10];
    nav->time_to_close_s = value[11];
    return 1;
  }
}

void replay_close_frames(replay_frames* r) {
  if (r->file != NULL) fclose(r->file);
  free(r->buffer);
  r->file = NULL;
  r->buffer = NULL;
}
