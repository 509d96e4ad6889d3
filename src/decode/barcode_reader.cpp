#include "decode/barcode_reader.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "decode/marker_geometry.hpp"
#include "decode/simd_loops.hpp"
#include "decode/thread_buffers.hpp"

namespace mrt {
namespace decode {

namespace {

// Columns of the design: the fitted value of pixel i is
//   W - S pent_i - sum_b y_b cell_b(i) - sum_c z_c ring_i [site_i = c] - f floor_i
// with W the white level, S the black-white span, y_b = S x_b (x_b: cell b's
// darkness), z_c = S rho_c (rho_c: how dark the red ring looks at Bayer
// site c, ~1 at green and blue sites, ~0 at red ones) and f how dark the
// floor beyond the ring is (blur carries both into the disc's rim): linear
// in all of it.
enum Column { kWhite, kSpan, kCell0, kRing0 = kCell0 + marker::kCells, kFloor = kRing0 + 4, kColumns };

// Blur of the cell model, px, at least. Overestimating it only sharpens
// the fit (a little more noise); underestimating it lets blurred cells
// flip, so the floor sits at the blurry end of what cameras in focus give.
constexpr double kModelBlurFloorPx = 0.7;

// The disc pixels within this share of R hold all six cells but the outer
// corners of the outer column: enough to read them without the ring.
constexpr double kRingFreeShare = 0.70;

// Pixels that fit no marker (beyond 4.685 robust sigmas) in over this share
// of the disc make the fit robust: Tukey weights, and candidates compared by
// truncated squares.
constexpr double kContaminatedShare = 0.02;

// The pixels a misfit of the model is shared by: a Gaussian blur's
// footprint, 2 pi sigma^2. Smaller counts read more of the R = 8 markers
// under 1.2 px blur (cells of 1.6 px; of 128: counted once per pixel, 90
// read and 2 wrong; 1 sigma^2: 69 read; 2 sigma^2: 45; 2 pi sigma^2:
// none), but 2 sigma^2 lets a second ID under a cable's edge through.
constexpr double kMisfitFootprint = 2 * M_PI;


// How far short of the ring's inner ramp, px, a pixel counts as beyond
// the ring's reach (far above the float offsets' rounding).
constexpr double kRingReachMarginPx = 0.01;

// The pentagon's three distance terms (marker_geometry.hpp), in the basis' floats.
const marker::PentagonTerms<float> kPent;

struct BasisLoop {
  float c, s;                 // heading
  float shift_x, shift_y;     // this pass's motion offset, px
  float inv_width;            // 1 / the smoothstep's width
  float radius;
  float weight;               // 1 / passes
};

// The Gaussian CDF as a smoothstep of the same slope at 0 (error < 0.02,
// far below what the estimated blur costs; no transcendental calls).
inline float smooth_cdf(float z, float inv_width) {
  const float t = vclamp01(z * inv_width + 0.5f);
  return t * t * (3 - 2 * t);
}

// exp(-z^2 / 2 sigma^2) to match smooth_cdf: its derivative, 1 at z = 0.
inline float smooth_bump(float z, float inv_width) {
  const float t = vclamp01(z * inv_width + 0.5f);
  return 4 * t * (1 - t);
}

// The bivariate normal's first-order term at a corner whose edges' normals
// have correlation rho (the cosine of the angle between them): asin(rho) /
// (2 pi) makes the value at the vertex exact (the corner's share of the
// turn). For the pentagon's obtuse corners rho = cos 47.6 deg.
const float kObtuseCorner = static_cast<float>(std::asin(std::cos(47.6 * M_PI / 180)) / (2 * M_PI));

// Stores or adds one design value.
template <bool add>
inline void put(float* __restrict col, int i, float value) {
  if (add)
    col[i] += value;
  else
    col[i] = value;
}

// One motion position's blurred basis of pixels [0, n), scaled by
// L.weight, into the design columns X (column-major, column_stride apart): stored, or
// with `add` added. Without `ring` the ring's and the floor's columns are
// not computed (a read of the pixels short of the ring leaves them out).
// `omp simd`: the thirteen columns are disjoint ranges of X, which the
// compiler could not see from the pointers.
template <bool ring, bool add>
MRT_SIMD_CLONES void basis_columns(const float* __restrict dxs, const float* __restrict dys,
                                   const float* __restrict sites, int n, const BasisLoop& L, float* X,
                                   int column_stride) {
  const float c = L.c, s = L.s, iw = L.inv_width, R = L.radius, k = L.weight;
  const float sx = L.shift_x, sy = L.shift_y, obtuse = kObtuseCorner;
  const float ue0 = -0.16f * R, ue1 = -0.36f * R, ue2 = -0.56f * R, ue3 = -0.76f * R;
  const float we0 = -0.2f * R, we2 = 0.2f * R;
  const float ring_in = static_cast<float>(marker::kRingInner) * R, ring_out = R;
  const float phy = kPent.half_y * R, psx = kPent.sx, psy = kPent.sy, psoff = kPent.soff * R;
  const size_t stride = static_cast<size_t>(column_stride);
  float* const white_col = X + kWhite * stride;
  float* const span_col = X + kSpan * stride;
  float* const cell_col = X + kCell0 * stride;
  float* const ring_col = X + kRing0 * stride;
  float* const floor_col = X + kFloor * stride;
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const float dx = dxs[i] - sx, dy = dys[i] - sy;
    const float u = dx * c + dy * s, w = dy * c - dx * s;
    // The blurred pentagon: the product of its five blurred half-planes,
    // exact where edges meet at right angles (the back edge's corners, about
    // the apex), plus the first-order term of the bivariate normal at the
    // two obtuse corners (top and bottom edge against the slanted ones).
    const float t_up = phy - w, t_dn = phy + w;
    const float s_up = psoff - u * psx - w * psy, s_dn = psoff - u * psx + w * psy;
    const float back = smooth_cdf(u, iw);
    const float St_up = smooth_cdf(t_up, iw), St_dn = smooth_cdf(t_dn, iw);
    const float Ss_up = smooth_cdf(s_up, iw), Ss_dn = smooth_cdf(s_dn, iw);
    const float corner_up = obtuse * smooth_bump(t_up, iw) * smooth_bump(s_up, iw);
    const float corner_dn = obtuse * smooth_bump(t_dn, iw) * smooth_bump(s_dn, iw);
    put<add>(white_col, i, k);
    put<add>(span_col, i, -k * back * ((St_up * Ss_up + corner_up) * (St_dn * Ss_dn + corner_dn)));
    const float eu0 = smooth_cdf(u - ue0, iw), eu1 = smooth_cdf(u - ue1, iw);
    const float eu2 = smooth_cdf(u - ue2, iw), eu3 = smooth_cdf(u - ue3, iw);
    const float ew0 = smooth_cdf(w - we0, iw), ew1 = smooth_cdf(w, iw), ew2 = smooth_cdf(w - we2, iw);
    const float r0 = ew0 - ew1, r1 = ew1 - ew2;
    const float c0 = eu1 - eu0, c1 = eu2 - eu1, c2 = eu3 - eu2;
    put<add>(cell_col, i, -k * c0 * r0);
    put<add>(cell_col + stride, i, -k * c1 * r0);
    put<add>(cell_col + 2 * stride, i, -k * c2 * r0);
    put<add>(cell_col + 3 * stride, i, -k * c0 * r1);
    put<add>(cell_col + 4 * stride, i, -k * c1 * r1);
    put<add>(cell_col + 5 * stride, i, -k * c2 * r1);
    if (ring) {
      const float r = std::sqrt(dx * dx + dy * dy);
      const float beyond = smooth_cdf(r - ring_out, iw);
      const float krg = k * (smooth_cdf(r - ring_in, iw) - beyond);
      const float site = sites[i];
      put<add>(ring_col, i, -static_cast<float>(site == 0.0f) * krg);
      put<add>(ring_col + stride, i, -static_cast<float>(site == 1.0f) * krg);
      put<add>(ring_col + 2 * stride, i, -static_cast<float>(site == 2.0f) * krg);
      put<add>(ring_col + 3 * stride, i, -static_cast<float>(site == 3.0f) * krg);
      put<add>(floor_col, i, -k * beyond);
    }
  }
}

// One motion position's blurred basis of all n pixels into the design
// columns X (column-major, stride n): the first position stores, the others
// add. Without `ring` the ring's and floor's columns are 0 (their
// parameters solve to 0, and residuals reads them). The pixels before
// `ring_from` (a multiple of kPad) lie short of the blurred ring's reach:
// their ring and floor columns are exactly 0 and are only filled with 0.
void add_basis(const DiscPixels& px, int n, int ring_from, const BasisLoop& L, bool first, bool ring, float* X) {
  const float *dx = px.dx.data(), *dy = px.dy.data(), *site = px.site.data();
  if (ring) {
    // The prefix as without the ring (the same values, bit for bit), the
    // rest with it; X's columns are offset to the suffix's rows.
    const int m = std::min(ring_from, n);
    if (first) {
      basis_columns<false, false>(dx, dy, site, m, L, X, n);
      for (int p = kRing0; p < kColumns; ++p)
        std::fill(X + static_cast<size_t>(p) * n, X + static_cast<size_t>(p) * n + m, 0.0f);
      basis_columns<true, false>(dx + m, dy + m, site + m, n - m, L, X + m, n);
    } else {
      basis_columns<false, true>(dx, dy, site, m, L, X, n);
      basis_columns<true, true>(dx + m, dy + m, site + m, n - m, L, X + m, n);
    }
    return;
  }
  if (first) {
    basis_columns<false, false>(dx, dy, site, n, L, X, n);
    std::fill(X + static_cast<size_t>(kRing0) * n, X + static_cast<size_t>(kColumns) * n, 0.0f);
  } else {
    basis_columns<false, true>(dx, dy, site, n, L, X, n);
  }
}

// e_i = v_i - sum_p X_p(i) theta_p.
MRT_SIMD_CLONES void residuals(const float* __restrict X, const float* __restrict v, int n, const float* theta,
                               float* __restrict e) {
  for (int i = 0; i < n; ++i) e[i] = v[i];
  for (int p = 0; p < kColumns; ++p) {
    const float t = theta[p];
    const float* col = X + p * n;
    for (int i = 0; i < n; ++i) e[i] -= col[i] * t;
  }
}

// The Cholesky factor of an N x N symmetric positive definite matrix, for
// solves and the inverse. N is a compile-time size: the loops' bounds are
// known, so the compiler unrolls them (the same operations in the same
// order as loops over a run-time n, a third of the instructions), and
// `GCC unroll` makes them straight-line code (at N = 13 GCC kept the loops:
// their counters and branches cost about as much as the arithmetic).
template <int N>
struct Cholesky {
  double L[N * N];

  // A row-major (lower part read); false when a pivot vanishes.
  bool factor(const double* A) {
#pragma GCC unroll 16
    for (int i = 0; i < N; ++i)
#pragma GCC unroll 16
      for (int j = 0; j <= i; ++j) {
        double sum = A[i * N + j];
#pragma GCC unroll 16
        for (int k = 0; k < j; ++k) sum -= L[i * N + k] * L[j * N + k];
        if (i == j) {
          if (!(sum > 1e-9)) return false;
          L[i * N + i] = std::sqrt(sum);
        } else {
          L[i * N + j] = sum / L[j * N + j];
        }
      }
    return true;
  }
  // x = A^-1 b, where b[i] = 0 for i < first (the forward pass starts there:
  // the entries before it are 0 whatever L holds).
  void solve(const double* b, double* x, int first = 0) const {
    double y[N];
    for (int i = 0; i < first; ++i) y[i] = 0;
#pragma GCC unroll 16
    for (int i = first; i < N; ++i) {
      double sum = b[i];
#pragma GCC unroll 16
      for (int k = first; k < i; ++k) sum -= L[i * N + k] * y[k];
      y[i] = sum / L[i * N + i];
    }
#pragma GCC unroll 16
    for (int i = N - 1; i >= 0; --i) {
      double sum = y[i];
#pragma GCC unroll 16
      for (int k = i + 1; k < N; ++k) sum -= L[k * N + i] * x[k];
      x[i] = sum / L[i * N + i];
    }
  }
  // Columns [first, last) of A^-1 (row-major N x N; the rest untouched).
  void inverse_columns(int first, int last, double* out) const {
    for (int p = first; p < last; ++p) {
      double unit[N] = {}, col[N];
      unit[p] = 1;
      solve(unit, col, p);
      for (int q = 0; q < N; ++q) out[q * N + p] = col[q];
    }
  }
};

// The weighted normal equations of the design: A = X^T W X, b = X^T W v,
// vv = v^T W v.
struct NormalEquations {
  double A[kColumns * kColumns];
  double b[kColumns];
  double vv;
};

// Sixteen weighted products at once: sums over i of wa[r][i] * b[c][i] for
// four rows r and four columns c. Blocks of the Gram matrix this way load
// each column once per block instead of once per product.
MRT_SIMD_CLONES void gram_block(const float* __restrict a0, const float* __restrict a1, const float* __restrict a2,
                                const float* __restrict a3, const float* __restrict b0, const float* __restrict b1,
                                const float* __restrict b2, const float* __restrict b3, int n, float out[16]) {
  float s00 = 0, s01 = 0, s02 = 0, s03 = 0, s10 = 0, s11 = 0, s12 = 0, s13 = 0;
  float s20 = 0, s21 = 0, s22 = 0, s23 = 0, s30 = 0, s31 = 0, s32 = 0, s33 = 0;
#pragma omp simd reduction(+ : s00, s01, s02, s03, s10, s11, s12, s13, s20, s21, s22, s23, s30, s31, s32, s33)
  for (int i = 0; i < n; ++i) {
    const float x0 = a0[i], x1 = a1[i], x2 = a2[i], x3 = a3[i];
    const float y0 = b0[i], y1 = b1[i], y2 = b2[i], y3 = b3[i];
    s00 += x0 * y0; s01 += x0 * y1; s02 += x0 * y2; s03 += x0 * y3;
    s10 += x1 * y0; s11 += x1 * y1; s12 += x1 * y2; s13 += x1 * y3;
    s20 += x2 * y0; s21 += x2 * y1; s22 += x2 * y2; s23 += x2 * y3;
    s30 += x3 * y0; s31 += x3 * y1; s32 += x3 * y2; s33 += x3 * y3;
  }
  const float s[16] = {s00, s01, s02, s03, s10, s11, s12, s13, s20, s21, s22, s23, s30, s31, s32, s33};
  for (int k = 0; k < 16; ++k) out[k] = s[k];
}

MRT_SIMD_CLONES void weigh_column(const float* __restrict x, const float* __restrict w, int n, float* __restrict out) {
  for (int i = 0; i < n; ++i) out[i] = x[i] * w[i];
}

// The design with the pixel values as one more column: its weighted Gram
// matrix holds A, b and vv at once.
constexpr int kGramColumns = kColumns + 1;

// normal_equations' weighted columns and a column of zeros.
struct GramBuffers {
  std::vector<float> weighted, zeros;
};

// read_barcode's design (column-major), weights, residuals, the first
// round's weights, values and normal equations.
struct ReadBuffers {
  std::vector<float> X, w, e, wbase, v;
  NormalEquations ne;
};

// Columns left out (the ring's and the floor's where the pixels used lie
// beyond their reach) get an identity row: their parameters solve to 0.
// With `unit_weights` (every weight 1, or 0 on rows where X and v are 0)
// the columns are their own weighted copies. The ring's and the floor's
// columns are 0 on the rows before `ring_from` (a multiple of kPad): a
// block of products with them sums only the rows from there (the same
// sums: the rows left out add exact zeros, and kPad keeps each row in its
// SIMD lane).
void normal_equations(const float* X, const float* v, const float* w, int n, int ring_from, const bool* present,
                      bool unit_weights, NormalEquations& ne) {
  GramBuffers& buffers = thread_buffers<GramBuffers>();
  std::vector<float>& weighted = buffers.weighted;
  weighted.resize(static_cast<size_t>(kGramColumns) * n);
  const float* col[kGramColumns + 3];
  const float* wcol[kGramColumns + 3];
  std::vector<float>& zeros = buffers.zeros;
  zeros.assign(static_cast<size_t>(n), 0.0f);
  int used[kGramColumns + 3], m = 0;
  int zero_rows[kGramColumns + 3];  // the column's leading rows of zeros
  for (int p = 0; p < kGramColumns; ++p) {
    if (p < kColumns && !present[p]) continue;
    const float* x = p < kColumns ? X + static_cast<size_t>(p) * n : v;
    used[m] = p;
    zero_rows[m] = p >= kRing0 && p < kColumns ? std::min(ring_from, n) : 0;
    col[m] = x;
    if (unit_weights) {
      wcol[m] = x;
    } else {
      float* weighted_col = weighted.data() + static_cast<size_t>(p) * n;
      weigh_column(x, w, n, weighted_col);
      wcol[m] = weighted_col;
    }
    ++m;
  }
  const int blocks = (m + 3) / 4;
  for (int k = m; k < blocks * 4; ++k) {  // padding columns of zeros
    used[k] = -1;
    col[k] = zeros.data();
    wcol[k] = zeros.data();
    zero_rows[k] = n;
  }
  const auto block_zero_rows = [&](int first) {
    return std::min(std::min(zero_rows[first], zero_rows[first + 1]), std::min(zero_rows[first + 2], zero_rows[first + 3]));
  };
  double G[kGramColumns + 3][kGramColumns + 3] = {};
  for (int br = 0; br < blocks; ++br)
    for (int bc = br; bc < blocks; ++bc) {
      float out[16];
      const int r = 4 * br, c = 4 * bc;
      const int o = std::max(block_zero_rows(r), block_zero_rows(c));
      gram_block(wcol[r] + o, wcol[r + 1] + o, wcol[r + 2] + o, wcol[r + 3] + o, col[c] + o, col[c + 1] + o,
                 col[c + 2] + o, col[c + 3] + o, n - o, out);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) G[r + i][c + j] = G[c + j][r + i] = out[4 * i + j];
    }
  for (int p = 0; p < kColumns; ++p) {
    for (int q = 0; q < kColumns; ++q) ne.A[p * kColumns + q] = p == q ? 1.0 : 0.0;
    ne.b[p] = 0;
  }
  ne.vv = 0;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const int p = used[i], q = used[j];
      if (p == kColumns && q == kColumns)
        ne.vv = G[i][j];
      else if (q == kColumns)
        ne.b[p] = G[i][j];
      else if (p < kColumns)
        ne.A[p * kColumns + q] = G[i][j];
    }
}

// The full fit: theta, and in `chol` the factor of the (regularised)
// normal matrix, whose inverse gives the cells' errors.
// Regularisation: cells pulled weakly towards "undecided" (y_b = S / 2),
// which keeps cells with few pixels (frame border) from blowing up, and
// the ring and floor terms towards 0, which keeps sites the ring barely
// reaches regular.
bool solve_full(const NormalEquations& ne, double lambda, double* theta, Cholesky<kColumns>& chol) {
  double A[kColumns * kColumns];
  std::copy(ne.A, ne.A + kColumns * kColumns, A);
  for (int bit = 0; bit < marker::kCells; ++bit) {
    const int p = kCell0 + bit;
    A[p * kColumns + p] += lambda;
    A[p * kColumns + kSpan] -= 0.5 * lambda;
    A[kSpan * kColumns + p] -= 0.5 * lambda;
    A[kSpan * kColumns + kSpan] += 0.25 * lambda;
  }
  for (int c = kRing0; c < kColumns; ++c) A[c * kColumns + c] += lambda;
  if (!chol.factor(A)) return false;
  chol.solve(ne.b, theta);
  return true;
}

// How much worse the fit gets when the cells are binary, `bits`, instead of
// free: the least-squares cost of the six constraints y_b = S bit_b, from
// the free fit theta and its inverse normal matrix (exact for the
// quadratic cost; the cells' regularisation adds the same to every
// candidate).
double binary_cells_cost(const double* theta, const double* inverse, int bits) {
  constexpr int m = marker::kCells;
  double d[m], M[m * m];
  const auto inv = [&](int p, int q) { return inverse[p * kColumns + q]; };
  for (int j = 0; j < m; ++j) {
    const double bj = (bits >> j) & 1;
    d[j] = theta[kCell0 + j] - bj * theta[kSpan];
    for (int k = 0; k <= j; ++k) {
      const double bk = (bits >> k) & 1;
      M[j * m + k] = inv(kCell0 + j, kCell0 + k) - bk * inv(kCell0 + j, kSpan) - bj * inv(kSpan, kCell0 + k) +
                     bj * bk * inv(kSpan, kSpan);
    }
  }
  Cholesky<m> chol;
  if (!chol.factor(M)) return 1e300;
  double x[m];
  chol.solve(d, x);
  double cost = 0;
  for (int j = 0; j < m; ++j) cost += d[j] * x[j];
  return cost;
}

// The median of |e| over the pixels of weight > 0, to half a level: a
// histogram, not a selection (this runs once per round of every read).
double median_abs(const std::vector<float>& e, const std::vector<float>& w, size_t n) {
  constexpr int kBins = 256;  // half-level bins up to 128 levels; beyond: the last
  int hist[kBins] = {};
  int m = 0;
  for (size_t i = 0; i < n; ++i) {
    if (w[i] <= 0) continue;
    ++hist[std::min(kBins - 1, static_cast<int>(std::abs(e[i]) * 2))];
    ++m;
  }
  if (m == 0) return 0;
  int cum = 0;
  for (int b = 0; b < kBins; ++b) {
    cum += hist[b];
    if (2 * cum > m) return 0.5 * b + 0.25;
  }
  return 0.5 * kBins;
}

// Of the pixels [0, count): how many are in the fit (base weight > 0), and
// how many of those lie beyond `limit` (|residual|). Branch-free, so it
// vectorises; integer counts, so in any order.
struct FarCount {
  int used = 0, far = 0;
};

MRT_SIMD_CLONES FarCount count_far(const float* __restrict e, const float* __restrict wbase, int count,
                                   double limit) {
  int used = 0, far = 0;
#pragma omp simd reduction(+ : used, far)
  for (int i = 0; i < count; ++i) {
    const int in = wbase[i] > 0 ? 1 : 0;
    used += in;
    far += in & (static_cast<double>(vabs(e[i])) > limit ? 1 : 0);
  }
  return {used, far};
}

// The next round's weights of pixels [0, count) into w: Tukey's biweight
// at `c` once the fit is robust (else 1) for the pixels in the fit, 0 for
// the others; with `censor`, clipped pixels the fit puts below the top
// count fully. Returns how many pixels changed between in and out of the
// fit.
MRT_SIMD_CLONES int tukey_weights(const float* __restrict e, const float* __restrict wbase,
                                  const float* __restrict weight, const float* __restrict at_top, int count, double c,
                                  bool robust, bool censor, float* __restrict w) {
  int flipped = 0;
#pragma omp simd reduction(+ : flipped)
  for (int i = 0; i < count; ++i) {
    const double r = e[i] / c;
    const double t = 1 - r * r;
    const float tukey = vabs(r) < 1 ? static_cast<float>(t * t) : 0.0f;
    float wi = wbase[i] > 0 ? (robust ? tukey : 1.0f) : 0.0f;
    const bool clipped_below = censor && weight[i] > 0 && at_top[i] > 0 && e[i] > 0;
    wi = clipped_below ? 1.0f : wi;
    flipped += (wi > 0) != (w[i] > 0) ? 1 : 0;
    w[i] = wi;
  }
  return flipped;
}

// Pixels at the sensor's top out of the fit: weight 0 (branch-free, so it
// vectorises).
MRT_SIMD_CLONES void drop_at_top(const float* __restrict at_top, int count, float* __restrict w) {
  for (int i = 0; i < count; ++i) w[i] = at_top[i] > 0 ? 0.0f : w[i];
}

// How many of the weights are not 1 (a count, not a flag and-ed per pixel,
// so it vectorises).
MRT_SIMD_CLONES int count_not_one(const float* __restrict w, int count) {
  int not_one = 0;
#pragma omp simd reduction(+ : not_one)
  for (int i = 0; i < count; ++i) not_one += w[i] != 1.0f ? 1 : 0;
  return not_one;
}

// The weighted sums the correlation of the pixels v with the model v - e
// needs.
struct CorrelationSums {
  double w = 0, v = 0, m = 0, vv = 0, mm = 0, vm = 0;
};

MRT_SIMD_CLONES CorrelationSums correlation_sums(const float* __restrict w, const float* __restrict v,
                                                 const float* __restrict e, int count) {
  double sw = 0, sv = 0, sm = 0, svv = 0, smm = 0, svm = 0;
#pragma omp simd reduction(+ : sw, sv, sm, svv, smm, svm)
  for (int i = 0; i < count; ++i) {
    const double wi = w[i], vi = v[i], mi = v[i] - e[i];
    sw += wi;
    sv += wi * vi;
    sm += wi * mi;
    svv += wi * vi * vi;
    smm += wi * mi * mi;
    svm += wi * vi * mi;
  }
  return {sw, sv, sm, svv, smm, svm};
}

// Each side's values over the model's (v = model + e) per Bayer site, for
// BarcodeRead::side_scale: sum w v m / sum w m^2. (Scalar: only discs across
// a camera edge.)
void side_scales(const DiscPixels& px, const float* v, const float* e, const float* w, size_t count,
                 BarcodeRead& out) {
  double vm[4][4] = {}, mm[4][4] = {};
  int num[4][4] = {};
  for (size_t i = 0; i < count; ++i) {
    const int side = px.side[i], site = static_cast<int>(px.site[i]);
    ++out.side_pixels[side];
    if (!(w[i] > 0) || px.at_top[i] > 0) continue;
    const double m = static_cast<double>(v[i]) - e[i];
    vm[side][site] += w[i] * v[i] * m;
    mm[side][site] += w[i] * m * m;
    ++num[side][site];
  }
  for (int side = 0; side < 4; ++side)
    for (int site = 0; site < 4; ++site)
      if (num[side][site] >= BarcodeRead::kMinSideSitePixels && mm[side][site] > 0)
        out.side_scale[side][site] = static_cast<float>(vm[side][site] / mm[side][site]);
}

}  // namespace

CellBlur cell_blur(const BlurEstimate& blur, const TemplateBlur& tblur) {
  CellBlur c;
  // The pixels' own width adds about 0.3 px of blur to the optics'.
  c.sigma = std::max(kModelBlurFloorPx, std::hypot(blur.sigma, 0.3));
  c.motion_x = tblur.motion_x;
  c.motion_y = tblur.motion_y;
  c.shifts = tblur.shifts;
  return c;
}

BarcodeRead read_barcode(const DiscPixels& px, double radius, double heading, const CellBlur& blur,
                         const BarcodeDecision& decide) {
  BarcodeRead out;
  if (px.count < 24 || !(radius > 1) || px.value.empty()) return out;
  // When the blurred ring does not reach far in, only the pixels short of
  // it are read, without the ring's and the floor's terms: most markers in
  // focus, for about a third of the work. The rest take the whole disc.
  const double motion = std::hypot(blur.motion_x, blur.motion_y);
  const double ring_free = marker::kRingInner * radius - 2.5 * blur.sigma - (blur.shifts > 1 ? 0.5 * motion : 0.0);
  const bool near_only = ring_free >= kRingFreeShare * radius;
  const size_t used = near_only ? std::min(px.value.size(), (px.within(ring_free) + kPad - 1) / kPad * kPad)
                                : px.value.size();
  const int n = static_cast<int>(used);
  const size_t count = std::min(px.count, used);
  bool present[kColumns];
  for (int p = 0; p < kColumns; ++p) present[p] = !near_only || p < kRing0;
  ReadBuffers& buffers = thread_buffers<ReadBuffers>();
  std::vector<float>& X = buffers.X;  // the design, column-major
  std::vector<float>& w = buffers.w;
  std::vector<float>& e = buffers.e;
  std::vector<float>& wbase = buffers.wbase;
  std::vector<float>& v = buffers.v;
  X.resize(static_cast<size_t>(kColumns) * n);
  BasisLoop L;
  L.c = static_cast<float>(std::cos(heading));
  L.s = static_cast<float>(std::sin(heading));
  // The smoothstep of smooth_cdf as wide as a Gaussian of the same
  // variance (sqrt 20 sigma): slope-matched ones (3.76 sigma) read blurred
  // cells no better, and variance is what deconvolving the cells needs.
  L.inv_width = static_cast<float>(1.0 / (blur.sigma * std::sqrt(20.0)));
  L.radius = static_cast<float>(radius);
  const int passes = std::max(1, blur.shifts);
  L.weight = 1.0f / static_cast<float>(passes);
  // The pixels short of the blurred ring's inner ramp (and of the floor's,
  // further out) at every motion position, to a whole kPad: their ring and
  // floor columns are 0. (within() may count a bucket beyond its radius:
  // asked a bucket short; the margin covers the float offsets' rounding.)
  const double ring_reach = marker::kRingInner * radius - 0.5 / L.inv_width -
                            (passes > 1 ? 0.5 * motion : 0.0) - kRingReachMarginPx - 1.0 / kBucketsPerPx;
  const int ring_from =
      ring_reach > 0 ? static_cast<int>(std::min(px.within(ring_reach), count) / kPad * kPad) : 0;
  for (int j = 0; j < passes; ++j) {
    const double f = passes == 1 ? 0.0 : static_cast<double>(j) / (passes - 1) - 0.5;
    L.shift_x = static_cast<float>(f * blur.motion_x);
    L.shift_y = static_cast<float>(f * blur.motion_y);
    add_basis(px, n, ring_from, L, j == 0, !near_only, X.data());
  }
  // The padding rows' design is 0, as their values and weights are (so
  // unit weights need no weighted copies of the columns).
  for (int p = 0; p < kColumns; ++p)
    std::fill(X.begin() + static_cast<std::ptrdiff_t>(p) * n + static_cast<std::ptrdiff_t>(count),
              X.begin() + static_cast<std::ptrdiff_t>(p + 1) * n, 0.0f);
  // Pixels at the sensor's top: where the disc's white itself clips
  // (overexposure) they say only "at least this bright", so they are left
  // out of the first fit and afterwards count only where the fit would put
  // them below the top. Where the white does not clip they are glints, and
  // are left out altogether.
  wbase.assign(px.weight.begin(), px.weight.begin() + n);
  const int unclipped = static_cast<int>(count) - px.clipped;
  const bool white_clips = px.white_clips;
  const bool censor = white_clips && unclipped >= 32 && unclipped < static_cast<int>(count);
  if (censor || !white_clips) drop_at_top(px.at_top.data(), static_cast<int>(count), wbase.data());
  w = wbase;
  e.resize(n);
  v.assign(px.value.begin(), px.value.begin() + n);

  double theta[kColumns];
  NormalEquations& ne = buffers.ne;
  Cholesky<kColumns> chol;  // the last round's factor: its inverse gives the errors and candidates
  const double span_guess = std::max(10.0, px.white - px.black);
  double lambda = 0;
  double scale = 0, weigh = 0;
  bool robust = false;
  // Rounds: least squares, then Tukey-weighted rounds while some pixels fit
  // no marker (a cable across it, a glint on it), and while clipped pixels
  // change sides.
  for (int round = 0; round < 6; ++round) {
    // All weights 1 (the first round, mostly): X's padding rows are 0, so
    // the columns need no weighted copies.
    const bool unit = count_not_one(w.data(), static_cast<int>(count)) == 0;
    normal_equations(X.data(), v.data(), w.data(), n, ring_from, present, unit, ne);
    if (round == 0) {
      // The cells' pull towards "undecided": 2 % of a cell's own weight;
      // where no cell has a pixel, 2 % of one pixel's. (Where the white
      // clips and every cell is white, the first round leaves all the
      // cells' pixels out: the fit failed there, and every ID-0 marker at
      // 2x exposure was unread; the censored rounds after it see them.)
      double trace = 0;
      for (int bit = 0; bit < marker::kCells; ++bit) trace += ne.A[(kCell0 + bit) * kColumns + kCell0 + bit];
      lambda = 0.02 * (trace > 0 ? trace / marker::kCells : 1.0);
    }
    if (!solve_full(ne, lambda, theta, chol)) return out;
    float th[kColumns];
    for (int p = 0; p < kColumns; ++p) th[p] = static_cast<float>(theta[p]);
    residuals(X.data(), v.data(), n, th, e.data());
    scale = std::max(1.4826 * median_abs(e, wbase, count), 0.01 * span_guess);
    // Against outliers the scale is the fit's, but at most three times the
    // pixels' own noise: a cable over a tenth of the disc drags a first
    // least-squares fit so far that its residuals hide the cable.
    weigh = std::min(scale, 3 * std::max(px.noise, 1.0));
    const FarCount counted = count_far(e.data(), wbase.data(), static_cast<int>(count), 4.685 * weigh);
    const int far = counted.far, used = counted.used;
    out.outliers = used ? static_cast<double>(far) / used : 0;
    robust |= far > kContaminatedShare * used;
    // The next round's weights: Tukey's once outliers showed; clipped
    // pixels count where the fit puts them below the sensor's top.
    // (Neither robust nor censored, the weights stay wbase's 0 and 1 -- the
    // pixels' own weights are 0 or 1 -- and none flips: nothing to compute.)
    const int flipped = robust || censor ? tukey_weights(e.data(), wbase.data(), px.weight.data(), px.at_top.data(),
                                                         static_cast<int>(count), 4.685 * weigh, robust, censor,
                                                         w.data())
                                         : 0;
    if (!robust && flipped == 0) break;
    if (robust && far <= kContaminatedShare * used && flipped == 0) break;
  }
  {
    const CorrelationSums c = correlation_sums(w.data(), v.data(), e.data(), static_cast<int>(count));
    const double sw = c.w, sv = c.v, sm = c.m, svv = c.vv, smm = c.mm, svm = c.vm;
    const double cvv = svv - sv * sv / std::max(sw, 1e-9), cmm = smm - sm * sm / std::max(sw, 1e-9);
    const double cvm = svm - sv * sm / std::max(sw, 1e-9);
    out.fit_correlation = cvv > 0 && cmm > 0 ? cvm / std::sqrt(cvv * cmm) : 0;
  }
  if (!px.side.empty()) side_scales(px, v.data(), e.data(), w.data(), count, out);
  // The inverse normal matrix of the final fit (the last round's, whose
  // theta this is): the cells' errors, and the binary candidates' costs.
  // Only the span's and the cells' columns are ever read.
  double inverse[kColumns * kColumns];
  chol.inverse_columns(kSpan, kCell0 + marker::kCells, inverse);
  const double span = theta[kSpan];
  out.white = theta[kWhite];
  out.black = theta[kWhite] - span;
  out.residual = scale;
  if (!(span > 8)) return out;
  // The residual variance the cells' errors and the ID's evidence are
  // measured against: the robust scale, not less than the pixels' rounding.
  const double var = std::max(scale * scale, 0.3);
  int rounded = 0, uncertain = 0, n_uncertain = 0;
  out.margin = 0.5;
  for (int bit = 0; bit < marker::kCells; ++bit) {
    const double x = theta[kCell0 + bit] / span;
    const double se = std::sqrt(std::max(0.0, inverse[(kCell0 + bit) * kColumns + kCell0 + bit]) * var) / span;
    out.darkness[bit] = x;
    out.error[bit] = se;
    const double m = std::abs(x - 0.5);
    out.margin = std::min(out.margin, m);
    if (x > 0.5) rounded |= 1 << bit;
    if (m < std::max(decide.sure_margin, decide.error_sigmas * se)) {
      uncertain |= 1 << bit;
      ++n_uncertain;
    }
  }
  out.ambiguous_cells = n_uncertain;
  out.ok = true;
  if (n_uncertain > decide.max_uncertain_cells) {
    out.id = -1;
    return out;
  }
  // The cells are black or white: every ID that agrees with the sure cells
  // is fitted with binary cells, and the best one is the read when its fit
  // beats every other ID's, the one-cell changes of it included, by
  // min_evidence residual variances (a log-likelihood ratio of half that).
  double best = 1e300, second = 1e300;
  int best_id = -1;
  // Where pixels fit no marker (a cable, a glint) the candidates are
  // compared by a truncated square of their residuals instead, at the full
  // fit's levels: pixels that fit no candidate then count the same for all.
  const bool contaminated = out.outliers > kContaminatedShare || scale > 2 * std::max(px.noise, 1.0);
  const double truncate = contaminated ? 5 * weigh : 1e18;
  auto cost_of = [&](int id) {
    if (!contaminated && !censor) return binary_cells_cost(theta, inverse, id);  // (glints are out of the fit)
    float th[kColumns];
    for (int p = 0; p < kColumns; ++p) th[p] = static_cast<float>(theta[p]);
    for (int b = 0; b < marker::kCells; ++b) th[kCell0 + b] = static_cast<float>((id >> b) & 1 ? span : 0.0);
    residuals(X.data(), v.data(), n, th, e.data());
    double cost = 0;
    for (size_t i = 0; i < count; ++i) {
      if (px.weight[i] <= 0) continue;
      // Clipped pixels cost only where the candidate puts them below the top.
      if (px.at_top[i] > 0 && (!white_clips || e[i] <= 0)) continue;
      cost += std::min(static_cast<double>(e[i]) * e[i], truncate * truncate);
    }
    return cost;
  };
  // What the pixels' noise does not explain is the model's misfit (edges a
  // little off, a blur not quite Gaussian); unlike noise it is the same
  // over a blur footprint, so a candidate gains as much from it as from
  // that many independent pixels: it counts that many times.
  const double noise_var = std::max(px.noise * px.noise, 1.0);
  const double misfit_var = std::max(0.0, scale * scale - noise_var);
  const double footprint = std::max(1.0, kMisfitFootprint * blur.sigma * blur.sigma);
  const double var_evidence = (contaminated ? weigh * weigh : var) + misfit_var * (footprint - 1);
  // (Candidates of the clipped, uncontaminated fit are compared at its
  // levels, by their plain squares.)
  // Every ID compared, with its cost (at most the 2^6 subsets plus six
  // one-cell changes), for the candidate list.
  std::pair<double, int> compared[(1 << marker::kCells) + marker::kCells];
  int num_compared = 0;
  auto consider = [&](int id) {
    const double cost = cost_of(id);
    compared[num_compared++] = {cost, id};
    if (cost < best) {
      second = best;
      best = cost;
      best_id = id;
    } else if (cost < second) {
      second = cost;
    }
  };
  // The uncertain cells' combinations (a subset enumeration of their mask).
  for (int sub = uncertain;; sub = (sub - 1) & uncertain) {
    consider((rounded & ~uncertain) | sub);
    if (sub == 0) break;
  }
  // One-cell changes of the sure cells of the best.
  const int base = best_id;
  for (int bit = 0; bit < marker::kCells; ++bit)
    if (!((uncertain >> bit) & 1)) consider(base ^ (1 << bit));
  out.evidence = (second - best) / var_evidence;
  out.id = out.evidence >= decide.min_evidence ? best_id : -1;
  // The closest candidates, for the frame's elimination of IDs other robots
  // hold (assign_ids_by_elimination), and the best of the rest. Each ID is
  // compared once: a one-cell change flips a sure cell, which no subset of
  // the uncertain ones does.
  const int listed = std::min(num_compared, BarcodeRead::kMaxCandidates + 1);
  std::sort(compared, compared + num_compared);  // (faster than a partial sort of ~70)
  out.num_candidates = std::min(listed, BarcodeRead::kMaxCandidates);
  for (int k = 0; k < out.num_candidates; ++k)
    out.candidates[k] = IdCandidate{compared[k].second, (compared[k].first - best) / var_evidence};
  if (listed > out.num_candidates) out.unlisted_behind = (compared[listed - 1].first - best) / var_evidence;
  return out;
}

}  // namespace decode
}  // namespace mrt
