// Exact images for scenes simple enough for closed forms, as references free of sampling noise.
#pragma once

#include "lancer/core/image.h"
#include "lancer/scene/scene.h"

#include <optional>
#include <string>

namespace lancer {

/// The exact image of a committed scene whose only non-emitting surface is one diffuse quad
/// (untextured, no highlight) lit by point lights and one-sided convex quad lights it sees whole,
/// taken from the scene description: Lambert's contour formula for each quad's irradiance, I cos / d^2 for points, averaged
/// over `subsamples`^2 points per pixel (box filter, pinhole camera). Anything else: nullopt,
/// with the reason in why_not.
std::optional<Image> analytic_reference(const Scene& scene, std::string& why_not, int subsamples = 8);

/// Irradiance at x (normal n) from a convex polygon of radiance L entirely above x's horizon.
double polygon_irradiance(const DVec3* vertices, int count, const DVec3& x, const DVec3& n, double radiance);

}  // namespace lancer
