// REQ-GEN-2, REQ-GEN-3, REQ-TIME-1, REQ-BASE-2, REQ-MOD-1..3: a table-driven MC/DC-style test.
// For each decision every condition is shown to flip the outcome by itself: each row names the
// condition it flips and the row it is paired with, holds the other conditions at that row's values
// (checked through the telemetry), and states the outcome.
//
//   time:     release = window open                                  (validity: reason only)
//   baseline: release = (open & valid & known & decreasing & below) | closing
//   modified: release = (open & valid & rss & (pitch | fallback)) | closing
//             rss = known & decreasing & below;  pitch = band & direction (& pitch known)
#include <doctest/doctest.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "chutesim/sdr/strategies.h"
#include "strategy_test_support.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

namespace {

using Frames = std::vector<std::pair<double, double>>;  // (q, r) per frame, rad/s

// A rocking prefix: q goes 0 .. 1 .. -1 .. 0.5 (r = 0), so |q| has peaks at 1 and troughs at 0
// and q has its maximum 1 and minimum -1.
Frames prefix() { return {{0, 0}, {.5, 0}, {1, 0}, {.5, 0}, {0, 0}, {-.5, 0}, {-1, 0}, {-.5, 0}, {0, 0}, {.5, 0}}; }

Frames withTail(Frames f, const Frames& tail) {
  f.insert(f.end(), tail.begin(), tail.end());
  return f;
}

// The reference history: q back up to 1 then falling 0.6, 0.2 (r = 0): RSS 20 % of its range and
// falling; pitch percentage 2 * 60 - 100 = 20 % and falling.
Frames reference() { return withTail(prefix(), {{1, 0}, {.6, 0}, {.2, 0}}); }

// The same with a yaw ramp r = 0, 1, ..., 10 under the prefix, then falling: the RSS rises
// monotonically to its peak (no trough yet: percentage unknown); q is unchanged.
Frames rssUnknown() {
  Frames f = reference();
  for (std::size_t i = 0; i < f.size(); ++i) f[i].second = static_cast<double>(i);
  f[f.size() - 2].second = 5.0;
  f[f.size() - 1].second = 0.1;
  return f;
}

// RSS rising again after a trough at 0.2: 0.29, 11 % of the range, low but increasing.
Frames rssRising() { return withTail(reference(), {{.15, .25}}); }
// RSS falling but at 45 % of the range (r = 0.4 adds to |q| = 0.2); pitch as the reference.
Frames rssHigh() { return withTail(prefix(), {{1, 0}, {.6, 0}, {.2, .4}}); }
// RSS peak raised by the yaw rate (3.16), RSS at 19 % and falling; q at 0.6: pitch 60 %, outside.
Frames pitchOutOfBand() { return withTail(prefix(), {{1, 3}, {.8, 1}, {.6, 0}}); }
// The reference mirrored in q: the RSS is identical; pitch -20 % and increasing.
Frames pitchWrongWay() {
  Frames f = reference();
  for (auto& fr : f) fr.first = -fr.first;
  return f;
}
// q constant (no pitch extremum: percentage unknown); the RSS from r as the reference's |q|.
Frames pitchUnknown() {
  Frames f = reference();
  for (auto& fr : f) {
    fr.second = fr.first;
    fr.first = 0.05;
  }
  return f;
}

struct Final {
  bool open = true;
  double since_open_s = 1.0;
  double to_close_s = 5.0;  // > one frame: not closing
  bool valid = true;
};
Final closed() { Final f; f.open = false; f.since_open_s = 0; f.to_close_s = 0; return f; }
Final closing() { Final f; f.to_close_s = 0.01; return f; }
Final invalid() { Final f; f.valid = false; return f; }
Final fallbackTime() { Final f; f.since_open_s = 3.5; return f; }

struct Row {
  const char* flips;   // the condition this row flips
  const char* paired;  // the row it is paired with
  Frames frames;
  Final last;
  bool rss_condition, pitch_condition;  // telemetry of the last frame (held or flipped)
  bool release;
  ReleaseReason reason;
  std::uint32_t events;
};

Decision runRow(Strategy& s, const Row& row) {
  Decision d;
  for (std::size_t i = 0; i < row.frames.size(); ++i) {
    NavState n = hangingState(row.frames[i].first, row.frames[i].second);
    n.t_s = 0.025 * static_cast<double>(i);
    // Earlier frames only build the history (window closed: no release), so the last decides.
    n.window.open = false;
    if (i + 1 == row.frames.size()) {
      n.window.open = row.last.open;
      n.window.time_since_open_s = row.last.since_open_s;
      n.window.time_to_close_s = row.last.to_close_s;
      if (!row.last.valid) n.p_radps = 25.0;  // out of range (|p| < 20 rad/s)
    }
    d = s.step(n);
  }
  return d;
}

void checkRow(Strategy& s, const Row& row, bool check_pitch) {
  CAPTURE(row.flips);
  CAPTURE(row.paired);
  s.reset();
  const Decision d = runRow(s, row);
  if (row.last.valid) {
    CHECK(d.telemetry.rss_condition == row.rss_condition);
    if (check_pitch) CHECK(d.telemetry.pitch_condition == row.pitch_condition);
  }
  CHECK(d.release == row.release);
  CHECK(d.reason == row.reason);
  CHECK(d.events == row.events);
}

constexpr auto kNone = ReleaseReason::kNone;
constexpr auto kRss = ReleaseReason::kRssCondition;
constexpr auto kBoth = ReleaseReason::kRssAndPitch;
constexpr auto kForced = ReleaseReason::kForcedAtClose;

}  // namespace

TEST_CASE("REQ-BASE-2 REQ-GEN-2 REQ-GEN-3: MC/DC of the baseline decision") {
  const std::vector<Row> rows = {
      {"(reference: all true)", "-", reference(), Final{}, true, false, true, kRss, kEventNone},
      {"window open", "reference", reference(), closed(), true, false, false, kNone, kEventNone},
      {"percentage known", "reference", rssUnknown(), Final{}, false, false, false, kNone, kEventNone},
      {"decreasing", "reference", rssRising(), Final{}, false, false, false, kNone, kEventNone},
      {"below trigger", "reference", rssHigh(), Final{}, false, false, false, kNone, kEventNone},
      {"valid input", "reference", reference(), invalid(), false, false, false, kNone, kEventInvalidInput},
      {"closing", "below trigger", rssHigh(), closing(), false, false, true, kForced, kEventForcedAtClose},
  };
  BaselineStrategy s;
  for (const Row& r : rows) checkRow(s, r, false);
}

TEST_CASE("REQ-MOD-1 REQ-MOD-2 REQ-MOD-3 REQ-GEN-2 REQ-GEN-3: MC/DC of the modified decision") {
  const std::vector<Row> rows = {
      {"(reference: all true)", "-", reference(), Final{}, true, true, true, kBoth, kEventNone},
      {"window open", "reference", reference(), closed(), true, true, false, kNone, kEventNone},
      {"RSS percentage known", "reference", rssUnknown(), Final{}, false, true, false, kNone, kEventNone},
      {"RSS decreasing", "reference", rssRising(), Final{}, false, true, false, kNone, kEventNone},
      {"RSS below trigger", "reference", rssHigh(), Final{}, false, true, false, kNone, kEventNone},
      {"pitch band", "reference", pitchOutOfBand(), Final{}, true, false, false, kNone, kEventNone},
      {"pitch direction", "reference", pitchWrongWay(), Final{}, true, false, false, kNone, kEventNone},
      {"pitch percentage known", "reference", pitchUnknown(), Final{}, true, false, false, kNone, kEventNone},
      {"fallback timer", "pitch band", pitchOutOfBand(), fallbackTime(), true, false, true, kRss, kEventFallback},
      {"valid input", "reference", reference(), invalid(), false, false, false, kNone, kEventInvalidInput},
      {"closing", "RSS below trigger", rssHigh(), closing(), false, true, true, kForced, kEventForcedAtClose},
  };
  ModifiedStrategy s;
  for (const Row& r : rows) checkRow(s, r, true);
}

TEST_CASE("REQ-MOD-3: MC/DC of the direction parameter (the same history, the other direction)") {
  ModifiedParams inc;
  inc.direction = PitchDirection::kIncreasing;
  ModifiedStrategy s(inc);
  checkRow(s, {"direction parameter", "modified reference", reference(), Final{}, true, false, false, kNone, kEventNone},
           true);
  checkRow(s, {"direction parameter", "pitch direction", pitchWrongWay(), Final{}, true, true, true, kBoth, kEventNone},
           true);
}

TEST_CASE("REQ-TIME-1 REQ-GEN-2 REQ-GEN-3: MC/DC of the time decision") {
  // release = window open; an invalid frame changes only the reason (forced through the open
  // window, REQ-GEN-3), never the outcome.
  const Frames one = {{0.1, 0.0}};
  const std::vector<Row> rows = {
      {"(reference: open)", "-", one, Final{}, false, false, true, ReleaseReason::kWindowOpen, kEventNone},
      {"window open", "reference", one, closed(), false, false, false, kNone, kEventNone},
      {"valid input (reason only)", "reference", one, invalid(), false, false, true, kForced,
       kEventInvalidInput | kEventForcedAtClose},
      {"window open (invalid)", "valid input", one, [] { Final f = invalid(); f.open = false; return f; }(), false,
       false, false, kNone, kEventInvalidInput},
  };
  TimeStrategy s;
  for (const Row& r : rows) checkRow(s, r, false);
}
