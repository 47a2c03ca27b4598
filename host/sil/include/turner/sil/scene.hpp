// The layout of the SIL workspace (robot frame: x forward, y left, z up, origin at the base of
// the follower on the table) and the objects of the paper: pancakes of 30 g and 90 g of one
// size, and the two untrained objects of Sec. V-F. Every number the MJCF, the operator and
// the vision calibration share lives here.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace turner::sil {

// The hot plate: a rectangular griddle with a rim, long enough toward the robot for the
// turner to start behind an object in the nearest row.
struct HotPlate {
  static constexpr double kCenterX_m = 0.45;
  static constexpr double kCenterY_m = 0.0;
  static constexpr double kHalfX_m = 0.19;
  static constexpr double kHalfY_m = 0.15;
  static constexpr double kSurfaceZ_m = 0.080;
  static constexpr double kRimHeight_m = 0.010;
};

// The tray the object is put on, to the follower's right.
struct Tray {
  static constexpr double kCenterX_m = 0.33;
  static constexpr double kCenterY_m = -0.27;
  static constexpr double kHalfX_m = 0.11;
  static constexpr double kHalfY_m = 0.09;
  static constexpr double kSurfaceZ_m = 0.060;
  static constexpr double kLipHeight_m = 0.012;
};

// The 3 × 3 grid of object positions of Fig. 9(b): "upper" is away from the robot (+x),
// "left" is +y as the camera above the plate sees it.
enum class GridPosition : int { lower_left, upper_left, lower_right, upper_right, center, left, lower, right, upper };
inline constexpr std::array<GridPosition, 9> kAllPositions = {
    GridPosition::lower_left,  GridPosition::upper_left, GridPosition::lower_right,
    GridPosition::upper_right, GridPosition::center,     GridPosition::left,
    GridPosition::lower,       GridPosition::right,      GridPosition::upper};
// The four positions of the human demonstrations (Sec. V-A).
inline constexpr std::array<GridPosition, 4> kDemonstratedPositions = {
    GridPosition::lower_left, GridPosition::upper_left, GridPosition::lower_right, GridPosition::upper_right};

inline constexpr double kGridSpacing_m = 0.05;
inline constexpr double kGridCenterX_m = 0.50;
inline constexpr double kGridCenterY_m = 0.0;

struct PlanarPosition {
  double x_m;
  double y_m;
};

PlanarPosition grid_position(GridPosition p);
std::string_view position_name(GridPosition p);
std::optional<GridPosition> parse_position(std::string_view name);

// Whether a disc of the given radius centred at p lies on the plate, clear of the rim by margin.
bool on_plate(PlanarPosition p, double radius_m, double margin_m = 0.005);
// Whether a point lies over the hot plate, and over the tray's floor widened by margin.
bool over_plate(double x_m, double y_m);
bool over_tray(double x_m, double y_m, double margin_m = 0.0);

enum class ObjectKind : int { pancake, fried_egg, hamburger_steak };

struct ObjectSpec {
  ObjectKind kind;
  double mass_kg;
  double radius_m;  // footprint radius (the egg's white is irregular around it)
  double thickness_m;
  double friction;  // sliding friction against the plate and the turner
};

// pancake (any mass; the paper's are 30 g and 90 g, Ø 9 cm), fried egg (42 g: flat,
// irregular, slippery), hamburger steak (89 g: smaller, thicker, higher friction).
ObjectSpec object_spec(ObjectKind kind, double mass_kg);
ObjectSpec default_object(ObjectKind kind);
std::string_view object_name(ObjectKind kind);
// Throws std::invalid_argument listing the known names.
ObjectKind parse_object(std::string_view name);

}  // namespace turner::sil
