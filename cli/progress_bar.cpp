#include "progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shelter::cli {

bool ProgressBar::stderr_is_terminal() {
  return isatty(STDERR_FILENO) == 1;
}

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[64];
  const long t = std::lround(s);
  if (t >= 3600)
    std::snprintf(buf, sizeof(buf), "%ld h %02ld min", t / 3600, (t % 3600) / 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof(buf), "%ld min %02ld s", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof(buf), "%ld s", t);
  return buf;
}

void ProgressBar::update(double fraction, double elapsed_s, const std::string& status) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  // The measured rate once something is done; until then the cost model's prediction.
  double eta = fraction > 0 ? elapsed_s * (1.0 - fraction) / fraction : -1.0;
  if (fraction <= 0 && predicted_s_ > 0) eta = std::max(0.0, predicted_s_ - elapsed_s);
  const int width = 30, filled = static_cast<int>(fraction * width);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(width - filled), '.');
  if (interactive_) {
    std::fprintf(stderr, "\r[%s] %5.1f%%  %s  ETA %s   ", bar.c_str(), 100 * fraction,
                 status.c_str(), format_duration(eta).c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "progress %5.1f%%  %s  elapsed %s  ETA %s\n", 100 * fraction,
                 status.c_str(), format_duration(elapsed_s).c_str(), format_duration(eta).c_str());
  }
  std::fflush(stderr);
}

void ProgressBar::done() {
  if (interactive_ && drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace shelter::cli
