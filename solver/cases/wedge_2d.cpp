//! \file wedge_2d.cpp
//! \brief wedge_2d (verification/wedge_entry): a symmetric wedge of deadrise beta, apex down, `gap` above the still water
//! on x = wedge_x, in a tank (Adami walls; air to air_height under a lid). Faces from the apex to the knuckles at
//! +-half_breadth, vertical sides, a flat top; each face's dummies on a lattice aligned with it (a straight face, not a
//! staircase). Named points: apex, knuckle_right/left, lowest, water_level; R<k>/L<k> at point_distance[k] along a face,
//! RF<k>/LF<k> at x = point_fraction[k] of Wagner's c(fraction_time) = pi V t / (2 tan beta) (V: the initial speed).
#include <cmath>

#include "cases/builders.hpp"
#include "cases/polygon_2d.hpp"
#include "cases/tank_fill.hpp"
#include "core/error.hpp"
#include "io/table_reader.hpp"

namespace sph::cases {

namespace {

//! The wedge's shape: apex, deadrise, half-breadth, height (apex to top) [m, rad].
struct WedgeShape {
  Vec<2> apex;
  Real beta, B, Hb;
  Real y_knuckle() const { return apex[1] + B * std::tan(beta); }
  Polygon2 outline() const {
    Polygon2 p;
    p.v = {apex, apex + Vec<2>(B, B * std::tan(beta)), apex + Vec<2>(B, Hb), apex + Vec<2>(-B, Hb), apex + Vec<2>(-B, B * std::tan(beta))};
    return p;
  }
  //! The point at distance s along the right (side = +1) or left (-1) face, n into the body [m].
  Vec<2> on_face(int side, Real s, Real n) const {
    const Real cb = std::cos(beta), sb = std::sin(beta);
    return apex + Vec<2>(side * (s * cb - n * sb), s * sb + n * cb);
  }
};

//! The shell of dummies: `layers` rows on each face's own lattice below the knuckles, the axis-aligned rows of
//! the sides and the top above them.
std::vector<Vec<2>> wedge_shell(const WedgeShape& w, Real dx, int layers) {
  std::vector<Vec<2>> out;
  const Real L = w.B / std::cos(w.beta);
  for (int side : {1, -1})
    for (int j = 0; j < layers; ++j)
      for (long i = 0; (i + 0.5) * dx <= L; ++i) {
        const Vec<2> x = w.on_face(side, (i + 0.5) * dx, (j + 0.5) * dx);
        if (side * (x[0] - w.apex[0]) > 0.0 && x[1] < w.y_knuckle()) out.push_back(x);
      }
  const long ni = std::lround(w.B / dx), nj = std::lround((w.Hb - (w.y_knuckle() - w.apex[1])) / dx);
  for (long j = 0; j < nj; ++j)
    for (long i = -ni; i < ni; ++i) {
      const bool near_side = i < -ni + layers || i >= ni - layers, near_top = j >= nj - layers;
      if (near_side || near_top) out.push_back(Vec<2>(w.apex[0] + (i + 0.5) * dx, w.y_knuckle() + (j + 0.5) * dx));
    }
  return out;
}

}  // namespace

Scene<2> build_wedge_2d(const run::CaseSpec& spec) {
  io::TableReader r(spec.geometry, "geometry", spec.key_log);
  const Real dx = spec.run.dx;
  const int layers_default = default_wall_layers(spec);
  const Real W = r.real("tank_width", std::nullopt, 0.0, 1e3, true);
  const Real H = r.real("water_depth", std::nullopt, 0.0, 1e3, true);
  const Real Ha = r.real("air_height", 0.0, 0.0, 1e3);
  const int layers = static_cast<int>(r.integer("wall_layers", layers_default, 1, 100));
  const Real beta_deg = r.real("deadrise_deg", std::nullopt, 0.0, 60.0, true);
  const Real B = r.real("half_breadth", std::nullopt, 0.0, 1e3, true);
  const Real Hb = r.real("height", std::nullopt, 0.0, 1e3, true);
  const Real gap = r.real("gap", 0.0, 0.0, 1e3);
  const Real x_apex = r.real("wedge_x", 0.5 * W, 0.0, 1e3);
  const int shell = static_cast<int>(r.integer("wedge_layers", layers_default, 1, 1000));
  const std::vector<Real> distances = r.real_list("point_distance", std::vector<Real>{}, 0.0, 1e3);
  const std::vector<Real> fractions = r.real_list("point_fraction", std::vector<Real>{}, 0.0, 1.0);
  const Real t_frac = r.real("fraction_time", 0.0, 0.0, 1e3);
  const std::string body_name = r.string("wedge_body", spec.bodies.empty() ? std::string("wedge") : spec.bodies[0].name);
  const std::string water = r.string("water_phase", spec.phases[0].name);
  const std::string air = r.string("air_phase", spec.phases.size() > 1 ? spec.phases[1].name : std::string());
  r.finish();

  if (spec.bodies.size() != 1)
    throw InputError("wedge_2d needs exactly one [[body]] (the wedge); the case declares " + std::to_string(spec.bodies.size()));
  const int k_body = spec.body_index(body_name, "geometry.wedge_body");
  const int k_w = spec.phase_index(water, "geometry.water_phase");
  const int k_a = Ha > 0.0 ? spec.phase_index(air, "geometry.air_phase") : -1;
  if (k_a == k_w) throw InputError("geometry.air_phase must differ from geometry.water_phase (air_height > 0 needs an air phase)");
  const Real beta = beta_deg * M_PI / 180.0;
  const Real y_surface = std::floor(H / dx + 1e-9) * dx;
  const WedgeShape w{Vec<2>(x_apex, y_surface + gap), beta, B, Hb};
  const Real face_height = B * std::tan(beta);
  if (Hb < face_height + (shell + 1) * dx)
    throw InputError("geometry.height = " + std::to_string(Hb) + " m: the wedge needs at least half_breadth tan(deadrise) + (wedge_layers + 1) dx = " +
                     std::to_string(face_height + (shell + 1) * dx) + " m above its apex");
  if (B < 4.0 * shell * dx)
    throw InputError("geometry.half_breadth = " + std::to_string(B) + " m is below 4 wedge_layers dx = " + std::to_string(4.0 * shell * dx) +
                     " m (refine run.dx)");
  if (x_apex - B < 2.0 * dx || x_apex + B > W - 2.0 * dx)
    throw InputError("geometry.wedge_x = " + std::to_string(x_apex) + " m: the wedge (half_breadth " + std::to_string(B) +
                     " m) does not fit between the tank walls at 0 and " + std::to_string(W) + " m");
  if (Ha > 0.0 && w.apex[1] + Hb > H + Ha - 4.0 * dx)
    throw InputError("geometry.air_height = " + std::to_string(Ha) + " m: the wedge top (" + std::to_string(w.apex[1] + Hb) +
                     " m) does not fit under the lid at " + std::to_string(H + Ha) + " m");
  if (!fractions.empty() && !(t_frac > 0.0))
    throw InputError("geometry.point_fraction needs geometry.fraction_time > 0 (the instant of Wagner's c(t) the fractions refer to)");
  const Real L = B / std::cos(beta);
  for (std::size_t k = 0; k < distances.size(); ++k)
    if (distances[k] > L)
      throw InputError("geometry.point_distance[" + std::to_string(k) + "] = " + std::to_string(distances[k]) +
                       " m lies beyond the knuckle (the face is " + std::to_string(L) + " m long)");

  const Polygon2 outline = w.outline();
  Scene<2> s;
  fill_tank_2d(s, spec, Tank2D{W, H, Ha, H + Ha > 0 ? std::max(H + Ha, w.apex[1] + Hb) : H, layers, k_w, k_a},
               [&](const Vec<2>& x) { return outline.inside(x) || outline.distance(x) < 0.5 * dx; });
  const Vec<2> centre = outline.centroid();
  RigidBody<2> body = make_body<2>(spec, k_body, centre);
  if (body.inertia <= 0.0) body.inertia = body.mass * (4.0 * B * B + Hb * Hb) / 12.0;  // of the bounding block
  for (const Vec<2>& x : wedge_shell(w, dx, shell)) s.walls.add(x, 0, k_body, x - centre);
  s.bodies.resize(1);
  s.bodies[static_cast<std::size_t>(k_body)] = body;
  s.walls.volume = dx * dx;

  // named points
  const Real V = spec.bodies[0].velocity.size() > 1 ? -spec.bodies[0].velocity[1] : 0.0;
  const Real c_frac = M_PI * V * t_frac / (2.0 * std::tan(beta));
  for (int side : {1, -1}) {
    const std::string tag = side > 0 ? "R" : "L";
    for (std::size_t k = 0; k < distances.size(); ++k) s.points.emplace_back(tag + std::to_string(k + 1), w.on_face(side, distances[k], 0.0));
    for (std::size_t k = 0; k < fractions.size(); ++k) {
      const Real sk = fractions[k] * c_frac / std::cos(beta);
      if (sk > L)
        throw InputError("geometry.point_fraction[" + std::to_string(k) + "] = " + std::to_string(fractions[k]) + " of c(" +
                         std::to_string(t_frac) + " s) = " + std::to_string(c_frac) + " m lies beyond the knuckle");
      s.points.emplace_back(tag + "F" + std::to_string(k + 1), w.on_face(side, sk, 0.0));
    }
  }
  s.points.emplace_back("apex", w.apex);
  s.points.emplace_back("knuckle_right", w.on_face(1, L, 0.0));
  s.points.emplace_back("knuckle_left", w.on_face(-1, L, 0.0));
  s.points.emplace_back("lowest", w.apex);
  s.points.emplace_back("water_level", Vec<2>(w.apex[0], y_surface));
  return s;
}

}  // namespace sph::cases
