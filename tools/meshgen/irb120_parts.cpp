#include "meshgen/irb120_parts.hpp"

#include <cmath>
#include <stdexcept>

namespace armsight::meshgen {
namespace {
using V = Eigen::Vector3d;
const V X = V::UnitX(), Y = V::UnitY(), Z = V::UnitZ();

/// A box spanning [lo, hi] whose four edges along z are rounded with radius r (fillets): two
/// boxes shrunk by r in x and in y, and a cylinder along each edge.
std::vector<Solid> FilletedBoxZ(const V& lo, const V& hi, double r) {
  std::vector<Solid> out = {Box({lo.x() + r, lo.y(), lo.z()}, {hi.x() - r, hi.y(), hi.z()}),
                            Box({lo.x(), lo.y() + r, lo.z()}, {hi.x(), hi.y() - r, hi.z()})};
  for (const double x : {lo.x() + r, hi.x() - r}) {
    for (const double y : {lo.y() + r, hi.y() - r})
      out.push_back(Cylinder({x, y, 0}, Z, r, lo.z(), hi.z(), 16));
  }
  return out;
}

void Add(Part& part, std::vector<Solid> solids) {
  for (auto& s : solids) part.solids.push_back(std::move(s));
}

Part& Find(std::vector<NamedPart>& parts, const std::string& link) {
  for (auto& p : parts) {
    if (p.link == link) return p.part;
  }
  throw std::logic_error("no part " + link);
}
}  // namespace

// Joint axes (paper-notes, ABB product specification): joint 2 at z = 0.290, joint 3 at z = 0.560,
// forearm (joint 4) axis at z = 0.630, wrist centre (joint 5) at x = 0.302, flange at x = 0.374.
// The shapes below are given relative to each link's own joint origin.
std::vector<NamedPart> Irb120Parts() {
  std::vector<NamedPart> parts;

  // Base: foot plate, cable-connector housing at the back, fixed lower part of the axis-1 housing.
  // Overall about 0.30 x 0.18 x 0.17 m.
  parts.push_back({"base_link",
                   {{Box({-0.09, -0.09, 0.0}, {0.09, 0.09, 0.08}),
                     Box({-0.21, -0.07, 0.0}, {-0.09, 0.07, 0.10}),
                     Cylinder({0, 0, 0}, Z, 0.08, 0.08, 0.17)}}});

  // Link 1 (rotates about z): turntable column and the shoulder housing of the joint-2 motor,
  // which sits to the -y side; the upper arm attaches on +y.
  parts.push_back({"link_1",
                   {{Cylinder({0, 0, 0}, Z, 0.075, 0.17, 0.24),
                     Box({-0.065, -0.075, 0.20}, {0.065, 0.055, 0.29}),
                     Cylinder({0, 0, 0.29}, Y, 0.066, -0.095, 0.055)}}});

  // Link 2 (upper arm, rotates about y at z = 0): a beam on the +y side from joint 2 to joint 3.
  parts.push_back({"link_2",
                   {{Box({-0.045, 0.055, 0.0}, {0.045, 0.115, 0.27}),
                     Cylinder({0, 0, 0}, Y, 0.060, 0.055, 0.115),
                     Cylinder({0, 0, 0.27}, Y, 0.050, 0.055, 0.115)}}});

  // Link 3 (elbow housing, rotates about y at z = 0): elbow hub, housing up to the forearm axis
  // (z = 0.07) and the joint-4 motor sticking out backwards along it.
  parts.push_back({"link_3",
                   {{Cylinder({0, 0, 0}, Y, 0.055, -0.055, 0.055),
                     Box({-0.10, -0.055, 0.0}, {0.07, 0.055, 0.07}),
                     Cylinder({0, 0, 0.07}, X, 0.052, -0.13, 0.10)}}});

  // Link 4 (forearm, rotates about x at the forearm axis): tube, a cable box on top that breaks
  // its symmetry, and the fork that carries the wrist.
  parts.push_back(
      {"link_4",
       {{Cylinder({0, 0, 0}, X, 0.042, 0.10, 0.23), Box({0.12, -0.02, 0.03}, {0.20, 0.02, 0.056}),
         Box({0.22, -0.05, -0.035}, {0.26, 0.05, 0.035}),
         Box({0.26, 0.03, -0.03}, {0.33, 0.05, 0.03}),
         Box({0.26, -0.05, -0.03}, {0.33, -0.03, 0.03})}}});

  // Link 5 (wrist, rotates about y at the wrist centre): hub between the fork plates and the
  // neck towards the flange.
  parts.push_back(
      {"link_5",
       {{Cylinder({0, 0, 0}, Y, 0.032, -0.03, 0.03), Cylinder({0, 0, 0}, X, 0.030, 0.0, 0.062)}}});

  // Link 6 (flange, rotates about x; origin on the flange face): a disc, symmetric about its
  // axis, as on the real robot: joint 6 is invisible to a depth camera without a tool.
  parts.push_back({"link_6", {{Cylinder({0, 0, 0}, X, 0.020, -0.010, 0.0)}}});
  return parts;
}

std::vector<NamedPart> Irb120AsBuiltParts() {
  std::vector<NamedPart> parts = Irb120Parts();

  // Base: the axis-1 housing 4 mm wider; four M10 bolt heads on the foot plate.
  Part& base = Find(parts, "base_link");
  base.solids[2] = Cylinder({0, 0, 0}, Z, 0.084, 0.08, 0.17);
  for (const double x : {-0.072, 0.072}) {
    for (const double y : {-0.072, 0.072})
      base.solids.push_back(Cylinder({x, y, 0}, Z, 0.009, 0.08, 0.088, 12));
  }

  // Link 1: the shoulder housing with filleted vertical edges, and four bolt heads on the
  // joint-2 motor cover (its end at y = -0.095).
  Part& l1 = Find(parts, "link_1");
  l1.solids.erase(l1.solids.begin() + 1);
  Add(l1, FilletedBoxZ({-0.065, -0.075, 0.20}, {0.065, 0.055, 0.29}, 0.018));
  for (int k = 0; k < 4; ++k) {
    const double a = M_PI / 4 + k * M_PI / 2;
    l1.solids.push_back(Cylinder({0.045 * std::cos(a), 0, 0.29 + 0.045 * std::sin(a)}, Y, 0.006,
                                 -0.102, -0.094, 12));
  }

  // Link 2: the upper-arm beam 4 mm wider with rounded edges, and a cable hose (26 mm) along
  // its back from the shoulder to the elbow.
  Part& l2 = Find(parts, "link_2");
  l2.solids.erase(l2.solids.begin());
  Add(l2, FilletedBoxZ({-0.047, 0.053, 0.0}, {0.047, 0.117, 0.27}, 0.015));
  l2.solids.push_back(Cylinder({-0.060, 0.085, 0}, Z, 0.013, 0.03, 0.25, 20));

  // Link 3: the elbow housing 8 mm longer at the back, and the hose arching over it.
  Part& l3 = Find(parts, "link_3");
  l3.solids[1] = Box({-0.108, -0.055, 0.0}, {0.07, 0.055, 0.07});
  l3.solids.push_back(Cylinder({0, 0, 0.135}, X, 0.012, -0.09, 0.05, 20));
  l3.solids.push_back(Box({-0.10, -0.012, 0.07}, {-0.08, 0.012, 0.135}));

  // Link 4: the forearm tube 2 mm thicker.
  Part& l4 = Find(parts, "link_4");
  l4.solids[0] = Cylinder({0, 0, 0}, X, 0.044, 0.10, 0.23);
  return parts;
}

Part GripperPart() {
  // tool0 frame: z out of the flange.
  return {{Cylinder({0, 0, 0}, Z, 0.025, 0.0, 0.012),
           Box({-0.020, -0.045, 0.012}, {0.020, 0.045, 0.040}),
           Box({-0.008, 0.022, 0.040}, {0.008, 0.034, 0.100}),
           Box({-0.008, -0.034, 0.040}, {0.008, -0.022, 0.100}),
           Box({0.020, -0.015, 0.012}, {0.050, 0.015, 0.035})}};
}

}  // namespace armsight::meshgen
