#pragma once
// The ground's checker averaged over one pixel's reconstruction filter, exactly (to double
// rounding), for a pixel whose whole footprint lands on the ground.
//
// The orthographic camera maps film positions to the ground affinely, so the checker's lines
// x = k·size and z = k·size are straight lines in film space too. Along each ray from the pixel
// centre, the truncated Gaussian's radial mass between two radii is closed form
// (e^(−a²/2σ²) − e^(−b²/2σ²)), and the checker's parity flips at every line the ray crosses; what is
// left is an integral over the angle that is smooth between the angles where a line enters the
// filter's disc or two lines cross, which Gauss–Legendre quadrature on each such piece takes to
// double precision. A footprint no line crosses (most pixels) is one parity, exactly.

#include <glm/vec2.hpp>

namespace hashire::render {

// Ground (x, z) as an affine function of the film position relative to the pixel centre, in pixels.
struct FilmToGround {
  glm::dvec2 centre;    // (x, z) where the pixel centre's ray meets the ground
  glm::dvec2 perFilmX;  // d(x, z) / d(film x)
  glm::dvec2 perFilmY;  // d(x, z) / d(film y)
  glm::dvec2 at(glm::dvec2 offset) const { return centre + perFilmX * offset.x + perFilmY * offset.y; }
};

// The mean over the filter (sampleFilterOffset's distribution: a Gaussian of σ = kFilterSigma cut at
// kFilterRadius) of the checker's parity sign, +1 where floor(x/size) + floor(z/size) is even and −1
// where it is odd. SurfaceAlbedo gives the even cells the ground albedo g and the odd ones the
// checker albedo c, so the filtered albedo is (g + c)/2 + (g − c)/2 · this.
double filteredCheckerParity(const FilmToGround& map, double checkerSize);

// The parity sign at one ground point, as SurfaceAlbedo decides it.
double checkerParity(glm::dvec2 xz, double checkerSize);

}  // namespace hashire::render
