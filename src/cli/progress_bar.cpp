#include "cli/progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace chutesim::cli {

ProgressBar::ProgressBar(std::string label)
    : m_label(std::move(label)), m_enabled(isatty(STDERR_FILENO) == 1), m_start(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::finish() {
  if (m_drawn) std::fputc('\n', stderr);
  m_drawn = false;
}

void ProgressBar::update(int done, int total) {
  if (!m_enabled || total <= 0) return;
  constexpr int kWidth = 30;
  const double f = static_cast<double>(done) / total;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  const double eta = done > 0 ? elapsed * (total - done) / done : 0.0;
  char bar[kWidth + 1];
  const int filled = static_cast<int>(f * kWidth);
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kWidth] = '\0';
  std::fprintf(stderr, "\r%s [%s] %d/%d %3.0f%%  ETA %.0f s ", m_label.c_str(), bar, done, total, 100 * f, eta);
  std::fflush(stderr);
  m_drawn = true;
}

}  // namespace chutesim::cli
