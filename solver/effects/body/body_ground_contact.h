#pragma once
/// Body-ground contact: spring-dashpots at points of the keel (and of the deck, for a hull that
/// capsizes) against the floor and every other wall face of the domain. The normal
/// springs are an elastomeric pad between keel and ground (scene /shelter/ground_contact;
/// default neoprene, E = 5 MPa, 5 mm), a layer of stiffness E A / t over the keel area A
/// (the compression stiffness E_c A / t of a rubber layer, Gent (ed.) 2001, Engineering with
/// Rubber, 2nd ed., here with E_c = E: the pad is not bonded, so it bulges freely), with the
/// stated damping ratio of the whole hull on the pad; a tangential
/// spring with Coulomb friction (Cundall & Strack 1979, Geotechnique 29, 47-65; the shear
/// spring and dashpot ratios k_s = k_n / (2 (1 + nu)), c_s = c_n / sqrt(2 (1 + nu)) of the
/// seed's Eqs. 18-20). The shelter rests on dry ground until the water lifts it. The contact's
/// load on the ground is the shelter's support load when it is free; a moored shelter's support
/// load is what its anchors carry, so there the keel contact is not counted.
#include <vector>

#include "effects/body/body_load.h"
#include "effects/effect.h"
#include "scene/hull_geometry.h"
#include "scene/scene.h"

namespace shelter {

/// Contact of the hull with the domain floor and walls.
class BodyGroundContact : public Effect, public BodyLoad {
 public:
  /// Reads the hull, its mass, the floor and the friction coefficient.
  explicit BodyGroundContact(const Scene& scene);
  std::string name() const override { return "body_ground_contact"; }
  std::vector<StageAccess> access() const override { return {}; }
  /// Evaluated in the 6-DOF integrator's solid sub-steps (a BodyLoad).
  std::vector<std::string> hosts() const override { return {"rigid_body_6dof"}; }
  void add_load(const RigidBody& body, double dt, Eigen::Vector3d& force, Eigen::Vector3d& torque,
                Eigen::Vector3d& ground) override;
  double stiffest_frequency(const RigidBody& body) const override;

  /// Poisson ratio in the shear spring and dashpot ratios.
  static constexpr double kPoisson = 0.3;
  /// Contact points on the keel (a 7 x 3 grid); the deck has as many more.
  static constexpr int kKeelPoints = 21;

 private:
  std::vector<Eigen::Vector3d>
      points_;  // contact points relative to the centre of gravity, body axes
  /// A wall face: points with sign * (at - x[axis]) > 0 are inside it.
  struct Plane {
    int axis;
    double sign;  // +1 for a min face (its normal into the domain is +axis), -1 for a max face
    double at;
  };
  std::vector<Plane> walls_;            // the floor first, then the other wall faces
  std::vector<Eigen::Vector3d> shear_;  // tangential spring extension per wall and point
  double mu_, kn_, cn_, kt_, ct_;
  bool carries_support_;
};

}  // namespace shelter
