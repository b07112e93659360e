// Greedy keyframe reduction checked on the evaluated curve (see animation_keys.h).
#include "codecs/animation_keys.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace jt::codecs {

double value_error(AnimationPath path, const float* a, const float* b, int components) {
  double e = 0;
  if (path == AnimationPath::Rotation) {
    // The rotation angle 2 acos|a · b| as 4 atan2(|a - s b|, |a + s b|), s the sign of a · b
    // (half the angle between the 4-vectors is that atan2), accurate near zero where acos is not.
    double dot = 0;
    for (int k = 0; k < 4; ++k) dot += double(a[k]) * b[k];
    const double s = dot < 0 ? -1.0 : 1.0;
    double minus = 0, plus = 0;
    for (int k = 0; k < 4; ++k) {
      minus += (a[k] - s * b[k]) * (a[k] - s * b[k]);
      plus += (a[k] + s * b[k]) * (a[k] + s * b[k]);
    }
    return 4.0 * std::atan2(std::sqrt(minus), std::sqrt(plus));
  }
  if (path == AnimationPath::Translation) {
    for (int k = 0; k < components; ++k) e += (double(a[k]) - b[k]) * (double(a[k]) - b[k]);
    return std::sqrt(e);
  }
  for (int k = 0; k < components; ++k) {
    const double d = std::abs(double(a[k]) - b[k]);
    e = std::max(e, path == AnimationPath::Scale ? d / std::max(std::abs(double(b[k])), 1e-3) : d);
  }
  return e;
}

namespace {

// A sampler over the given keys, sharing the original's interpolation, for evaluation.
AnimationSampler curve(const AnimationSampler& like, std::vector<float> times, std::vector<float> values) {
  AnimationSampler s;
  s.interpolation = like.interpolation;
  s.components = like.components;
  s.times = std::move(times);
  s.values = std::move(values);
  return s;
}

class SpanCheck {
 public:
  SpanCheck(const AnimationSampler& original, AnimationPath path, const std::vector<float>& decoded,
            double bound)
      : o_(original), path_(path), decoded_(decoded), bound_(bound), n_(original.components) {}

  // The largest error of interpolating decoded keys a and b over the original keys [a, b] (and the
  // interval midpoints for rotations); stops early once past the bound.
  double error(std::size_t a, std::size_t b) {
    span_.interpolation = o_.interpolation;
    span_.components = n_;
    span_.times = {o_.times[a], o_.times[b]};
    span_.values.assign(decoded_.begin() + a * n_, decoded_.begin() + (a + 1) * n_);
    span_.values.insert(span_.values.end(), decoded_.begin() + b * n_, decoded_.begin() + (b + 1) * n_);
    value_.resize(n_);
    reference_.resize(n_);
    double worst = 0;
    for (std::size_t k = a; k <= b; ++k) {
      sample(span_, path_, o_.times[k], value_.data());
      worst = std::max(worst, value_error(path_, value_.data(), &o_.values[k * n_], n_));
      if (path_ == AnimationPath::Rotation && k < b) {
        const double mid = 0.5 * (double(o_.times[k]) + o_.times[k + 1]);
        sample(span_, path_, mid, value_.data());
        sample(o_, path_, mid, reference_.data());
        worst = std::max(worst, value_error(path_, value_.data(), reference_.data(), n_));
      }
      if (worst > bound_) return worst;
    }
    return worst;
  }

 private:
  const AnimationSampler& o_;
  AnimationPath path_;
  const std::vector<float>& decoded_;
  double bound_;
  int n_;
  AnimationSampler span_;
  std::vector<float> value_, reference_;
};

}  // namespace

ReducedKeys reduce_keys(const AnimationSampler& original, AnimationPath path,
                        const std::vector<float>& decoded, double bound) {
  if (original.interpolation == Interpolation::CubicSpline)
    throw std::invalid_argument("reduce_keys: CUBICSPLINE samplers are not reduced");
  const std::size_t n = original.times.size();
  const int c = original.components;
  if (n == 0 || c <= 0 || original.values.size() != n * std::size_t(c) ||
      decoded.size() != original.values.size())
    throw std::invalid_argument("reduce_keys: values do not match the keys");
  ReducedKeys out;
  auto keep = [&](std::size_t k) {
    out.kept.push_back(k);
    out.times.push_back(original.times[k]);
    out.values.insert(out.values.end(), decoded.begin() + k * c, decoded.begin() + (k + 1) * c);
  };
  // Constant: the first decoded key within the bound of every original key (a one-key sampler is
  // that value at every time, whatever its interpolation).
  double constant = 0;
  for (std::size_t k = 0; k < n && constant <= bound; ++k)
    constant = std::max(constant, value_error(path, &decoded[0], &original.values[k * c], c));
  if (constant <= bound) {
    keep(0);
    out.max_error = constant;
    return out;
  }
  keep(0);
  if (original.interpolation == Interpolation::Step) {
    // A dropped STEP key's interval shows the last kept key's value instead of its own.
    std::size_t last = 0;
    for (std::size_t k = 1; k < n; ++k) {
      const double e = value_error(path, &decoded[last * c], &original.values[k * c], c);
      if (e > bound || k + 1 == n) {
        keep(k);
        last = k;
      } else {
        out.max_error = std::max(out.max_error, e);
      }
    }
  } else {
    SpanCheck check(original, path, decoded, bound);
    std::size_t a = 0;
    while (a + 1 < n) {
      // good: the farthest key known to span; bad: the nearest known not to (n: none yet).
      std::size_t good = a + 1, bad = n;
      for (std::size_t step = 2;; step *= 2) {
        const std::size_t j = std::min(a + step, n - 1);
        if (j <= good) break;
        if (check.error(a, j) > bound) {
          bad = j;
          break;
        }
        good = j;
      }
      if (good == n - 1) bad = n;
      while (bad - good > 1) {
        const std::size_t mid = good + (bad - good) / 2;
        if (check.error(a, mid) <= bound)
          good = mid;
        else
          bad = mid;
      }
      keep(good);
      a = good;
    }
  }
  out.max_error = std::max(out.max_error, curve_error(original, path, out.times, out.values, 1));
  return out;
}

double curve_error(const AnimationSampler& original, AnimationPath path, const std::vector<float>& times,
                   const std::vector<float>& values, int per_interval) {
  const AnimationSampler reduced = curve(original, times, values);
  const int c = original.components;
  std::vector<float> a(c), b(c);
  double worst = 0;
  auto at = [&](double t) {
    sample(reduced, path, t, a.data());
    sample(original, path, t, b.data());
    worst = std::max(worst, value_error(path, a.data(), b.data(), c));
  };
  const std::size_t n = original.times.size();
  for (std::size_t k = 0; k < n; ++k) {
    at(original.times[k]);
    if (k + 1 < n)
      for (int j = 1; j <= per_interval; ++j)
        at(original.times[k] + (double(original.times[k + 1]) - original.times[k]) * j / (per_interval + 1));
  }
  for (float t : times) at(t);
  return worst;
}

}  // namespace jt::codecs
