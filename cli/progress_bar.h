#pragma once
/// A progress line on stderr: a redrawn bar on a terminal, plain lines otherwise.
#include <string>

namespace shelter::cli {

/// Draws progress of a fraction with a free-text status.
class ProgressBar {
 public:
  /// interactive: redraw in place (stderr is a terminal); otherwise print a line per call.
  explicit ProgressBar(bool interactive) : interactive_(interactive) {}
  /// Shows `fraction` done (0..1), the status text and an ETA from the elapsed wall time.
  void update(double fraction, double elapsed_s, const std::string& status);
  /// The cost model's predicted total (s): the ETA until the first part is done (0 = none).
  void set_predicted_s(double seconds) { predicted_s_ = seconds; }
  /// Ends the bar (newline on a terminal).
  void done();
  /// True when stderr is a terminal.
  static bool stderr_is_terminal();

 private:
  bool interactive_;
  bool drawn_ = false;
  double predicted_s_ = 0;
};

/// "1 h 02 min", "3 min 05 s", "12 s".
std::string format_duration(double seconds);

}  // namespace shelter::cli
