#pragma once
/// A design tsunami at full scale made a model bore: the target depth and speed at the `toe`
/// gauge at model scale by Froude similarity, and the height of the water column whose
/// dam-break bore gives them by Ritter's solution (Ritter 1892, Z. Ver. Dtsch. Ing. 36,
/// 947-954): released from a depth h0 onto a
/// dry bed, at x/t = xi downstream of the gate the flow is h = (2 c0 - xi)^2 / (9 g) and
/// u = 2 (c0 + xi) / 3 with c0 = sqrt(g h0), for -c0 <= xi <= 2 c0. Its Froude number
/// F = u / sqrt(g h) = 2 (c0 + xi) / (2 c0 - xi) gives xi, and then h0 = h (F + 2)^2 / 4 at any
/// F: F = 1 is the gate's section (h = 4 h0 / 9), F > 1 lies downstream of the gate and F < 1
/// upstream of it, inside the reservoir's rarefaction (the seed's bore at the toe reads
/// F = 0.90). The first guess sets the height and leaves the gate where the scene puts it; the
/// gate's distance from the gauge sets the Froude number a run reads, and the calibration
/// (optimizer/study/tsunami_calibration.h) moves both. Bed friction, the channel's length and
/// the front's shape make the simulated bore differ from Ritter's, and each run reports how far
/// (`h2_target`, `u2_target`, `h2_error`, `u2_error`).
#include <array>

#include "scene/json_reader.h"
#include "scene/scene.h"

namespace shelter {

/// Length (s) of the window before the impact starts over which the `toe` gauge's H2 and U2
/// are averaged (the run's metrics h2 and u2; seed Sec. 4.1), which a calibration reads.
constexpr double kBoreWindowS = 0.1;

/// The bore a design tsunami asks for at the scene's scale.
struct ModelBore {
  double h2 = 0;         ///< depth at the toe gauge (m)
  double u2 = 0;         ///< speed at the toe gauge (m/s)
  double froude = 0;     ///< u2 / sqrt(g h2)
  double column_h0 = 0;  ///< the column height Ritter's solution asks for (m)
};

/// The model bore of `tsunami` at `scale` under gravity `g`.
ModelBore model_bore(const DesignTsunami& tsunami, const ModelScale& scale, double g);

/// A water column by its height and its downstream face, the gate.
struct RitterColumn {
  double h0 = 0;      ///< height (m)
  double gate_x = 0;  ///< x of the downstream face (m)
};

/// Ritter's flow at x, `t` seconds after a column of height `h0` with its gate at `gate_x` is
/// released: depth and speed ({h, u}). xi = (x - gate_x) / t, clamped to Ritter's fan
/// [-c0, 2 c0] (undisturbed water upstream of it, the dry bed downstream).
std::array<double, 2> ritter_flow(const RitterColumn& column, double x, double t, double g);

/// The column whose Ritter flow at `x`, `t` seconds after release, is depth `h` at speed `u`:
/// F = u / sqrt(g h) gives xi / c0 = 2 (F - 1) / (F + 2), then c0 = 3 sqrt(g h) / (2 - xi / c0)
/// and the gate at x - xi t. F > 1 puts the gate upstream of x, F < 1 downstream (x inside
/// the reservoir). The inverse of ritter_flow for h, u > 0.
RitterColumn ritter_column(double h, double u, double x, double t, double g);

/// Sets the first water column from the scene's design tsunami: its calibrated /tsunami/column
/// when given, else Ritter's height; problems under /tsunami (no scale, no column, a column
/// taller than the domain, a gate outside the channel).
void apply_design_tsunami(JsonReader& r, Scene& s);

}  // namespace shelter
