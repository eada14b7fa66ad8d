// Mass, first moment and Lloyd energy of a clipped Voronoi cell, accumulated tetrahedron by tetrahedron
// (paper section 4.3).
#pragma once

#include "graphcvt/types.h"

namespace graphcvt {

struct CellMoments {
  double mass = 0;                   // m_k = integral of 1 over Vor(p_k) ∩ Omega
  Vec3 first_moment = Vec3::Zero();  // integral of x; the centroid c_k is first_moment / mass (Eq. 7)
  double energy = 0;                 // f(p_k) = integral of |x - p_k|^2 (Eq. 1)

  // Adds the oriented tetrahedron (p, q1, q2, q3), U_i = q_i - p, counted `weight` times (a winding number):
  // V = det(U1,U2,U3)/6, energy += V/10 (U1.U1 + U2.U2 + U3.U3 + U1.U2 + U2.U3 + U3.U1) (section 4.3).
  void add_tetrahedron(const Vec3& p, const Vec3& q1, const Vec3& q2, const Vec3& q3, double weight = 1.0) {
    const Vec3 u1 = q1 - p, u2 = q2 - p, u3 = q3 - p;
    const double v = weight * u1.dot(u2.cross(u3)) / 6.0;
    mass += v;
    first_moment += v * 0.25 * (p + q1 + q2 + q3);
    energy +=
        v / 10.0 * (u1.squaredNorm() + u2.squaredNorm() + u3.squaredNorm() + u1.dot(u2) + u2.dot(u3) + u3.dot(u1));
  }

  // The centroid c_k, or the apex p when the cell is empty (never NaN).
  Vec3 centroid_or(const Vec3& p) const { return mass > 0 ? Vec3(first_moment / mass) : p; }
};

}  // namespace graphcvt
