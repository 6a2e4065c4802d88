#pragma once
/// VTK snapshots every `output.vtk_every` seconds, each set with a .pvd time collection that
/// ParaView opens: the fluid (pressure, density, velocity), the shelter's boundary particles
/// when it has them (with fluid), and the mooring's line elements (velocity, wetted fraction) when
/// it is moored; the walls once.
#include "effects/effect.h"
#include "scene/scene.h"

namespace shelter {

class LineSystem;

/// Writes DIR/vtk/{fluid,body,mooring}_NNNNN.vtp, DIR/vtk/walls.vtp and
/// DIR/{fluid,body,mooring}.pvd.
class VtkOutput : public Effect {
 public:
  /// every: snapshot interval (s); dir: the run's output directory; body: the scene places
  /// body particles (a shelter in fluid); fluid: the scene has fluid (else only the lines).
  VtkOutput(double every, std::string dir, bool body, bool fluid)
      : every_(every), dir_(std::move(dir)), has_body_(body), has_fluid_(fluid) {}
  std::string name() const override { return "vtk_output"; }
  std::vector<StageAccess> access() const override;
  void connect(const std::vector<Effect*>& all) override;
  void init(SimState& st) override;
  void run(Stage stage, SimState& st) override;
  void finish(SimState& st) override;

 private:
  void snapshot(SimState& st);
  double every_, next_ = 0;
  std::string dir_;
  bool has_body_, has_fluid_;
  const LineSystem* lines_ = nullptr;
  std::vector<std::pair<double, std::string>> fluid_, body_, mooring_;
};

}  // namespace shelter
