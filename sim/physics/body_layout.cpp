#include "sim/physics/body_layout.hpp"

#include <Eigen/Eigenvalues>

namespace armsight::sim {

void Diagonalise(const Eigen::Matrix3d& inertia, Eigen::Matrix3d* R, Eigen::Vector3d* moments) {
  const Eigen::Matrix3d sym = 0.5 * (inertia + inertia.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(sym);
  *R = eig.eigenvectors();                    // columns: principal axes; sym = R diag R^T
  *moments = eig.eigenvalues();               // ascending
  if (R->determinant() < 0) R->col(2) *= -1;  // flipping an eigenvector keeps it one
}

BodyLayout MakeBodyLayout(const RobotModel& model) {
  const size_t n = model.links.size();
  BodyLayout layout;
  layout.body_of_link.assign(n, -1);
  layout.T_body_link.assign(n, Eigen::Isometry3d::Identity());
  for (size_t i = 0; i < n; ++i) {
    const int pj = model.links[i].parent_joint;
    if (pj < 0 || model.joints[pj].type != JointType::kFixed) {
      RigidBody b;
      b.link = static_cast<int>(i);
      b.joint = pj;
      if (pj >= 0) {
        const Joint& j = model.joints[pj];
        b.parent = layout.body_of_link[j.parent_link];
        b.T_parent_joint = layout.T_body_link[j.parent_link] * j.T_parent_joint;
      }
      b.links.push_back(static_cast<int>(i));
      layout.body_of_link[i] = static_cast<int>(layout.bodies.size());
      layout.bodies.push_back(std::move(b));
    } else {
      const Joint& j = model.joints[pj];
      const int body = layout.body_of_link[j.parent_link];
      layout.body_of_link[i] = body;
      layout.T_body_link[i] = layout.T_body_link[j.parent_link] * j.T_parent_joint;
      layout.bodies[body].links.push_back(static_cast<int>(i));
    }
  }

  for (RigidBody& b : layout.bodies) {
    // Mass properties of the merged links in the body frame: total mass, mass-weighted centre,
    // then each link's inertia rotated into body axes and moved to the common centre (parallel
    // axis theorem: I_C = sum R I R^T + m (|d|^2 1 - d d^T), d = link COM - common COM).
    double mass = 0;
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    for (int l : b.links) {
      const Inertial& in = model.links[l].inertial;
      mass += in.mass;
      weighted += in.mass * (layout.T_body_link[l] * in.com);
    }
    const Eigen::Vector3d com =
        mass > 0 ? Eigen::Vector3d(weighted / mass) : Eigen::Vector3d::Zero();
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (int l : b.links) {
      const Inertial& in = model.links[l].inertial;
      const Eigen::Matrix3d R = layout.T_body_link[l].linear();
      const Eigen::Vector3d d = layout.T_body_link[l] * in.com - com;
      I += R * in.inertia * R.transpose() +
           in.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    b.mass = mass;
    Eigen::Matrix3d R;
    Diagonalise(I, &R, &b.principal_inertia);
    b.T_body_principal = Eigen::Isometry3d::Identity();
    b.T_body_principal.linear() = R;
    b.T_body_principal.translation() = com;

    for (int l : b.links) {
      if (model.links[l].collision.empty()) continue;
      for (Mesh& shell : SplitShells(model.links[l].collision)) {
        b.shells.push_back({l, shell.Transformed(layout.T_body_link[l])});
      }
    }
  }
  return layout;
}

}  // namespace armsight::sim
