#pragma once
/// What the pressure Poisson solve of the isph scheme needs from a moving hull to take its
/// velocity as an unknown (monolithic fluid-body coupling, effects/isph/isph_body_rows.h): the mass
/// properties and the fluid load the body was advanced with. The rigid body publishes it, the
/// Poisson solve finds it through Effect::connect (as the rigid body finds its BodyLoads).
#include <Eigen/Core>

namespace shelter {

/// The body as the Poisson solve of one step sees it.
struct BodyCoupling {
  bool active = false;  ///< the body has been advanced this step (not before the first step)
  double mass = 0;      ///< kg
  Eigen::Matrix3d inertia_world = Eigen::Matrix3d::Zero();  ///< about the cog, world axes
  Eigen::Vector3d force_held{0, 0, 0};   ///< fluid force the advance held over the step (N)
  Eigen::Vector3d moment_held{0, 0, 0};  ///< its moment about the cog (N m)
};

/// A body whose new velocity the Poisson solve may take as an unknown.
class CoupledBody {
 public:
  virtual ~CoupledBody() = default;
  /// The body's state for this step's solve.
  virtual const BodyCoupling& coupling() const = 0;
};

}  // namespace shelter
