// A shaded picture of a 3D triangle or quad mesh as a PNG drawn with cairo, no browser
// (docs/design.md §11): the thumbnails of the batch gallery.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace rq {

/// Direction from the mesh toward the viewer (not normalised): about 61° above the xy plane, so
/// a planar mesh in z = 0 is seen from above at a mild tilt and a cube shows three faces.
inline constexpr double kSketchView[3] = {1, -2, 4};
/// Direction of the light (not normalised); faces are shaded by |n·light|.
inline constexpr double kSketchLight[3] = {1, -3, 5};

/// Writes a PNG `width_px` pixels wide showing the mesh V (#V×3) with faces (#F×3 triangles or
/// #F×4 quads) in a fixed orthographic view along kSketchView, world +z pointing up on the
/// picture (never parallel to the view). The projected bounding box fills the width less a
/// kMargin border; the height follows its aspect ratio, clamped to [kMinPngWidth, kMaxPngSide]
/// (the drawing shrinks to fit a clamped height). On a white background the faces are painted
/// back to front by mean depth (painter's algorithm), filled grey-blue shaded by two-sided
/// Lambert |n·light| so orientation does not matter, with thin dark grey edges; the
/// `marked_vertices` (the singular vertices) are red dots on top. Written atomically.
/// Throws InputError for a width outside [kMinPngWidth, kMaxPngSide], an empty mesh, V not 3
/// columns or with non-finite entries, faces not 3 or 4 columns, a face or marked index out of
/// range, all vertices projecting to one point, or a file that cannot be written (no file is
/// left); rq::Error when cairo fails.
void write_surface_sketch_png(const Eigen::MatrixXd& V, const Eigen::MatrixXi& faces,
                              const std::vector<int>& marked_vertices, const std::string& path, int width_px);

}  // namespace rq
