// Colours and line widths of the planar pictures (docs/design.md §11): one palette for SVG and PNG.
#pragma once

namespace rq {

/// An opaque colour given by 8-bit channels, so a decoded PNG pixel matches it exactly.
struct Rgb {
  int r = 0, g = 0, b = 0;
};

inline constexpr Rgb kBackgroundColour{255, 255, 255};
inline constexpr Rgb kCheckerLightColour{236, 238, 246};   // the paper's checkerboard, two soft colours
inline constexpr Rgb kCheckerDarkColour{170, 190, 226};
inline constexpr Rgb kQuadEdgeColour{51, 51, 64};
inline constexpr Rgb kSkeletonColour{217, 26, 26};         // separatrices in red, as in the paper's figures
inline constexpr Rgb kBoundaryColour{20, 20, 20};
inline constexpr Rgb kCrossFieldColour{40, 90, 60};
inline constexpr Rgb kConeOutlineColour{255, 255, 255};

/// The legend colour of a cone or corner of valence k: 1 to 8 each its own, any other black.
Rgb valence_colour(int valence);

/// Line widths and sizes as fractions of the picture's larger side, so every size looks alike.
inline constexpr double kQuadEdgeWidth = 0.0007;
inline constexpr double kSkeletonWidth = 0.0020;
inline constexpr double kBoundaryWidth = 0.0020;
inline constexpr double kCrossFieldWidth = 0.0008;
inline constexpr double kConeRadius = 0.0050;
inline constexpr double kConeOutlineWidth = 0.0012;
inline constexpr double kMargin = 0.04;                    // blank border on each side
inline constexpr double kCrossSpacing = 1.0 / 32;          // one cross per cell of this size

}  // namespace rq
