#pragma once
/// Where the lines of a scene's mooring run (Ardianti et al. 2017, §4.2):
/// - `corners4`: one line from each corner of the keel footprint, 45 degrees out in plan (the
///   seed's four-point mooring); lines 1-2 at the bow (-y, +y), 3-4 at the stern (-y, +y);
/// - `corners4+sides2`: the same and two more from the middle of the long sides, square to
///   them (the seed's six-point mooring), lines 5 (-y) and 6 (+y);
/// - `explicit`: the fairlead and anchor of every line as given.
/// Fairleads of the named layouts sit one element radius above the keel; anchors one radius
/// above the floor, at the distance that makes the chord line_length (1 - slack).
/// Initial element centres run straight from anchor to fairlead when the chord is at least the
/// line length, and along a circular arc in the horizontal plane through the chord when the line
/// is slack (a slack line lies on the ground).
#include <Eigen/Core>
#include <vector>

#include "scene/scene.h"

namespace shelter {

/// One line as built: its fairlead on the hull and its anchor on the ground.
struct LineAnchorage {
  Eigen::Vector3d fairlead_body;  ///< body frame (origin at the keel centre)
  Eigen::Vector3d fairlead;       ///< world, at the initial pose
  Eigen::Vector3d anchor;         ///< world
};

/// The lines of the scene's mooring (the scene must have a moored shelter).
std::vector<LineAnchorage> mooring_anchorages(const Scene& scene);

/// Centres of `n` elements from `anchor` to `fairlead` along a line of unstretched `length`.
std::vector<Eigen::Vector3d> initial_line_centres(const Eigen::Vector3d& anchor,
                                                  const Eigen::Vector3d& fairlead, double length,
                                                  int n);

}  // namespace shelter
