#pragma once
/// The fluid's largest speed and acceleration after a force pass, for the next time step, and
/// the check that every velocity, acceleration and density is finite (shared by the
/// integrators of both schemes).
#include "core/sim_state.h"

namespace shelter {

/// Sets st.vmax and st.amax, or ends the run unstable naming the first non-finite particle.
void update_fluid_maxima(SimState& st);

}  // namespace shelter
