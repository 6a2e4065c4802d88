#pragma once
/// A design tsunami at full scale made a model bore: the target depth and speed at the `toe`
/// gauge at model scale by Froude similarity, and the height of the water column whose
/// dam-break bore gives them by Ritter's solution (Ritter 1892, Z. Ver. Dtsch. Ing. 36,
/// 947-954): released from a depth h0 onto a
/// dry bed, at x/t = xi downstream of the gate the flow is h = (2 c0 - xi)^2 / (9 g) and
/// u = 2 (c0 + xi) / 3 with c0 = sqrt(g h0). Its Froude number F = u / sqrt(g h) = 2 (c0 + xi) /
/// (2 c0 - xi) gives xi, and then h0 = h (F + 2)^2 / 4. F = 1 is the gate's section (h = 4 h0 / 9);
/// a target below F = 1 is taken at F = 1, since Ritter's flow downstream of the gate is never
/// subcritical (the seed's bore at the toe reads F = 0.90). This is the first guess: bed
/// friction, the channel's length and the gauge's distance make the simulated bore differ, and
/// the run reports how far (`h2_target`, `u2_target`, `h2_error`, `u2_error`).
#include "scene/json_reader.h"
#include "scene/scene.h"

namespace shelter {

/// The bore a design tsunami asks for at the scene's scale.
struct ModelBore {
  double h2 = 0;         ///< depth at the toe gauge (m)
  double u2 = 0;         ///< speed at the toe gauge (m/s)
  double froude = 0;     ///< u2 / sqrt(g h2)
  double column_h0 = 0;  ///< the column height Ritter's solution asks for (m)
};

/// The model bore of `tsunami` at `scale` under gravity `g`.
ModelBore model_bore(const DesignTsunami& tsunami, const ModelScale& scale, double g);

/// Sets the first water column's height from the scene's design tsunami; problems under
/// /tsunami (no scale, no column, a column taller than the domain).
void apply_design_tsunami(JsonReader& r, Scene& s);

}  // namespace shelter
