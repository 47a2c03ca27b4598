#include "turner/sil/contact_filter.hpp"

#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <mutex>
#include <optional>

namespace turner::sil {
namespace {

// Half extents of a geom's bounding box in its own frame, for the primitive shapes.
std::optional<std::array<double, 3>> half_extents(const mjModel* m, int g) {
  const double* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: return std::array<double, 3>{s[0], s[0], s[0]};
    case mjGEOM_CAPSULE: return std::array<double, 3>{s[0], s[0], s[0] + s[1]};
    case mjGEOM_CYLINDER: return std::array<double, 3>{s[0], s[0], s[1]};
    case mjGEOM_ELLIPSOID:
    case mjGEOM_BOX: return std::array<double, 3>{s[0], s[1], s[2]};
    default: return std::nullopt;
  }
}

// MuJoCo's rules for a dynamic pair, which a user filter replaces.
bool excluded_by_model(const mjModel* m, int g1, int g2) {
  const int type1 = m->geom_contype[g1], affinity1 = m->geom_conaffinity[g1];
  const int type2 = m->geom_contype[g2], affinity2 = m->geom_conaffinity[g2];
  if ((type1 & affinity2) == 0 && (type2 & affinity1) == 0) return true;
  const int weld1 = m->body_weldid[m->geom_bodyid[g1]];
  const int weld2 = m->body_weldid[m->geom_bodyid[g2]];
  if (weld1 == weld2) return true;
  const bool filter_parent = (m->opt.disableflags & mjDSBL_FILTERPARENT) == 0 && weld1 != 0 && weld2 != 0;
  return filter_parent &&
         (weld1 == m->body_weldid[m->body_parentid[weld2]] || weld2 == m->body_weldid[m->body_parentid[weld1]]);
}

// The margin MuJoCo gives the pair, and a micrometre more so that rounding in the test below
// never discards a pair the narrow phase would find touching.
double contact_margin(const mjModel* m, int g1, int g2) {
  double margin = std::fmax(m->geom_margin[g1], m->geom_margin[g2]);
  if ((m->opt.enableflags & mjENBL_OVERRIDE) != 0) margin = std::fmax(margin, m->opt.o_margin);
  return margin + 1e-6;
}

// How far a geom's bounding box reaches from its centre along the unit direction n: its half
// extents h along its axes, the columns of its row-major rotation r.
double reach_along(const double n[3], const double* r, const std::array<double, 3>& h) {
  double reach = 0.0;
  for (std::size_t j = 0; j < 3; ++j) reach += std::fabs(n[0] * r[j] + n[1] * r[3 + j] + n[2] * r[6 + j]) * h[j];
  return reach;
}

// The distance between two centres along n, t being the vector from one to the other.
double apart_along(const double n[3], const double t[3]) { return std::fabs(n[0] * t[0] + n[1] * t[1] + n[2] * t[2]); }

// A plane is a half-space: a geom entirely in front of it, by more than the margin, is clear.
bool in_front_of_plane(const mjModel* m, const mjData* d, int plane, int g) {
  const auto b = half_extents(m, g);
  if (!b) return false;
  const double* rp = d->geom_xmat + 9 * plane;
  const double n[3] = {rp[2], rp[5], rp[8]};
  double distance = 0.0;
  for (int i = 0; i < 3; ++i) distance += n[i] * (d->geom_xpos[3 * g + i] - d->geom_xpos[3 * plane + i]);
  return distance > reach_along(n, d->geom_xmat + 9 * g, *b) + contact_margin(m, plane, g);
}

// Whether the face normals of the first box separate it from the second (a subset of the 15
// axes of the separating axis test: a pair it keeps may still be apart, one it discards is).
bool separated_by_faces_of(const double* r1, const std::array<double, 3>& h1, const double* r2,
                           const std::array<double, 3>& h2, const double t[3], double margin) {
  for (std::size_t k = 0; k < 3; ++k) {
    const double n[3] = {r1[k], r1[3 + k], r1[6 + k]};
    if (apart_along(n, t) > h1[k] + reach_along(n, r2, h2) + margin) return true;
  }
  return false;
}

int filter(const mjModel* m, mjData* d, int g1, int g2) { return cannot_touch(m, d, g1, g2) ? 1 : 0; }

}  // namespace

bool cannot_touch(const mjModel* m, const mjData* d, int g1, int g2) {
  if (excluded_by_model(m, g1, g2)) return true;
  if (m->geom_type[g1] == mjGEOM_PLANE) return in_front_of_plane(m, d, g1, g2);
  if (m->geom_type[g2] == mjGEOM_PLANE) return in_front_of_plane(m, d, g2, g1);
  const auto a = half_extents(m, g1);
  const auto b = half_extents(m, g2);
  if (!a || !b) return false;
  const double* ra = d->geom_xmat + 9 * g1;
  const double* rb = d->geom_xmat + 9 * g2;
  double t[3];
  for (int i = 0; i < 3; ++i) t[i] = d->geom_xpos[3 * g2 + i] - d->geom_xpos[3 * g1 + i];
  const double margin = contact_margin(m, g1, g2);
  // MuJoCo passes the pair in the order of the geom types, boxes last: the rims' and lips'
  // thin sides, which separate most pairs, are tried first.
  return separated_by_faces_of(rb, *b, ra, *a, t, margin) || separated_by_faces_of(ra, *a, rb, *b, t, margin);
}

void install_contact_filter() {
  static std::once_flag once;
  std::call_once(once, [] { mjcb_contactfilter = filter; });
}

}  // namespace turner::sil
