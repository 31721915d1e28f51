// The C interface of chutesim/sdr.h: a handle owns one strategy built by the factory; a step
// converts the plain structs and calls it. Nothing here allocates after chutesim_sdr_create, and no
// exception leaves it (the strategies throw none; creation catches allocation failure).
#include <cstring>

#include "chutesim/sdr.h"
#include "chutesim/sdr/c_structs.h"
#include "chutesim/sdr/strategy_factory.h"
#include "chutesim/version.h"

struct chutesim_sdr {
  std::unique_ptr<chutesim::sdr::Strategy> strategy;
};

namespace chutesim::sdr {
namespace {

// The C constants are the C++ enumerators: one set of numbers, checked here at compile time.
static_assert(CHUTESIM_SDR_EVENT_INVALID_INPUT == kEventInvalidInput);
static_assert(CHUTESIM_SDR_EVENT_FORCED_AT_CLOSE == kEventForcedAtClose);
static_assert(CHUTESIM_SDR_EVENT_FALLBACK == kEventFallback);
static_assert(CHUTESIM_SDR_EVENT_PREDICTOR_LIMIT == kEventPredictorLimit);
static_assert(CHUTESIM_SDR_REASON_NONE == static_cast<int>(ReleaseReason::kNone));
static_assert(CHUTESIM_SDR_REASON_WINDOW_OPEN == static_cast<int>(ReleaseReason::kWindowOpen));
static_assert(CHUTESIM_SDR_REASON_RSS_CONDITION == static_cast<int>(ReleaseReason::kRssCondition));
static_assert(CHUTESIM_SDR_REASON_RSS_AND_PITCH == static_cast<int>(ReleaseReason::kRssAndPitch));
static_assert(CHUTESIM_SDR_REASON_MINIMUM_NOW == static_cast<int>(ReleaseReason::kMinimumNow));
static_assert(CHUTESIM_SDR_REASON_BEST_OUTCOME_NOW == static_cast<int>(ReleaseReason::kBestOutcomeNow));
static_assert(CHUTESIM_SDR_REASON_FORCED_AT_CLOSE == static_cast<int>(ReleaseReason::kForcedAtClose));
static_assert(CHUTESIM_SDR_MAX_TABLE_POINTS == kMaxTablePoints);

}  // namespace
}  // namespace chutesim::sdr

extern "C" {

void chutesim_sdr_default_settings(chutesim_sdr_settings* s) {
  if (s == nullptr) return;
  std::memset(s, 0, sizeof *s);
  // The defaults of the strategies' parameter structs (strategies.h, predictor_strategy.h, robust_strategy.h).
  static const chutesim::sdr::ModifiedParams modified;
  static const chutesim::sdr::PredictorParams predictor;  // static: three tables, too large for a task stack
  static const chutesim::sdr::RobustParams robust;
  s->rate_hz = 1.0 / modified.period_s;
  s->release_latency_s = robust.latency_s;
  s->trigger_pct = modified.trigger_pct;
  s->pitch_band_pct = modified.pitch_band_pct;
  s->pitch_rate_increasing = modified.direction == chutesim::sdr::PitchDirection::kIncreasing ? 1 : 0;
  s->fallback_after_s = modified.fallback_after_s;
  s->predictor_step_s = predictor.step_s;
  s->predictor_max_steps = predictor.max_steps;
  s->predictor_march_step_s = predictor.march_step_s;
  s->free_flight_horizon_s = 0.0;  // vehicle-specific: no default
  s->robust_ride_step_s = robust.ride_step_s;
  s->robust_candidate_spacing_s = robust.candidate_spacing_s;
  s->robust_free_step_s = robust.free_step_s;
  s->robust_max_candidates = robust.max_candidates;
}

int chutesim_sdr_create(const char* strategy, const chutesim_sdr_vehicle* vehicle, const chutesim_sdr_settings* settings,
                        chutesim_sdr** out, const char** bad_field) {
  const char* ignored = "";
  const char*& field = bad_field != nullptr ? *bad_field : ignored;
  field = "";
  if (out == nullptr) {
    field = "out";
    return CHUTESIM_SDR_NULL_ARGUMENT;
  }
  *out = nullptr;
  if (strategy == nullptr || vehicle == nullptr || settings == nullptr) {
    field = strategy == nullptr ? "strategy" : vehicle == nullptr ? "vehicle" : "settings";
    return CHUTESIM_SDR_NULL_ARGUMENT;
  }
  chutesim::sdr::BuiltStrategy built = chutesim::sdr::makeStrategy(strategy, *vehicle, *settings);
  if (!built.status.ok()) {
    field = built.status.bad_field;
    return built.status.status;
  }
  chutesim_sdr* handle = new (std::nothrow) chutesim_sdr;
  if (handle == nullptr) return CHUTESIM_SDR_NO_MEMORY;
  handle->strategy = std::move(built.strategy);
  *out = handle;
  return CHUTESIM_SDR_OK;
}

int chutesim_sdr_step(chutesim_sdr* sdr, const chutesim_sdr_nav* nav, chutesim_sdr_decision* decision) {
  if (sdr == nullptr || nav == nullptr || decision == nullptr) return CHUTESIM_SDR_NULL_ARGUMENT;
  const chutesim::sdr::Decision d = sdr->strategy->step(chutesim::sdr::navState(*nav));
  *decision = chutesim::sdr::cDecision(d);
  return CHUTESIM_SDR_OK;
}

int chutesim_sdr_reset(chutesim_sdr* sdr) {
  if (sdr == nullptr) return CHUTESIM_SDR_NULL_ARGUMENT;
  sdr->strategy->reset();
  return CHUTESIM_SDR_OK;
}

void chutesim_sdr_destroy(chutesim_sdr* sdr) { delete sdr; }

const char* chutesim_sdr_status_name(int status) {
  switch (status) {
    case CHUTESIM_SDR_OK: return "ok";
    case CHUTESIM_SDR_NULL_ARGUMENT: return "null argument";
    case CHUTESIM_SDR_UNKNOWN_STRATEGY: return "unknown strategy";
    case CHUTESIM_SDR_BAD_PARAMETER: return "bad parameter";
    case CHUTESIM_SDR_BAD_TABLE: return "bad table";
    case CHUTESIM_SDR_NO_MEMORY: return "no memory";
    default: return "unknown status";
  }
}

const char* chutesim_sdr_reason_name(int reason) {
  if (reason < CHUTESIM_SDR_REASON_NONE || reason > CHUTESIM_SDR_REASON_FORCED_AT_CLOSE) return "unknown reason";
  return chutesim::sdr::reasonName(static_cast<chutesim::sdr::ReleaseReason>(reason));
}

const char* chutesim_sdr_strategy_name(const chutesim_sdr* sdr) { return sdr == nullptr ? "" : sdr->strategy->name(); }

const char* chutesim_sdr_version(void) { return CHUTESIM_VERSION; }

}  // extern "C"
