#include "coif/styling/perturb.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "coif/head/head_model.h"
#include "coif/styling/random.h"
#include "fast_math.h"
#include "coif/styling/head_occupancy.h"

namespace coif::styling {

Status check(const PerturbParams& p) {
  const bool wind_ok = std::isfinite(p.wind.x) && std::isfinite(p.wind.y) && std::isfinite(p.wind.z);
  if (p.kind == ForceKind::Wind && !wind_ok) return bad_input("perturb: wind must be 3 finite numbers");
  if (!(p.amplitude >= 0.0) || !std::isfinite(p.amplitude))
    return bad_input(fmt::format("perturb: amplitude must be a finite number >= 0, found {}", p.amplitude));
  if (!(p.noise_scale > 0.0) || !std::isfinite(p.noise_scale))
    return bad_input(fmt::format("perturb: noise_scale must be a finite number > 0 cm, found {}", p.noise_scale));
  if (p.noise_terms < 1 || p.noise_terms > 256)
    return bad_input(fmt::format("perturb: noise_terms must be an integer in [1, 256], found {}", p.noise_terms));
  if (!(p.stiffness > 0.0) || !std::isfinite(p.stiffness))
    return bad_input(fmt::format("perturb: stiffness must be a finite number > 0, found {}", p.stiffness));
  if (!(p.max_angle > 0.0 && p.max_angle <= 180.0))
    return bad_input(fmt::format("perturb: max_angle must be in (0, 180] degrees, found {}", p.max_angle));
  return {};
}

namespace {

glm::dvec3 unit_vector(std::uint64_t seed, std::uint64_t a) {
  const double z = 2.0 * uniform01(seed, a, 0) - 1.0;
  const double phi = 2.0 * std::numbers::pi * uniform01(seed, a, 1);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

class ForceField {
 public:
  explicit ForceField(const PerturbParams& p) : p_(p) {
    if (p.kind != ForceKind::Noise) return;
    const double k0 = 2.0 * std::numbers::pi / p.noise_scale;
    for (int i = 0; i < p.noise_terms; ++i) {
      const glm::dvec3 dir = unit_vector(p.seed, 4 * std::uint64_t(i));
      const glm::dvec3 k = unit_vector(p.seed, 4 * std::uint64_t(i) + 1) * k0 * (0.5 + uniform01(p.seed, 4 * std::uint64_t(i) + 2));
      const double phase = 2.0 * std::numbers::pi * uniform01(p.seed, 4 * std::uint64_t(i) + 3);
      for (int c = 0; c < 3; ++c) {
        dir_[c].push_back(float(dir[c]));
        k_[c].push_back(float(k[c]));
      }
      phase_.push_back(float(phase));
    }
    scale_ = p.amplitude * std::sqrt(2.0 / double(p.noise_terms));
  }
  // The noise in float, structure of arrays: the loop over waves vectorises.
  glm::dvec3 operator()(const glm::dvec3& x) const {
    if (p_.kind == ForceKind::Wind) return p_.wind;
    const float px = float(x.x), py = float(x.y), pz = float(x.z);
    float fx = 0.0f, fy = 0.0f, fz = 0.0f;
    const std::size_t n = phase_.size();
    for (std::size_t w = 0; w < n; ++w) {
      const float s = detail::fast_sin(k_[0][w] * px + k_[1][w] * py + k_[2][w] * pz + phase_[w]);
      fx += dir_[0][w] * s;
      fy += dir_[1][w] * s;
      fz += dir_[2][w] * s;
    }
    return glm::dvec3(fx, fy, fz) * scale_;
  }
  bool zero() const {
    return p_.kind == ForceKind::Wind ? (p_.wind == glm::dvec3(0.0)) : p_.amplitude == 0.0;
  }

 private:
  PerturbParams p_;
  std::vector<float> dir_[3], k_[3], phase_;
  double scale_ = 0.0;
};

// Row-major 3x3: m[r][c].
struct M3 {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
};
M3 mul(const M3& a, const M3& b) {
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
  return r;
}
glm::dvec3 mul(const M3& a, const glm::dvec3& v) {
  return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z, a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
          a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}
glm::dvec3 mul_t(const M3& a, const glm::dvec3& v) {  // a^T v
  return {a.m[0][0] * v.x + a.m[1][0] * v.y + a.m[2][0] * v.z, a.m[0][1] * v.x + a.m[1][1] * v.y + a.m[2][1] * v.z,
          a.m[0][2] * v.x + a.m[1][2] * v.y + a.m[2][2] * v.z};
}
// Rodrigues: rotation by angle about unit axis a.
M3 rotation(const glm::dvec3& a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), C = 1.0 - c;
  M3 r;
  r.m[0][0] = c + a.x * a.x * C;       r.m[0][1] = a.x * a.y * C - a.z * s; r.m[0][2] = a.x * a.z * C + a.y * s;
  r.m[1][0] = a.y * a.x * C + a.z * s; r.m[1][1] = c + a.y * a.y * C;       r.m[1][2] = a.y * a.z * C - a.x * s;
  r.m[2][0] = a.z * a.x * C - a.y * s; r.m[2][1] = a.z * a.y * C + a.x * s; r.m[2][2] = c + a.z * a.z * C;
  return r;
}

struct Counts {
  std::size_t left_inside = 0, reduced = 0;
};

// Bends one strand (header comment). pts: positions, modified in place only where they move.
Counts bend(std::span<glm::vec3> pts, const ForceField& force, const PerturbParams& params,
            const head::HeadModel* head, const HeadOccupancy* occupancy) {
  Counts counts;
  const std::size_t n = pts.size();
  const glm::dvec3 origin(pts[0]);
  // Rest positions relative to the root (better conditioned sums), segment lengths, loads.
  std::vector<glm::dvec3> q(n), F(n), SF(n + 1, glm::dvec3(0.0));
  std::vector<double> seg(n - 1);
  for (std::size_t j = 0; j < n; ++j) q[j] = glm::dvec3(pts[j]) - origin;
  for (std::size_t j = 0; j + 1 < n; ++j) seg[j] = glm::length(q[j + 1] - q[j]);
  for (std::size_t j = 0; j < n; ++j) {
    const double w = 0.5 * ((j > 0 ? seg[j - 1] : 0.0) + (j + 1 < n ? seg[j] : 0.0));
    F[j] = force(glm::dvec3(pts[j])) * w;
  }
  // Suffix sums over j >= i stored at i: SF (sum of F) and S (sum of q F^T).
  std::vector<M3> S(n + 1);
  for (auto& s : S) s.m[0][0] = s.m[1][1] = s.m[2][2] = 0.0;
  for (std::size_t j = n; j-- > 0;) {
    SF[j] = SF[j + 1] + F[j];
    S[j] = S[j + 1];
    const double qa[3] = {q[j].x, q[j].y, q[j].z}, fc[3] = {F[j].x, F[j].y, F[j].z};
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) S[j].m[a][c] += qa[a] * fc[c];
  }
  const double max_angle = params.max_angle * std::numbers::pi / 180.0;
  auto in_head = [&](const glm::dvec3& p) { return occupancy && occupancy->inside(p); };
  M3 R;                  // rigid motion of everything beyond the current hinge: p = R q + t
  glm::dvec3 t(0.0);
  bool moved = false;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    // m = sum_{j>i} q_j x (R^T F_j) - q_i x (R^T SF): with T = S R, sum q x (R^T F) = eps : T.
    const M3& Si = S[i + 1];
    M3 T;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) T.m[a][b] = Si.m[a][0] * R.m[0][b] + Si.m[a][1] * R.m[1][b] + Si.m[a][2] * R.m[2][b];
    glm::dvec3 m(T.m[1][2] - T.m[2][1], T.m[2][0] - T.m[0][2], T.m[0][1] - T.m[1][0]);
    m -= glm::cross(q[i], mul_t(R, SF[i + 1]));
    const glm::dvec3 M = mul(R, m);
    const double mag = glm::length(M);
    const double h = 0.5 * ((i > 0 ? seg[i - 1] : 0.0) + seg[i]);
    double theta = std::min(mag * h / params.stiffness, max_angle);
    if (!(mag > 0.0) || !(theta > 0.0)) theta = 0.0;
    const glm::dvec3 hinge = mul(R, q[i]) + t;
    M3 Rn = R;
    glm::dvec3 tn = t;
    glm::dvec3 next;
    auto propose = [&](const M3& Q) {
      Rn = mul(Q, R);
      tn = mul(Q, t - hinge) + hinge;
      next = mul(Rn, q[i + 1]) + tn;
    };
    const glm::dvec3 axis = theta > 0.0 ? M / mag : glm::dvec3(0.0);
    bool turned = false;  // this hinge changes the motion
    auto apply = [&](double th) {
      turned = th > 0.0;
      if (turned) {
        propose(rotation(axis, th));
      } else {
        Rn = R;
        tn = t;
        next = mul(R, q[i + 1]) + t;
      }
    };
    apply(theta);
    if ((moved || turned) && in_head(next + origin) && !in_head(q[i + 1] + origin)) {
      ++counts.reduced;
      bool ok = false;
      for (int halving = 0; halving < 6 && turned && !ok; ++halving) {
        theta *= 0.5;
        apply(theta);
        ok = !in_head(next + origin);
      }
      if (!ok) {
        apply(0.0);
        if (in_head(next + origin)) {
          // The segment already points into the skin: tilt it about the hinge toward the
          // outward normal of the skin nearest the hinge, 15 degrees at a time.
          const glm::dvec3 u = mul(R, q[i + 1] - q[i]);
          const double len = glm::length(u);
          if (len > 0.0) {
            const glm::dvec3 nrm = head->closest(hinge + origin).normal;
            glm::dvec3 ax = glm::cross(u / len, nrm);
            if (glm::length(ax) < 1e-9) ax = glm::cross(u / len, std::abs(nrm.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0));
            ax = glm::normalize(ax);
            for (int step = 1; step <= 12 && in_head(next + origin); ++step) {
              propose(rotation(ax, step * std::numbers::pi / 12.0));
              turned = true;
            }
          }
          if (in_head(next + origin)) {
            apply(0.0);
            ++counts.left_inside;
          }
        }
      }
    }
    R = Rn;
    t = tn;
    moved = moved || turned;
    if (moved) pts[i + 1] = glm::vec3(next + origin);
  }
  return counts;
}

}  // namespace

glm::dvec3 force_at(const PerturbParams& params, const glm::dvec3& x) { return ForceField(params)(x); }

Result<PerturbResult> perturb(Strands& strands, const Mask& mask, const PerturbParams& params,
                              const ToolContext& ctx) {
  COIF_TRY(check(params));
  COIF_TRY(check_mask(strands, mask, "perturb"));
  PerturbResult res;
  const ForceField force(params);
  if (force.zero()) return res;  // nothing acts: bit for bit unchanged
  std::optional<HeadOccupancy> occupancy;
  if (ctx.head) occupancy.emplace(*ctx.head);
  std::atomic<std::size_t> inside{0}, reduced{0};
  parallel_for_dynamic(0, std::int64_t(strands.strand_count()), [&](std::int64_t i) {
    if (!mask[std::size_t(i)]) return;
    const Counts c = bend(strands.strand_positions(std::size_t(i)), force, params, ctx.head,
                           occupancy ? &*occupancy : nullptr);
    if (c.left_inside) inside += c.left_inside;
    if (c.reduced) reduced += c.reduced;
  });
  res.points_left_inside = inside;
  res.hinges_reduced = reduced;
  return res;
}

}  // namespace coif::styling
