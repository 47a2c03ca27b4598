#include "turner/sil/scene.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace turner::sil {

PlanarPosition grid_position(GridPosition p) {
  // Offsets in grid steps: (+1, ·) is "upper" (away from the robot), (·, +1) is "left".
  int up = 0;
  int left = 0;
  switch (p) {
    case GridPosition::lower_left:
      up = -1;
      left = 1;
      break;
    case GridPosition::upper_left:
      up = 1;
      left = 1;
      break;
    case GridPosition::lower_right:
      up = -1;
      left = -1;
      break;
    case GridPosition::upper_right:
      up = 1;
      left = -1;
      break;
    case GridPosition::center: break;
    case GridPosition::left: left = 1; break;
    case GridPosition::lower: up = -1; break;
    case GridPosition::right: left = -1; break;
    case GridPosition::upper: up = 1; break;
  }
  return {kGridCenterX_m + up * kGridSpacing_m, kGridCenterY_m + left * kGridSpacing_m};
}

std::string_view position_name(GridPosition p) {
  switch (p) {
    case GridPosition::lower_left: return "lower_left";
    case GridPosition::upper_left: return "upper_left";
    case GridPosition::lower_right: return "lower_right";
    case GridPosition::upper_right: return "upper_right";
    case GridPosition::center: return "center";
    case GridPosition::left: return "left";
    case GridPosition::lower: return "lower";
    case GridPosition::right: return "right";
    case GridPosition::upper: return "upper";
  }
  return "unknown";
}

std::optional<GridPosition> parse_position(std::string_view name) {
  for (const GridPosition p : kAllPositions) {
    if (position_name(p) == name) return p;
  }
  return std::nullopt;
}

bool on_plate(PlanarPosition p, double radius_m, double margin_m) {
  return std::abs(p.x_m - HotPlate::kCenterX_m) <= HotPlate::kHalfX_m - radius_m - margin_m &&
         std::abs(p.y_m - HotPlate::kCenterY_m) <= HotPlate::kHalfY_m - radius_m - margin_m;
}

bool over_plate(double x_m, double y_m) {
  return std::abs(x_m - HotPlate::kCenterX_m) < HotPlate::kHalfX_m &&
         std::abs(y_m - HotPlate::kCenterY_m) < HotPlate::kHalfY_m;
}

bool over_tray(double x_m, double y_m, double margin_m) {
  return std::abs(x_m - Tray::kCenterX_m) < Tray::kHalfX_m + margin_m &&
         std::abs(y_m - Tray::kCenterY_m) < Tray::kHalfY_m + margin_m;
}

ObjectSpec object_spec(ObjectKind kind, double mass_kg) {
  if (!(mass_kg > 0.0 && mass_kg <= 0.5)) {
    throw std::invalid_argument("object mass must be in (0, 500] g, got " + std::to_string(mass_kg * 1000.0) + " g");
  }
  switch (kind) {
    case ObjectKind::pancake: return {kind, mass_kg, 0.045, 0.008, 0.25};
    case ObjectKind::fried_egg: return {kind, mass_kg, 0.048, 0.005, 0.12};
    case ObjectKind::hamburger_steak: return {kind, mass_kg, 0.036, 0.018, 0.45};
  }
  throw std::invalid_argument("unknown object kind");
}

ObjectSpec default_object(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::pancake: return object_spec(kind, 0.030);
    case ObjectKind::fried_egg: return object_spec(kind, 0.042);
    case ObjectKind::hamburger_steak: return object_spec(kind, 0.089);
  }
  throw std::invalid_argument("unknown object kind");
}

std::string_view object_name(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::pancake: return "pancake";
    case ObjectKind::fried_egg: return "fried_egg";
    case ObjectKind::hamburger_steak: return "hamburger_steak";
  }
  return "unknown";
}

ObjectKind parse_object(std::string_view name) {
  for (const ObjectKind k : {ObjectKind::pancake, ObjectKind::fried_egg, ObjectKind::hamburger_steak}) {
    if (object_name(k) == name) return k;
  }
  throw std::invalid_argument("unknown object '" + std::string(name) + "': use pancake, fried_egg or hamburger_steak");
}

}  // namespace turner::sil
