#pragma once
// The loops of the fused greedy path (policy/fused_rdhnet.h): plain float arrays, no LibTorch. On
// x86-64 each is compiled twice, for AVX2 + FMA and for the baseline ISA, and the loader picks the
// one the CPU runs (GCC's target_clones), so the binary still runs on any x86-64 or ARM board.

namespace rdh::policy::kernels {

// Columns of every matrix the kernels read are padded to a multiple of this.
constexpr int kLanes = 16;
constexpr int PaddedColumns(int cols) { return (cols + kLanes - 1) / kLanes * kLanes; }

// y[r][c] += sum_i x[r][i] * p[i][c] for r < rows, c < cols; x is [rows, n] row-major, p is
// [n, cols] row-major, y is [rows, cols]; cols a multiple of kLanes.
void AccumulateProduct(const float* x, int rows, int n, const float* p, int cols, float* y);

// One entity's contribution to a class's pair-embedding sum: h = leaky_relu(b + f W) (W given
// as [d, hidden], the transpose of torch's Linear weight), then outer[i][q] += scale * f1[i] *
// h1[q] for the affine vectors f1 = [f, 1] and h1 = [h, 1]; outer is [d + 1, hidden + 1].
// `h` is scratch of hidden floats.
void AddPairEmbedding(const float* f, int d, const float* w_t, const float* b, int hidden,
                      float slope, float scale, float* h, float* outer);

// For one reference and S candidates: q[s] += weight * (b2 + sum_o w2[o] * relu(base[o] +
// w_norm[o] * norm[s] + w_sin[o] * sin[s] + w_cos[o] * cos[s])) over o < hidden.
void AddHeadScores(const float* base, const float* w_norm, const float* w_sin, const float* w_cos,
                   const float* w2, float b2, int hidden, const float* norm, const float* sin,
                   const float* cos, int samples, float weight, float* q);

// The MLP's layers over S candidates stored feature-major (x[j][s]: unit j of candidate s, rows
// of `cols` floats, cols a multiple of kLanes), so every loop runs along the candidates.
// First layer: y[j][s] = relu(base[j] + w0[j] * a0[s] + w1[j] * a1[s]) for j < units.
void ActionLayerRelu(const float* base, const float* w0, const float* w1, int units,
                     const float* a0, const float* a1, int cols, float* y);
// A hidden layer: y[o][s] = relu(b[o] + sum_i w[o][i] * x[i][s]); w is [out, in] row-major.
void DenseLayerRelu(const float* w, const float* b, int out, int in, const float* x, int cols,
                    float* y);
// The output unit: q[s] = b + sum_i w[i] * x[i][s] over i < in.
void OutputUnit(const float* w, float b, int in, const float* x, int cols, float* q);

// x[i] = tanh(x[i]) for i < n, within 2 float ulps of std::tanh (a polynomial below |x| 0.625,
// 1 - 2 / (exp(2|x|) + 1) above, the exponential by range reduction and a polynomial), in a
// loop that vectorises where libm's scalar tanhf does not.
void TanhInPlace(float* x, int n);

}  // namespace rdh::policy::kernels
