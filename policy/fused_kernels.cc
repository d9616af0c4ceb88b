#include "policy/fused_kernels.h"

#include <algorithm>
#include <bit>
#include <cmath>

// target_clones needs the loader's IFUNC support (glibc on x86-64); elsewhere one generic build.
#if defined(__x86_64__) && defined(__GLIBC__)
#define RDH_KERNEL __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define RDH_KERNEL
#endif

namespace rdh::policy::kernels {

RDH_KERNEL void AccumulateProduct(const float* __restrict x, int rows, int n,
                                  const float* __restrict p, int cols, float* __restrict y) {
  // Blocks of 4 rows x kLanes columns keep 8 vector accumulators in registers. Every block of
  // rows runs over the same kChunk rows of p before the next chunk, so p (up to ~0.5 MB, more
  // than this machine's L2 per core) is read from memory once per call, not once per block.
  constexpr int kChunk = 128;  // rows of p: 8 KB of a kLanes-column strip, in L1
  for (int c0 = 0; c0 < cols; c0 += kLanes) {
    for (int i0 = 0; i0 < n; i0 += kChunk) {
      const int i1 = std::min(n, i0 + kChunk);
      int r = 0;
      for (; r + 4 <= rows; r += 4) {
        float* y0 = y + static_cast<long>(r) * cols + c0;
        float a0[kLanes], a1[kLanes], a2[kLanes], a3[kLanes];
        for (int c = 0; c < kLanes; ++c) {
          a0[c] = y0[c];
          a1[c] = y0[cols + c];
          a2[c] = y0[2 * cols + c];
          a3[c] = y0[3 * cols + c];
        }
        const float* x0 = x + static_cast<long>(r) * n;
        const float *x1 = x0 + n, *x2 = x1 + n, *x3 = x2 + n;
        for (int i = i0; i < i1; ++i) {
          const float* pr = p + static_cast<long>(i) * cols + c0;
          const float v0 = x0[i], v1 = x1[i], v2 = x2[i], v3 = x3[i];
          for (int c = 0; c < kLanes; ++c) {
            a0[c] += v0 * pr[c];
            a1[c] += v1 * pr[c];
            a2[c] += v2 * pr[c];
            a3[c] += v3 * pr[c];
          }
        }
        for (int c = 0; c < kLanes; ++c) {
          y0[c] = a0[c];
          y0[cols + c] = a1[c];
          y0[2 * cols + c] = a2[c];
          y0[3 * cols + c] = a3[c];
        }
      }
      for (; r < rows; ++r) {
        // One row: four partial sums over i, so the multiply-adds do not wait on each other.
        float a0[kLanes] = {}, a1[kLanes] = {}, a2[kLanes] = {}, a3[kLanes] = {};
        const float* xr = x + static_cast<long>(r) * n;
        int i = i0;
        for (; i + 4 <= i1; i += 4) {
          const float* p0 = p + static_cast<long>(i) * cols + c0;
          const float v0 = xr[i], v1 = xr[i + 1], v2 = xr[i + 2], v3 = xr[i + 3];
          for (int c = 0; c < kLanes; ++c) {
            a0[c] += v0 * p0[c];
            a1[c] += v1 * p0[cols + c];
            a2[c] += v2 * p0[2 * cols + c];
            a3[c] += v3 * p0[3 * cols + c];
          }
        }
        for (; i < i1; ++i) {
          const float* pr = p + static_cast<long>(i) * cols + c0;
          for (int c = 0; c < kLanes; ++c) a0[c] += xr[i] * pr[c];
        }
        float* yr = y + static_cast<long>(r) * cols + c0;
        for (int c = 0; c < kLanes; ++c) yr[c] += (a0[c] + a1[c]) + (a2[c] + a3[c]);
      }
    }
  }
}

RDH_KERNEL void AddPairEmbedding(const float* __restrict f, int d, const float* __restrict w_t,
                                 const float* __restrict b, int hidden, float slope, float scale,
                                 float* __restrict h, float* __restrict outer) {
  for (int q = 0; q < hidden; ++q) h[q] = b[q];
  for (int i = 0; i < d; ++i) {
    const float v = f[i];
    const float* w = w_t + static_cast<long>(i) * hidden;
    for (int q = 0; q < hidden; ++q) h[q] += v * w[q];
  }
  for (int q = 0; q < hidden; ++q) h[q] = h[q] > 0 ? h[q] : h[q] * slope;
  const int stride = hidden + 1;
  for (int i = 0; i <= d; ++i) {
    const float v = scale * (i < d ? f[i] : 1.0f);
    float* row = outer + static_cast<long>(i) * stride;
    for (int q = 0; q < hidden; ++q) row[q] += v * h[q];
    row[hidden] += v;
  }
}

RDH_KERNEL void AddHeadScores(const float* __restrict base, const float* __restrict w_norm,
                              const float* __restrict w_sin, const float* __restrict w_cos,
                              const float* __restrict w2, float b2, int hidden,
                              const float* __restrict norm, const float* __restrict sin,
                              const float* __restrict cos, int samples, float weight,
                              float* __restrict q) {
  // Vectorised over the candidates (no horizontal sums): acc[s] += w2[o] * relu(...) per unit o.
  constexpr int kMaxSamples = 256;
  float acc[kMaxSamples];
  for (int s0 = 0; s0 < samples; s0 += kMaxSamples) {
    const int n = std::min(kMaxSamples, samples - s0);
    for (int s = 0; s < n; ++s) acc[s] = b2;
    for (int o = 0; o < hidden; ++o) {
      const float c0 = base[o], cn = w_norm[o], cs = w_sin[o], cc = w_cos[o], out = w2[o];
      for (int s = 0; s < n; ++s) {
        const float z = c0 + cn * norm[s0 + s] + cs * sin[s0 + s] + cc * cos[s0 + s];
        acc[s] += out * (z > 0 ? z : 0.0f);
      }
    }
    for (int s = 0; s < n; ++s) q[s0 + s] += weight * acc[s];
  }
}

RDH_KERNEL void ActionLayerRelu(const float* __restrict base, const float* __restrict w0,
                                const float* __restrict w1, int units, const float* __restrict a0,
                                const float* __restrict a1, int cols, float* __restrict y) {
  for (int j = 0; j < units; ++j) {
    const float c = base[j], u = w0[j], v = w1[j];
    float* row = y + static_cast<long>(j) * cols;
    for (int s = 0; s < cols; ++s) {
      const float z = c + u * a0[s] + v * a1[s];
      row[s] = z > 0 ? z : 0.0f;
    }
  }
}

namespace {

// These helpers are inlined into each clone of DenseLayerRelu and never cross a call boundary,
// so GCC's note that a 32-byte vector return changes the baseline ABI does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

// Eight floats as one vector (GCC's vector extension: one AVX register in the x86-64-v3 clone,
// two SSE registers in the baseline one). Explicit vectors keep the accumulators of
// DenseLayerRelu in registers, where arrays of floats were spilled to the stack.
typedef float V8 __attribute__((vector_size(32)));
inline V8 Load8(const float* p) {
  V8 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline void StoreRelu8(float* p, V8 v) {
  const V8 zero = {};
  v = v > zero ? v : zero;
  __builtin_memcpy(p, &v, sizeof v);
}

}  // namespace

RDH_KERNEL void DenseLayerRelu(const float* __restrict w, const float* __restrict b, int out,
                               int in, const float* __restrict x, int cols, float* __restrict y) {
  static_assert(kLanes == 16, "two V8 per block of candidates");
  // Blocks of 4 units x 16 candidates: 8 vector accumulators, one row of x (two loads) per input
  // unit and the four units' weights broadcast.
  for (int s0 = 0; s0 < cols; s0 += kLanes) {
    int o = 0;
    for (; o + 4 <= out; o += 4) {
      const float* w0 = w + static_cast<long>(o) * in;
      const float *w1 = w0 + in, *w2 = w1 + in, *w3 = w2 + in;
      V8 a0 = {}, b0 = {}, a1 = {}, b1 = {}, a2 = {}, b2 = {}, a3 = {}, b3 = {};
      a0 += b[o], b0 += b[o];
      a1 += b[o + 1], b1 += b[o + 1];
      a2 += b[o + 2], b2 += b[o + 2];
      a3 += b[o + 3], b3 += b[o + 3];
      for (int i = 0; i < in; ++i) {
        const float* xr = x + static_cast<long>(i) * cols + s0;
        const V8 lo = Load8(xr), hi = Load8(xr + 8);
        a0 += w0[i] * lo, b0 += w0[i] * hi;
        a1 += w1[i] * lo, b1 += w1[i] * hi;
        a2 += w2[i] * lo, b2 += w2[i] * hi;
        a3 += w3[i] * lo, b3 += w3[i] * hi;
      }
      float* y0 = y + static_cast<long>(o) * cols + s0;
      StoreRelu8(y0, a0), StoreRelu8(y0 + 8, b0);
      StoreRelu8(y0 + cols, a1), StoreRelu8(y0 + cols + 8, b1);
      StoreRelu8(y0 + 2 * cols, a2), StoreRelu8(y0 + 2 * cols + 8, b2);
      StoreRelu8(y0 + 3 * cols, a3), StoreRelu8(y0 + 3 * cols + 8, b3);
    }
    for (; o < out; ++o) {
      const float* wr = w + static_cast<long>(o) * in;
      V8 a0 = {}, b0 = {};
      a0 += b[o], b0 += b[o];
      for (int i = 0; i < in; ++i) {
        const float* xr = x + static_cast<long>(i) * cols + s0;
        a0 += wr[i] * Load8(xr), b0 += wr[i] * Load8(xr + 8);
      }
      float* yr = y + static_cast<long>(o) * cols + s0;
      StoreRelu8(yr, a0), StoreRelu8(yr + 8, b0);
    }
  }
}

#pragma GCC diagnostic pop

RDH_KERNEL void OutputUnit(const float* __restrict w, float b, int in, const float* __restrict x,
                           int cols, float* __restrict q) {
  for (int s = 0; s < cols; ++s) q[s] = b;
  for (int i = 0; i < in; ++i) {
    const float v = w[i];
    const float* xr = x + static_cast<long>(i) * cols;
    for (int s = 0; s < cols; ++s) q[s] += v * xr[s];
  }
}

RDH_KERNEL void TanhInPlace(float* __restrict x, int n) {
  for (int i = 0; i < n; ++i) {
    const float v = x[i];
    const float a = std::min(std::fabs(v), 10.0f);  // tanh(10) rounds to 1 in float
    // Small |x|: x + x^3 P(x^2).
    const float s = v * v;
    const float small =
        ((((-5.70498872745e-3f * s + 2.06390887954e-2f) * s - 5.37397155531e-2f) * s +
          1.33314422036e-1f) *
             s -
         3.33332819422e-1f) *
            s * v +
        v;
    // exp(t), t = 2|x| in [0, 20]: t = k ln 2 + r, |r| <= ln 2 / 2, exp(r) by a polynomial,
    // 2^k from its exponent bits.
    const float t = a + a;
    const int k = static_cast<int>(t * 1.44269504089f + 0.5f);
    const float kf = static_cast<float>(k);
    const float r = (t - kf * 0.693359375f) + kf * 2.12194440e-4f;
    const float e = (((((1.9875691500e-4f * r + 1.3981999507e-3f) * r + 8.3334519073e-3f) * r +
                       4.1665795894e-2f) *
                          r +
                      1.6666665459e-1f) *
                         r +
                     5.0000001201e-1f) *
                        r * r +
                    r + 1.0f;
    const float big = 1.0f - 2.0f / (e * std::bit_cast<float>((k + 127) << 23) + 1.0f);
    x[i] = a < 0.625f ? small : (v < 0 ? -big : big);
  }
}

}  // namespace rdh::policy::kernels
