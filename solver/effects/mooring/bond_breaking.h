#pragma once
/// Bond release past the breaking strain (the seed's "collapsing condition", §3.4): built only
/// when the scene sets /mooring/breaking_strain. The test runs inside the bond loop of the
/// mooring (core/line_system.h), so this effect only switches it on there.
#include "effects/effect.h"
#include "effects/mooring/mooring_edem.h"

namespace shelter {

/// Switches on bond breaking in the mooring's lines.
class BondBreaking : public Effect {
 public:
  /// Keeps the strain past which a bond is released.
  explicit BondBreaking(double strain) : strain_(strain) {}
  std::string name() const override { return "bond_breaking"; }
  std::vector<StageAccess> access() const override { return {}; }
  std::vector<std::string> hosts() const override { return {"mooring_edem"}; }
  void connect(const std::vector<Effect*>& all) override {
    for (Effect* e : all)
      if (auto* m = dynamic_cast<MooringEdem*>(e)) m->lines().set_breaking_strain(strain_);
  }

 private:
  double strain_;
};

}  // namespace shelter
