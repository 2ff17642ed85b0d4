#include "progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace airground::datasets {

ProgressBar::ProgressBar(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void ProgressBar::update(std::size_t done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  constexpr int kWidth = 30;
  const double f = total_ ? static_cast<double>(done) / total_ : 1.0;
  const int filled = static_cast<int>(f * kWidth);
  const double s = std::chrono::duration<double>(now - start_).count();
  const double rate = s > 0 ? done / s : 0.0;
  const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
  std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu  %.1f/s  ETA %.0fs ", label_.c_str(), filled,
               "##############################", kWidth - filled, "", done, total_, rate, eta);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_) std::fprintf(stderr, "\n");
}

}  // namespace airground::datasets
