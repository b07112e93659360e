// ColorVideoVDP on a still image, stage by stage as the reference runs a one-frame video:
// display model -> DKL opponent space -> Laplacian pyramid of Weber contrast -> castleCSF
// sensitivity at the reference's local background -> mutual masking with cross-channel pooling
// (the base band skips masking) -> p-norms over pixels, bands and channels -> JOD.
#include "metric/cvvdp/cvvdp.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "metric/cvvdp/fast_math.h"
#include "metric/cvvdp/parameters.h"
#include "metric/cvvdp/pyramid.h"

namespace jt::metric::cvvdp {

using detail::Plane;

namespace {

// The reference's differentiable power: (x + e)^p - e^p, kept because its offset is visible in
// the pooled values of nearly identical images.
constexpr float kPowEps = 1e-5f;
inline float safe_pow(float x, float p, float eps_p) { return detail::fast_pow(x + kPowEps, p) - eps_p; }
// The same for the exponent 2 of the spatial pooling, exactly.
inline float safe_square(float x) { return (x + kPowEps) * (x + kPowEps) - kPowEps * kPowEps; }
inline double safe_pow_d(double x, double p) { return std::pow(x + 1e-5, p) - std::pow(1e-5, p); }

// Linear sRGB (D65) -> CIE XYZ -> LMS (CIE 2006) -> DKL with a D65 white: the matrices of the
// reference's colour pipeline, multiplied once.
std::array<float, 9> rgb_to_dkl() {
  const double rgb2xyz[9] = {0.4124564, 0.3575761, 0.1804375, 0.2126729, 0.7151522,
                             0.0721750, 0.0193339, 0.1191920, 0.9503041};
  const double xyz2lms[9] = {0.187596268556126,  0.585168649077728,  -0.026384263306304,
                             -0.133397430663221, 0.405505777260049,  0.034502127690364,
                             0.000244379021663,  -0.000542995890619, 0.019406849066323};
  const double lms2dkl[9] = {1, 1, 0, 1, -2.311130179947035, 0, -1, -1, 50.977571328718781};
  double a[9], m[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      a[r * 3 + c] = 0;
      for (int k = 0; k < 3; ++k) a[r * 3 + c] += xyz2lms[r * 3 + k] * rgb2xyz[k * 3 + c];
    }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      m[r * 3 + c] = 0;
      for (int k = 0; k < 3; ++k) m[r * 3 + c] += lms2dkl[r * 3 + k] * a[k * 3 + c];
    }
  std::array<float, 9> out;
  for (int i = 0; i < 9; ++i) out[i] = float(m[i]);
  return out;
}

inline float srgb_to_linear(float v) {
  return v > 0.04045f ? std::pow((v + 0.055f) / 1.055f, 2.4f) : v / 12.92f;
}

using Channels = std::array<Plane, 3>;  // achromatic, red-green, yellow-violet

Channels to_dkl(const Image& img, const DisplayModel& display) {
  if (img.width <= 0 || img.height <= 0 || img.rgb.size() != std::size_t(img.width) * img.height * 3)
    throw std::invalid_argument("cvvdp: image buffer does not match its size");
  static const std::array<float, 9> m = rgb_to_dkl();
  // Images decoded from 8-bit files hold multiples of 1/255: their linear values come from a table
  // (the same float the formula gives), anything else from the formula.
  static const std::array<float, 256> lut = [] {
    std::array<float, 256> t;
    for (int i = 0; i < 256; ++i) t[i] = srgb_to_linear(float(i) / 255.f);
    return t;
  }();
  const float black = float(display.black_level()), refl = float(display.reflected_light());
  const float gain = float(display.peak_luminance) - black, offset = black + refl;
  Channels out{Plane(img.width, img.height), Plane(img.width, img.height), Plane(img.width, img.height)};
  tbb::parallel_for(0, img.height, [&](int y) {
    const float* src = img.rgb.data() + std::size_t(y) * img.width * 3;
    float* d0 = out[0].row(y);
    float* d1 = out[1].row(y);
    float* d2 = out[2].row(y);
    for (int x = 0; x < img.width; ++x) {
      float l[3];
      for (int c = 0; c < 3; ++c) {
        const float v = std::clamp(src[x * 3 + c], 0.f, 1.f);
        const int code = int(v * 255.f + 0.5f);
        const float lin = float(code) / 255.f == v ? lut[code] : srgb_to_linear(v);
        l[c] = gain * lin + offset;
      }
      d0[x] = m[0] * l[0] + m[1] * l[1] + m[2] * l[2];
      d1[x] = m[3] * l[0] + m[4] * l[1] + m[5] * l[2];
      d2[x] = m[6] * l[0] + m[7] * l[1] + m[8] * l[2];
    }
  });
  return out;
}

// How many bands, and their frequencies: halve the resolution while the band's peak frequency
// stays above 0.2 cpd, and keep the last (base) band. This is the rule of the reference's
// pyramid at v0.5.x.
struct BandPlan {
  std::vector<double> freqs;  // per band, cpd; the base band's entry is its nominal peak
  int count() const { return int(freqs.size()); }
};

BandPlan plan_bands(int width, int height, double ppd) {
  const int max_levels = int(std::floor(std::log2(double(std::min(width, height))))) - 1;
  if (max_levels < 1) throw std::invalid_argument("cvvdp: the image is too small for the pyramid");
  int max_band = -1;
  for (int k = 0; k <= 14 && max_band < 0; ++k) {
    const double f = (k == 0 ? 1.0 : 0.3228 * std::pow(2.0, -(k - 1))) * ppd / 2;
    if (f <= 0.2) max_band = k;
  }
  if (max_band < 0) max_band = max_levels;
  const int height_levels = std::clamp(max_band + 1, 0, max_levels);
  BandPlan plan;
  plan.freqs.push_back(ppd / 2);
  for (int f = 0; f < height_levels; ++f) plan.freqs.push_back(0.3228 * std::pow(2.0, -f) * ppd / 2);
  return plan;
}

// Weber contrast of one image's band: (G_b - expand(G_b+1)) / max(expand(G_b+1)_A, 0.01), clamped
// at 1000 and scaled by the band's multiplier; for the base band G_last over its mean background.
struct BandContrast {
  Channels contrast;
  Plane log_background;  // log10 of the local background luminance (empty for the base band)
  float base_log_background = 0;
};

// `want_log_background`: only the reference's background sets the sensitivities.
BandContrast band_contrast(const std::vector<Channels>& gauss, int b, bool want_log_background) {
  const int last = int(gauss.size()) - 1;
  BandContrast out;
  const int w = gauss[b][0].width, h = gauss[b][0].height;
  for (auto& p : out.contrast) p = Plane(w, h);
  if (b == last) {
    double sum = 0;
    for (float v : gauss[b][0].v) sum += std::max(v, 0.01f);
    const float bkg = float(sum / double(gauss[b][0].v.size()));
    out.base_log_background = std::log10(bkg);
    for (int c = 0; c < 3; ++c)
      for (std::size_t i = 0; i < gauss[b][c].v.size(); ++i)
        out.contrast[c].v[i] = std::min(gauss[b][c].v[i] / bkg, 1000.f);
    return out;
  }
  // The reference doubles the contrast of the inner bands (not the first, not the base).
  const float band_mul = b == 0 ? 1.f : 2.f;
  Channels expanded;
  for (int c = 0; c < 3; ++c) expanded[c] = detail::expand(gauss[b + 1][c], w, h);
  if (want_log_background) out.log_background = Plane(w, h);
  tbb::parallel_for(0, h, [&](int y) {
    const float* ea = expanded[0].row(y);
    for (int c = 0; c < 3; ++c) {
      const float* g = gauss[b][c].row(y);
      const float* e = expanded[c].row(y);
      float* dst = out.contrast[c].row(y);
      for (int x = 0; x < w; ++x)
        dst[x] = std::min((g[x] - e[x]) / std::max(ea[x], 0.01f), 1000.f) * band_mul;
    }
    if (want_log_background) {
      float* lb = out.log_background.row(y);
      for (int x = 0; x < w; ++x) lb[x] = detail::fast_log10(std::max(ea[x], 0.01f));
    }
  });
  return out;
}

std::vector<Channels> gaussian_pyramid(Channels level0, int levels) {
  std::vector<Channels> g;
  g.push_back(std::move(level0));
  for (int i = 1; i < levels; ++i) {
    Channels next;
    for (int c = 0; c < 3; ++c) next[c] = detail::reduce(g.back()[c]);
    g.push_back(std::move(next));
  }
  return g;
}

}  // namespace

struct Reference::Impl {
  detail::Parameters params;
  DisplayModel display;
  int width = 0, height = 0;
  BandPlan bands;
  // Per band: the reference's contrast times sensitivity times channel gain (R_p), and the
  // sensitivity times gain (to scale the test's contrast); for the base band the sensitivities are
  // one number per channel.
  struct Band {
    Channels ref_p;
    Channels sens;
    std::array<float, 3> base_sens{};
  };
  std::vector<Band> band;
};

Reference::Reference(const Image& reference, const DisplayModel& display) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.params = detail::load_parameters();
  m.display = display;
  if (display.eotf != "sRGB")
    throw std::invalid_argument("cvvdp: display '" + display.name + "' uses EOTF '" + display.eotf +
                                "'; only sRGB displays are supported");
  m.width = reference.width;
  m.height = reference.height;
  m.bands = plan_bands(reference.width, reference.height, display.pixels_per_degree());
  static const detail::Csf csf(m.params.csf);
  const std::vector<Channels> gauss = gaussian_pyramid(to_dkl(reference, display), m.bands.count());
  const float sens_corr = float(std::pow(10.0, m.params.sensitivity_correction_db / 20));
  const float ch_gain[3] = {1.f, 1.45f, 1.f};  // the mult-mutual model's red-green boost
  const int last = m.bands.count() - 1;
  m.band.resize(m.bands.count());
  for (int b = 0; b <= last; ++b) {
    const double rho = b == last ? 0.1 : m.bands.freqs[b];
    BandContrast bc = band_contrast(gauss, b, true);
    Impl::Band& out = m.band[b];
    std::array<std::vector<float>, 3> rows;
    for (int c = 0; c < 3; ++c) rows[c] = csf.at_frequency(rho, c);
    if (b == last) {
      for (int c = 0; c < 3; ++c)
        out.base_sens[c] = csf.sensitivity(rows[c], bc.base_log_background) * sens_corr;
      out.ref_p = std::move(bc.contrast);
      continue;
    }
    const int w = bc.contrast[0].width, h = bc.contrast[0].height;
    for (int c = 0; c < 3; ++c) {
      out.sens[c] = Plane(w, h);
      out.ref_p[c] = Plane(w, h);
    }
    tbb::parallel_for(0, h, [&](int y) {
      const float* lb = bc.log_background.row(y);
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c) {
          const float s = csf.sensitivity(rows[c], lb[x]) * sens_corr * ch_gain[c];
          out.sens[c].row(y)[x] = s;
          out.ref_p[c].row(y)[x] = bc.contrast[c].row(y)[x] * s;
        }
    });
  }
}

Reference::~Reference() = default;
Reference::Reference(Reference&&) noexcept = default;
Reference& Reference::operator=(Reference&&) noexcept = default;
int Reference::width() const { return impl_->width; }
int Reference::height() const { return impl_->height; }

Result Reference::compare(const Image& test) const {
  const Impl& m = *impl_;
  if (test.width != m.width || test.height != m.height)
    throw std::invalid_argument("cvvdp: test image is " + std::to_string(test.width) + "x" +
                                std::to_string(test.height) + ", reference is " + std::to_string(m.width) +
                                "x" + std::to_string(m.height));
  const detail::Parameters& p = m.params;
  const std::vector<Channels> gauss = gaussian_pyramid(to_dkl(test, m.display), m.bands.count());
  const int last = m.bands.count() - 1;
  const float mask_p = float(p.mask_p);
  const float eps_mask_p = std::pow(kPowEps, mask_p);
  std::array<float, 3> q, eps_q;
  for (int c = 0; c < 3; ++c) {
    q[c] = float(p.mask_q[c]);
    eps_q[c] = std::pow(kPowEps, q[c]);
  }
  std::array<float, 9> xcm;
  for (int i = 0; i < 9; ++i) xcm[i] = float(std::pow(2.0, p.xcm_weights[i]));
  const float mask_gain = float(std::pow(10.0, p.mask_c)), d_max = float(std::pow(10.0, p.d_max));

  Result result;
  result.q_per_band.assign(3, std::vector<double>(m.bands.count(), 0));
  for (int b = 0; b <= last; ++b) {
    result.band_frequencies_cpd.push_back(b == last ? 0.1 : m.bands.freqs[b]);
    const BandContrast bc = band_contrast(gauss, b, true);
    const Impl::Band& rb = m.band[b];
    const int w = bc.contrast[0].width, h = bc.contrast[0].height;
    // Per-row sums, added in row order afterwards, keep the result independent of the scheduling.
    std::vector<std::array<double, 3>> row_sums(h, {0, 0, 0});
    if (b == last) {
      tbb::parallel_for(0, h, [&](int y) {
        for (int c = 0; c < 3; ++c) {
          const float* t = bc.contrast[c].row(y);
          const float* r = rb.ref_p[c].row(y);
          double s = 0;
          for (int x = 0; x < w; ++x) s += safe_square(std::fabs(t[x] - r[x]) * rb.base_sens[c]);
          row_sums[y][c] = s;
        }
      });
    } else {
      Channels test_p, mutual;
      for (int c = 0; c < 3; ++c) {
        test_p[c] = Plane(w, h);
        mutual[c] = Plane(w, h);
      }
      tbb::parallel_for(0, h, [&](int y) {
        for (int c = 0; c < 3; ++c) {
          const float* t = bc.contrast[c].row(y);
          const float* s = rb.sens[c].row(y);
          const float* r = rb.ref_p[c].row(y);
          float* tp = test_p[c].row(y);
          float* mm = mutual[c].row(y);
          for (int x = 0; x < w; ++x) {
            tp[x] = t[x] * s[x];
            mm[x] = std::min(std::fabs(tp[x]), std::fabs(r[x]));
          }
        }
      });
      // Phase uncertainty: the masker is blurred, except on levels too small for the kernel.
      const int pad = int(p.pu_dilate * 2);
      if (p.pu_dilate != 0 && h > pad && w > pad)
        for (int c = 0; c < 3; ++c) detail::gaussian_blur(mutual[c], p.pu_dilate);
      // Channel-wise passes over a row with row buffers keep each inner loop simple enough to
      // vectorize; the sums are taken afterwards, in order.
      tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& range) {
        std::vector<float> buffer(std::size_t(w) * 4);
        float* masker[3] = {buffer.data(), buffer.data() + w, buffer.data() + 2 * w};
        float* d = buffer.data() + 3 * w;
        for (int y = range.begin(); y != range.end(); ++y) {
          for (int c = 0; c < 3; ++c) {
            const float* mm = mutual[c].row(y);
            float* out = masker[c];
            const float qc = q[c], eps = eps_q[c];
            for (int x = 0; x < w; ++x) out[x] = safe_pow(mm[x] * mask_gain, qc, eps);
          }
          for (int c = 0; c < 3; ++c) {
            const float* tp = test_p[c].row(y);
            const float* rp = rb.ref_p[c].row(y);
            const float w0 = xcm[0 * 3 + c], w1 = xcm[1 * 3 + c], w2 = xcm[2 * 3 + c];
            const float *m0 = masker[0], *m1 = masker[1], *m2 = masker[2];
            for (int x = 0; x < w; ++x) {
              const float mc = w0 * m0[x] + w1 * m1[x] + w2 * m2[x];
              const float du = safe_pow(std::fabs(tp[x] - rp[x]), mask_p, eps_mask_p) / (1 + mc);
              d[x] = safe_square(d_max * du / (d_max + du));
            }
            double s = 0;
            for (int x = 0; x < w; ++x) s += d[x];
            row_sums[y][c] = s;
          }
        }
      });
    }
    for (int c = 0; c < 3; ++c) {
      double s = 0;
      for (int y = 0; y < h; ++y) s += row_sums[y][c];
      result.q_per_band[c][b] = safe_pow_d(s / (double(w) * h), 1 / p.beta);
    }
  }

  // Pool over bands (the base band weighted per channel), then over channels.
  double q_total = 0;
  for (int c = 0; c < 3; ++c) {
    const double ch_w = c == 0 ? 1 : p.ch_chrom_w;
    double s = 0;
    for (int b = 0; b <= last; ++b) {
      const double band_w = b == last ? p.baseband_weight[c] : 1;
      s += safe_pow_d(result.q_per_band[c][b] * ch_w * band_w, p.beta_sch);
    }
    q_total += safe_pow_d(safe_pow_d(s, 1 / p.beta_sch), p.beta_tch);
  }
  const double pooled = safe_pow_d(q_total, 1 / p.beta_tch) * p.image_int;
  result.pooled = pooled;
  // Linear below 0.1 so that the regression has a finite slope at zero difference.
  constexpr double q_t = 0.1;
  result.jod = pooled <= q_t ? 10 - p.jod_a * std::pow(q_t, p.jod_exp - 1) * pooled
                             : 10 - p.jod_a * std::pow(pooled, p.jod_exp);
  return result;
}

Result cvvdp(const Image& reference, const Image& test, const DisplayModel& display) {
  return Reference(reference, display).compare(test);
}

}  // namespace jt::metric::cvvdp
