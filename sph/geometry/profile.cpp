#include "sph/geometry/profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace tsesim::geometry {

namespace {

constexpr double pi = std::numbers::pi;

double mm(double metres) { return metres * 1e3; }

// ∮ ½(x dy − y dx) along an arc from angle u0 to u1 about its centre (u1 < u0 runs clockwise).
double green_area(const Vec2& c, double R, double u0, double u1) {
  return 0.5 * (R * R * (u1 - u0) + R * (c.x() * (std::sin(u1) - std::sin(u0)) - c.y() * (std::cos(u1) - std::cos(u0))));
}

}  // namespace

ScrewProfile::ScrewProfile(const ProfileParams& p) : p_(p) {
  const int z = p.flights;
  const double a = p.centerline_distance, Ra = p.ideal_tip_radius, e = p.erosion;
  if (z < 1 || z > 3) throw GeometryError("flights", fmt::format("flights = {}: expected 1, 2 or 3", z));
  if (!(a > 0.0) || !(Ra > 0.0) || !(e >= 0.0))
    throw GeometryError("centerline_distance", "centerline distance and screw radius must be positive");
  if (a >= 2.0 * Ra)
    throw GeometryError("centerline_distance",
                        fmt::format("centerline distance {:.4g} mm ≥ ideal screw diameter {:.4g} mm: the screws do "
                                    "not intermesh, so no self-wiping profile exists",
                                    mm(a), mm(2.0 * Ra)));
  if (a <= Ra)
    throw GeometryError("centerline_distance",
                        fmt::format("centerline distance {:.4g} mm ≤ ideal tip radius {:.4g} mm: the root radius "
                                    "a − Ra would not be positive",
                                    mm(a), mm(Ra)));
  const double psi = std::acos(a / (2.0 * Ra));
  alpha_ = pi / z - 2.0 * psi;
  if (!(alpha_ > 0.0))
    throw GeometryError("centerline_distance",
                        fmt::format("tip angle π/z − 2 arccos(a/(2Ra)) = {:.4g}° ≤ 0 for z = {}, a = {:.4g} mm, "
                                    "Ra = {:.4g} mm: increase the centerline distance or reduce the screw diameter",
                                    alpha_ * 180.0 / pi, z, mm(a), mm(Ra)));
  wedge_ = pi / z;
  for (int m = -2; m <= 2; ++m) {
    sector_cos_[m + 2] = std::cos(2.0 * wedge_ * m);
    sector_sin_[m + 2] = std::sin(2.0 * wedge_ * m);
  }
  beta_ = alpha_ / 2.0 + 2.0 * psi;  // where the flank meets the root (C¹ there)
  const double Ri = a - Ra;
  if (!(Ri - e > 0.0))
    throw GeometryError("clearance", fmt::format("the clearance offset {:.4g} mm eats the whole root (root radius "
                                                 "{:.4g} mm)",
                                                 mm(e), mm(Ri)));
  // Corner of the eroded profile: the tip circle (Ra − e about O) meets the flank circle (a − e about C).
  const Vec2 C = -Ra * unit_at(beta_);
  const double Rt = Ra - e, Rf = a - e;
  const double cos_arg = (Rf * Rf - Rt * Rt - Ra * Ra) / (2.0 * Ra * Rt);
  const double gamma = std::abs(cos_arg) <= 1.0 ? beta_ - std::acos(cos_arg) : -1.0;
  if (!(gamma > 0.0))
    throw GeometryError("clearance", fmt::format("the clearance offset {:.4g} mm eats the tip (tip angle {:.4g}°)",
                                                 mm(e), alpha_ * 180.0 / pi));
  const Vec2 corner = Rt * unit_at(gamma) - C;
  const double flank_start = std::atan2(corner.y(), corner.x());
  tip_ = Arc{Vec2::Zero(), Rt, 0.0, gamma};
  flank_ = Arc{C, Rf, flank_start, beta_ - flank_start};
  root_ = Arc{Vec2::Zero(), Ri - e, beta_, wedge_ - beta_};
}

ScrewProfile::Fold ScrewProfile::fold(const Vec2& q) const {
  const double theta = std::atan2(q.y(), q.x());
  const double sector = 2.0 * wedge_;
  const int m = static_cast<int>(std::lround(theta / sector));
  const double c = sector_cos_[m + 2], s = sector_sin_[m + 2];
  const Vec2 back(c * q.x() + s * q.y(), c * q.y() - s * q.x());  // q turned by −m·sector
  const double mirror = back.y() < 0.0 ? -1.0 : 1.0;
  return {Vec2(back.x(), mirror * back.y()), std::abs(theta - m * sector), c, s, mirror};
}

double ScrewProfile::radius_at(double theta) const {
  const double sector = 2.0 * wedge_;
  return radius_in_wedge(std::abs(theta - sector * std::round(theta / sector)));
}

double ScrewProfile::radius_in_wedge(double t) const {
  if (t <= tip_.span) return tip_.radius;
  if (t >= beta_) return root_.radius;
  const double Ra = p_.ideal_tip_radius, Rf = flank_.radius, s = std::sin(t - beta_);
  return -Ra * std::cos(t - beta_) + std::sqrt(Rf * Rf - Ra * Ra * s * s);
}

ScrewProfile::Hit ScrewProfile::nearest(const Vec2& q) const {
  const Fold f = fold(q);
  const double sign = q.norm() < radius_in_wedge(f.t) ? -1.0 : 1.0;
  ArcHit best = nearest_on_arc(tip_, f.q);
  for (const Arc* arc : {&flank_, &root_}) {
    const ArcHit h = nearest_on_arc(*arc, f.q);
    if (h.distance < best.distance) best = h;
  }
  // The solid lies inside every arc's circle, so on the surface the outward normal is the radial direction.
  const Vec2 normal = best.distance > 1e-12 * tip_.radius ? Vec2(sign * (f.q - best.point).normalized()) : best.radial;
  return {sign * best.distance, f.unfold(best.point), f.unfold(normal)};
}

double ScrewProfile::area() const {
  const double wedge = green_area(tip_.centre, tip_.radius, 0.0, tip_.span) +
                       green_area(flank_.centre, flank_.radius, flank_.start, flank_.start + flank_.span) +
                       green_area(root_.centre, root_.radius, root_.start, root_.start + root_.span);
  return 2.0 * p_.flights * wedge;
}

double ScrewProfile::ideal_area() const {
  const double a = p_.centerline_distance, Ra = p_.ideal_tip_radius, Ri = a - Ra;
  const double psi = std::acos(a / (2.0 * Ra));
  return p_.flights * (psi * a * a - a * Ra * std::sin(psi) + 0.5 * alpha_ * (Ra * Ra + Ri * Ri));
}

std::vector<Vec2> ScrewProfile::outline(int per_wedge) const {
  // One wedge, points spread over the three arcs by arc length.
  const double lengths[3] = {tip_.radius * tip_.span, flank_.radius * flank_.span, root_.radius * root_.span};
  const double total = lengths[0] + lengths[1] + lengths[2];
  std::vector<Vec2> wedge;
  const Arc* arcs[3] = {&tip_, &flank_, &root_};
  for (int i = 0; i < 3; ++i) {
    const int n = std::max(1, static_cast<int>(std::lround(per_wedge * lengths[i] / total)));
    for (int j = 0; j < n; ++j) wedge.push_back(arcs[i]->point_at(arcs[i]->span * j / n));
  }
  wedge.push_back(root_.point_at(root_.span));
  // Mirror the wedge to get a half flight, then repeat it z times.
  std::vector<Vec2> out;
  for (int k = 0; k < p_.flights; ++k) {
    const double rot = 2.0 * wedge_ * k;
    for (auto it = wedge.rbegin(); it != wedge.rend(); ++it)
      if (it != wedge.rend() - 1) out.push_back(rotated(Vec2(it->x(), -it->y()), rot));
    for (std::size_t j = 0; j + 1 < wedge.size(); ++j) out.push_back(rotated(wedge[j], rot));
  }
  return out;
}

}  // namespace tsesim::geometry
