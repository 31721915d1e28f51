/* The smart drogue release for C flight software (F Prime and cFS applications): the release
 * strategies of chutesim (the paper's three, the time trigger and the robust strategy) behind an
 * opaque handle.
 *
 * Rules of use (src/sdr/README.md): create a strategy once, at initialisation, from plain
 * parameters (chutesim_sdr_vehicle, chutesim_sdr_settings); then call chutesim_sdr_step once per
 * frame of the strategy's rate, from drogue line stretch on, with the navigated state. A step
 * allocates nothing, throws nothing, does no I/O and runs in bounded time. Every function returns
 * a status (CHUTESIM_SDR_OK or an error code); none aborts.
 *
 * Units are in the field names: SI, angles in radians (alpha in [0, 2 pi), 180 deg = heat shield
 * forward, paper eq. 9). */
#ifndef CHUTESIM_SDR_H
#define CHUTESIM_SDR_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes. */
#define CHUTESIM_SDR_OK 0
#define CHUTESIM_SDR_NULL_ARGUMENT 1    /* a required pointer is NULL */
#define CHUTESIM_SDR_UNKNOWN_STRATEGY 2 /* not time, baseline, modified, predictor or robust */
#define CHUTESIM_SDR_BAD_PARAMETER 3    /* a number is not finite or out of its range: see bad_field */
#define CHUTESIM_SDR_BAD_TABLE 4        /* a table is too long, too short or not increasing: see bad_field */
#define CHUTESIM_SDR_NO_MEMORY 5        /* creation could not allocate the strategy */

/* Most points of one table. */
#define CHUTESIM_SDR_MAX_TABLE_POINTS 721

/* Why a frame released (chutesim_sdr_decision.reason). */
#define CHUTESIM_SDR_REASON_NONE 0            /* keep waiting */
#define CHUTESIM_SDR_REASON_WINDOW_OPEN 1     /* time strategy */
#define CHUTESIM_SDR_REASON_RSS_CONDITION 2   /* baseline (or modified after its fallback) */
#define CHUTESIM_SDR_REASON_RSS_AND_PITCH 3   /* modified: both conditions */
#define CHUTESIM_SDR_REASON_MINIMUM_NOW 4     /* predictor: the minimum energy is now */
#define CHUTESIM_SDR_REASON_BEST_OUTCOME_NOW 5 /* robust: its best candidate is now */
#define CHUTESIM_SDR_REASON_FORCED_AT_CLOSE 6 /* every strategy, at window close */

/* Event bits of one frame (chutesim_sdr_decision.events; several may be set). */
#define CHUTESIM_SDR_EVENT_INVALID_INPUT 1u   /* a NaN or out-of-range input: the frame is ignored */
#define CHUTESIM_SDR_EVENT_FORCED_AT_CLOSE 2u /* the window is closing: release forced */
#define CHUTESIM_SDR_EVENT_FALLBACK 4u        /* modified: the baseline condition alone is active */
#define CHUTESIM_SDR_EVENT_PREDICTOR_LIMIT 8u /* predictor: the march hit its step bound */

/* Which telemetry values a frame computed (chutesim_sdr_decision.known); the others mean nothing. */
#define CHUTESIM_SDR_KNOWN_RSS_PCT 1u
#define CHUTESIM_SDR_KNOWN_PITCH_PCT 2u
#define CHUTESIM_SDR_KNOWN_PREDICTION 4u /* t_go_s, energy_now_J, energy_min_J */
#define CHUTESIM_SDR_KNOWN_T_GO 8u       /* t_go_s alone (robust) */
#define CHUTESIM_SDR_KNOWN_SCORE 16u     /* score_now_deg, score_best_deg */

/* A table y(x): `points` pairs, x strictly increasing. Read (copied) at creation only. */
typedef struct chutesim_sdr_table {
  const double* x_rad;
  const double* y;
  int32_t points;
} chutesim_sdr_table;

/* The vehicle as the flight software models it (paper II.C-II.D), from the team's own data. */
typedef struct chutesim_sdr_vehicle {
  double reference_area_m2;        /* S */
  double reference_length_m;       /* c */
  double ixx_kgm2, iyy_kgm2, izz_kgm2; /* principal inertias (eq. 6) */
  double drogue_drag_area_m2;      /* summed full-open (CdS) of the drogues that fly (eq. 1) */
  double drogue_attach_arm_m[3];   /* CG to the drogues' effective attach point, body axes (eq. 7) */
  /* Cm about the CG at beta = 0 against alpha: one period, x in [x0, x0 + 2 pi). Required. */
  chutesim_sdr_table cm_alpha;
  /* Cn about the CG at alpha = trim against beta, x within [-pi/2, pi/2]. Required. */
  chutesim_sdr_table cn_beta;
  /* Pitch and yaw damping Cmq (1/rad) against the total angle of attack in [0, pi]: flown by the
   * robust strategy only; points = 0 leaves it out (the paper's model, eq. 7 as written). */
  chutesim_sdr_table cmq_alpha_total;
  /* The energy metric's trim and slopes about the CG (eq. 31). */
  double alpha_trim_rad, beta_trim_rad;
  double cm_alpha_per_rad, cn_beta_per_rad;
} chutesim_sdr_vehicle;

/* How the strategies release. chutesim_sdr_default_settings() fills the defaults noted here. */
typedef struct chutesim_sdr_settings {
  double rate_hz;                  /* 40: the strategy's frame rate */
  double release_latency_s;        /* 0.070: command to cutters (plus computation) */
  double trigger_pct;              /* 35: baseline and modified RSS-rate trigger (paper III.A) */
  double pitch_band_pct;           /* 50: modified pitch-rate band (paper III.B) */
  int32_t pitch_rate_increasing;   /* 0: the pitch-rate condition wants it decreasing; 1: increasing */
  double fallback_after_s;         /* 3: modified falls back to the baseline condition after this in the window */
  double predictor_step_s;         /* 0.025: between the predictor's energies (paper III.C) */
  int32_t predictor_max_steps;     /* 2000: bound on the predictor's march per frame */
  double free_flight_horizon_s;    /* 0 (required by robust): about half the free-flight pitch period */
  double robust_ride_step_s;       /* 0.15: robust ride under the drogues, RK4 step */
  double robust_candidate_spacing_s; /* 0.1: between robust candidate command times */
  double robust_free_step_s;       /* 0.3: longest RK4 step of each free flight */
  int32_t robust_max_candidates;   /* 64: bound on candidates per frame, at most 128 */
  double predictor_march_step_s;   /* 0.1: the predictor's RK4 step, rounded down to a whole number of
                                      predictor_step_s; the energies between from interpolated states */
} chutesim_sdr_settings;

/* One frame's input: the navigated state and where the release window stands. */
typedef struct chutesim_sdr_nav {
  double t_s;                      /* flight-software time */
  double altitude_m;
  double alpha_rad, beta_rad;      /* alpha in [0, 2 pi), beta in [-pi/2, pi/2] */
  double p_radps, q_radps, r_radps; /* body rates */
  double qbar_Pa;                  /* navigated dynamic pressure */
  double vinf_mps;                 /* navigated freestream speed */
  int32_t window_open;             /* 1: release may be commanded */
  double time_since_open_s;        /* 0 before the window opens */
  double time_to_close_s;          /* valid when open */
} chutesim_sdr_nav;

/* One frame's answer and telemetry. */
typedef struct chutesim_sdr_decision {
  int32_t release;                 /* 1: command release now */
  int32_t reason;                  /* CHUTESIM_SDR_REASON_* */
  uint32_t events;                 /* CHUTESIM_SDR_EVENT_* */
  uint32_t known;                  /* CHUTESIM_SDR_KNOWN_* */
  double rss_rate_radps;           /* sqrt(q^2 + r^2) */
  double rss_pct;                  /* 100 at the last peak, 0 at the last trough */
  double pitch_pct;                /* -100 at the last minimum, 100 at the last maximum */
  int32_t rss_condition, pitch_condition;
  double t_go_s;                   /* predictor, robust: time to the best release */
  double energy_now_J, energy_min_J; /* predictor: eq. 31 now and its minimum */
  double score_now_deg, score_best_deg; /* robust: min total AoA after release now, and at best */
  int32_t predictor_steps;         /* RK4 steps taken this frame */
} chutesim_sdr_decision;

typedef struct chutesim_sdr chutesim_sdr; /* opaque */

void chutesim_sdr_default_settings(chutesim_sdr_settings* settings);

/* Creates `strategy` ("time", "baseline", "modified", "predictor", "robust") into *out. On an error
 * *out is NULL and, when bad_field is not NULL, *bad_field names the offending field (a static
 * string, e.g. "vehicle.cm_alpha.x_rad"). The only allocation of the interface. */
int chutesim_sdr_create(const char* strategy, const chutesim_sdr_vehicle* vehicle,
                        const chutesim_sdr_settings* settings, chutesim_sdr** out, const char** bad_field);

/* One frame. A bad input is an event (CHUTESIM_SDR_EVENT_INVALID_INPUT), never an error nor a release. */
int chutesim_sdr_step(chutesim_sdr* sdr, const chutesim_sdr_nav* nav, chutesim_sdr_decision* decision);

/* Forgets everything: a new flight starts. */
int chutesim_sdr_reset(chutesim_sdr* sdr);

/* Frees the strategy (NULL is allowed). */
void chutesim_sdr_destroy(chutesim_sdr* sdr);

const char* chutesim_sdr_status_name(int status);
const char* chutesim_sdr_reason_name(int reason);
const char* chutesim_sdr_strategy_name(const chutesim_sdr* sdr);
/* The library's version, "MAJOR.MINOR.PATCH" (the same as chutesim --version). */
const char* chutesim_sdr_version(void);

#ifdef __cplusplus
}
#endif

#endif /* CHUTESIM_SDR_H */
