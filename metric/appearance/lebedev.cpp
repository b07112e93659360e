#include "metric/appearance/lebedev.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace jt::metric {

namespace {

// Lebedev rules are unions of orbits of the octahedral group with inversion (48 signed
// permutations of the axes). Each orbit is fixed by one generator point and carries one weight.
enum class Orbit {
  A1,  // (1, 0, 0): 6 points
  A2,  // (0, 1, 1)/√2: 12 points
  A3,  // (1, 1, 1)/√3: 8 points
  B,   // (a, a, b), b = √(1 − 2a²): 24 points
  C,   // (a, b, 0), b = √(1 − a²): 24 points
  D,   // (a, b, c), c = √(1 − a² − b²): 48 points
};

struct OrbitEntry {
  Orbit orbit;
  double weight;
  double a = 0.0;
  double b = 0.0;
};

struct RuleTable {
  int points;
  int degree;
  std::vector<OrbitEntry> orbits;
};

// The published generators and weights (V. I. Lebedev and D. N. Laikov, "A quadrature formula for
// the sphere of the 131st algebraic order of accuracy", Doklady Mathematics 59(3), 1999, and the
// earlier Lebedev tables it collects). The points are generated, not listed.
const std::vector<RuleTable>& tables() {
  static const std::vector<RuleTable> t = {
      {6, 3, {{Orbit::A1, 0.1666666666666667}}},
      {14, 5, {{Orbit::A1, 0.6666666666666667e-1}, {Orbit::A3, 0.7500000000000000e-1}}},
      {26,
       7,
       {{Orbit::A1, 0.4761904761904762e-1},
        {Orbit::A2, 0.3809523809523810e-1},
        {Orbit::A3, 0.3214285714285714e-1}}},
      {38,
       9,
       {{Orbit::A1, 0.9523809523809524e-2},
        {Orbit::A3, 0.3214285714285714e-1},
        {Orbit::C, 0.2857142857142857e-1, 0.4597008433809831}}},
      {50,
       11,
       {{Orbit::A1, 0.1269841269841270e-1},
        {Orbit::A2, 0.2257495590828924e-1},
        {Orbit::A3, 0.2109375000000000e-1},
        {Orbit::B, 0.2017333553791887e-1, 0.3015113445777636}}},
      {74,
       13,
       {{Orbit::A1, 0.5130671797338464e-3},
        {Orbit::A2, 0.1660406956574204e-1},
        {Orbit::A3, -0.2958603896103896e-1},
        {Orbit::B, 0.2657620708215946e-1, 0.4803844614152614},
        {Orbit::C, 0.1652217099371571e-1, 0.3207726489807764}}},
      {86,
       15,
       {{Orbit::A1, 0.1154401154401154e-1},
        {Orbit::A3, 0.1194390908585628e-1},
        {Orbit::B, 0.1111055571060340e-1, 0.3696028464541502},
        {Orbit::B, 0.1187650129453714e-1, 0.6943540066026664},
        {Orbit::C, 0.1181230374690448e-1, 0.3742430390903412}}},
      {110,
       17,
       {{Orbit::A1, 0.3828270494937162e-2},
        {Orbit::A3, 0.9793737512487512e-2},
        {Orbit::B, 0.8211737283191111e-2, 0.1851156353447362},
        {Orbit::B, 0.9942814891178103e-2, 0.6904210483822922},
        {Orbit::B, 0.9595471336070963e-2, 0.3956894730559419},
        {Orbit::C, 0.9694996361663028e-2, 0.4783690288121502}}},
      {146,
       19,
       {{Orbit::A1, 0.5996313688621381e-3},
        {Orbit::A2, 0.7372999718620756e-2},
        {Orbit::A3, 0.7210515360144488e-2},
        {Orbit::B, 0.7116355493117555e-2, 0.6764410400114264},
        {Orbit::B, 0.6753829486314477e-2, 0.4174961227965453},
        {Orbit::B, 0.7574394159054034e-2, 0.1574676672039082},
        {Orbit::D, 0.6991087353303262e-2, 0.1403553811713183, 0.4493328323269557}}},
      {170,
       21,
       {{Orbit::A1, 0.5544842902037365e-2},
        {Orbit::A2, 0.6071332770670752e-2},
        {Orbit::A3, 0.6383674773515093e-2},
        {Orbit::B, 0.5183387587747790e-2, 0.2551252621114134},
        {Orbit::B, 0.6317929009813725e-2, 0.6743601460362766},
        {Orbit::B, 0.6201670006589077e-2, 0.4318910696719410},
        {Orbit::C, 0.5477143385137348e-2, 0.2613931360335988},
        {Orbit::D, 0.5968383987681156e-2, 0.4990453161796037, 0.1446630744325115}}},
      {194,
       23,
       {{Orbit::A1, 0.1782340447244611e-2},
        {Orbit::A2, 0.5716905949977102e-2},
        {Orbit::A3, 0.5573383178848738e-2},
        {Orbit::B, 0.5608704082587997e-2, 0.6712973442695226},
        {Orbit::B, 0.5158237711805383e-2, 0.2892465627575439},
        {Orbit::B, 0.5518771467273614e-2, 0.4446933178717437},
        {Orbit::B, 0.4106777028169394e-2, 0.1299335447650067},
        {Orbit::C, 0.5051846064614808e-2, 0.3457702197611283},
        {Orbit::D, 0.5530248916233094e-2, 0.1590417105383530, 0.8360360154824589}}},
  };
  return t;
}

struct Generator {
  std::array<double, 3> point;
  std::size_t size;
};

Generator generator(const OrbitEntry& e) {
  switch (e.orbit) {
    case Orbit::A1:
      return {{1.0, 0.0, 0.0}, 6};
    case Orbit::A2: {
      const double s = std::sqrt(0.5);
      return {{0.0, s, s}, 12};
    }
    case Orbit::A3: {
      const double s = std::sqrt(1.0 / 3.0);
      return {{s, s, s}, 8};
    }
    case Orbit::B:
      return {{e.a, e.a, std::sqrt(1.0 - 2.0 * e.a * e.a)}, 24};
    case Orbit::C:
      return {{e.a, std::sqrt(1.0 - e.a * e.a), 0.0}, 24};
    case Orbit::D:
      return {{e.a, e.b, std::sqrt(1.0 - e.a * e.a - e.b * e.b)}, 48};
  }
  throw std::logic_error("lebedev: unknown orbit");
}

// Every signed permutation of the generator, duplicates removed (zeros and repeated coordinates
// make some of the 48 coincide); the count must be the orbit's published size.
void append_orbit(const OrbitEntry& e, SphereRule& rule) {
  const Generator g = generator(e);
  std::array<int, 3> perm = {0, 1, 2};
  std::vector<Vec3> orbit;
  do {
    for (int signs = 0; signs < 8; ++signs) {
      Vec3 p;
      for (int k = 0; k < 3; ++k) p[k] = ((signs >> k) & 1 ? -1.0 : 1.0) * g.point[perm[k]];
      // Exact comparison is right here: duplicates come from identical arithmetic (x and −0 vs 0
      // compare equal).
      if (std::find(orbit.begin(), orbit.end(), p) == orbit.end()) orbit.push_back(p);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  if (orbit.size() != g.size) throw std::logic_error("lebedev: orbit of unexpected size");
  for (const Vec3& p : orbit) {
    rule.directions.push_back(p);
    rule.weights.push_back(e.weight);
  }
}

std::vector<SphereRule> build_all() {
  std::vector<SphereRule> rules;
  for (const RuleTable& t : tables()) {
    SphereRule rule;
    rule.points = t.points;
    rule.degree = t.degree;
    for (const OrbitEntry& e : t.orbits) append_orbit(e, rule);
    if (static_cast<int>(rule.directions.size()) != t.points)
      throw std::logic_error("lebedev: rule of unexpected size");
    rules.push_back(std::move(rule));
  }
  return rules;
}

}  // namespace

std::vector<int> lebedev_point_counts() {
  std::vector<int> counts;
  for (const RuleTable& t : tables()) counts.push_back(t.points);
  return counts;
}

const SphereRule& lebedev_rule(int points) {
  static const std::vector<SphereRule> rules = build_all();
  for (const SphereRule& r : rules)
    if (r.points == points) return r;
  std::string list;
  for (int n : lebedev_point_counts()) list += (list.empty() ? "" : ", ") + std::to_string(n);
  throw std::invalid_argument("no Lebedev rule with " + std::to_string(points) +
                              " points (available: " + list + ")");
}

}  // namespace jt::metric
