// Which geom pairs MuJoCo's narrow phase is asked about.
//
// MuJoCo 2.2.2 tests every geom pair of two nearby bodies whose bounding spheres overlap. The
// hot plate's rim and the tray's lips are long thin boxes, so their spheres cover the whole
// plate: every step, each of the object's 16 contact geoms went through a capsule–box test
// against every rim and lip, nearly always to find nothing. MuJoCo's collision stage took
// 41 µs of a 123 µs step of the world (its own timers, mjcb_time), 15 µs with this filter.
//
// The filter installed here keeps MuJoCo's own rules (contype/conaffinity; no contact inside
// one welded body or with its parent) and also discards a pair whose oriented bounding boxes
// are apart, by more than the contact margin, along one of their six face normals. Such geoms
// cannot touch, so the narrow phase would have returned no contact for them, and every step
// of the simulation is bit for bit what it is without the filter.
#pragma once

struct mjModel_;
struct mjData_;

namespace turner::sil {

// The filter's verdict on one geom pair: true when the pair cannot produce a contact.
// A plane counts as the half-space behind it; height fields and meshes are only held to
// MuJoCo's own rules.
[[nodiscard]] bool cannot_touch(const mjModel_* m, const mjData_* d, int geom1, int geom2);

// Makes cannot_touch MuJoCo's contact filter (mjcb_contactfilter, a global of the library,
// so for every model of the process). Safe to call from several threads, any number of times.
void install_contact_filter();

}  // namespace turner::sil
