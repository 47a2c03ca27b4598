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
  return filter_parent && (weld1 == m->body_weldid[m->body_parentid[weld2]] ||
                           weld2 == m->body_weldid[m->body_parentid[weld1]]);
}

// The margin MuJoCo gives the pair, and a micrometre more so that rounding in the test below
// never discards a pair the narrow phase would find touching.
double contact_margin(const mjModel* m, int g1, int g2) {
  double margin = std::fmax(m->geom_margin[g1], m->geom_margin[g2]);
  if ((m->opt.enableflags & mjENBL_OVERRIDE) != 0) margin = std::fmax(margin, m->opt.o_margin);
  return margin + 1e-6;
}

// A plane is a half-space: a geom entirely in front of it, by more than the margin, is clear.
bool in_front_of_plane(const mjModel* m, const mjData* d, int plane, int g) {
  const auto b = half_extents(m, g);
  if (!b) return false;
  const double* rp = d->geom_xmat + 9 * plane;
  const double* rb = d->geom_xmat + 9 * g;
  const double n[3] = {rp[2], rp[5], rp[8]};
  double distance = 0.0, reach = 0.0;
  for (int i = 0; i < 3; ++i) distance += n[i] * (d->geom_xpos[3 * g + i] - d->geom_xpos[3 * plane + i]);
  for (int j = 0; j < 3; ++j) reach += std::fabs(n[0] * rb[j] + n[1] * rb[3 + j] + n[2] * rb[6 + j]) * (*b)[static_cast<std::size_t>(j)];
  return distance > reach + contact_margin(m, plane, g);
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
  // geom_xmat is row-major; its columns are the geom's axes in the world.
  const double* ra = d->geom_xmat + 9 * g1;
  const double* rb = d->geom_xmat + 9 * g2;
  double t[3];
  for (int i = 0; i < 3; ++i) t[i] = d->geom_xpos[3 * g2 + i] - d->geom_xpos[3 * g1 + i];
  // c[i][j] = |axis i of a · axis j of b|.
  double c[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      c[i][j] = std::fabs(ra[i] * rb[j] + ra[3 + i] * rb[3 + j] + ra[6 + i] * rb[6 + j]);
    }
  }
  const double margin = contact_margin(m, g1, g2);
  // Separating axis test on the face normals of both boxes (a subset of the 15 axes, so a
  // pair it keeps may still be apart; one it discards is).
  for (int i = 0; i < 3; ++i) {
    const double distance = std::fabs(t[0] * ra[i] + t[1] * ra[3 + i] + t[2] * ra[6 + i]);
    const double reach = (*a)[i] + c[i][0] * (*b)[0] + c[i][1] * (*b)[1] + c[i][2] * (*b)[2];
    if (distance > reach + margin) return true;
  }
  for (int j = 0; j < 3; ++j) {
    const double distance = std::fabs(t[0] * rb[j] + t[1] * rb[3 + j] + t[2] * rb[6 + j]);
    const double reach = (*b)[j] + c[0][j] * (*a)[0] + c[1][j] * (*a)[1] + c[2][j] * (*a)[2];
    if (distance > reach + margin) return true;
  }
  return false;
}

void install_contact_filter() {
  static std::once_flag once;
  std::call_once(once, [] { mjcb_contactfilter = filter; });
}

}  // namespace turner::sil
