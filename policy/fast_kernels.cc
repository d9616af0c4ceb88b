#include "policy/fast_kernels.h"

#include <algorithm>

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

}  // namespace rdh::policy::kernels
