// Z (+)= W · X for a weight matrix W and the few columns X of one training step.
//
// BPTT multiplies the same 4H × H weights by 12 or 13 columns at every step of a sequence.
// Eigen's general product copies ("packs") W into a cache-friendly panel on every call, which
// at so few columns took 28 % of the embedded preset's training time (perf, round 2 of a
// self-supervised run). This product reads W where it lies, in tiles of two vector registers
// of rows by six columns: the embedded preset's training runs about 1.4 times as fast
// (turner-bench-nn-training, 2 × 128, mini-batches of 25).
//
// It gives the same bits as Eigen's product: every element is summed over the inner index in
// order, starting from zero, with Eigen's own multiply-add of packets (fused where Eigen fuses),
// in Eigen's blocks of the inner dimension, and each block's sum added to the destination as
// Eigen adds it; where Eigen's one-packet tile pairs its sums (even and odd inner indices),
// so does this one. Shapes where Eigen takes another path (a single column: a matrix-vector
// product; rows not a multiple of the packet size; tiny products) are left to Eigen.
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace turner::nn_host {
namespace weight_product_detail {

template <typename S>
using Packet = typename Eigen::internal::packet_traits<S>::type;

template <typename S>
inline constexpr Eigen::Index kPacket = Eigen::internal::unpacket_traits<Packet<S>>::size;

// Rows [i0, i0 + R·packet) × columns [j0, j0 + C) over inner indices [k0, k1), each element
// summed in order; with EvenOdd (one packet of rows, four columns) as Eigen's one-packet tile
// sums: the even and the odd inner indices of each run of eight apart, the two added at the
// end of the runs, the indices after the last run in order.
template <typename S, int R, int C, bool EvenOdd = false>
inline void tile(const S* w, Eigen::Index ldw, Eigen::Index k0, Eigen::Index k1, const S* x, Eigen::Index ldx, S* z,
                 Eigen::Index ldz, Eigen::Index i0, Eigen::Index j0, bool add) {
  namespace ei = Eigen::internal;
  using P = Packet<S>;
  constexpr Eigen::Index n = kPacket<S>;
  P acc[R][C];
  for (int r = 0; r < R; ++r) {
    for (int c = 0; c < C; ++c) acc[r][c] = ei::pset1<P>(S(0));
  }
  auto step = [&](Eigen::Index k, P(&into)[R][C]) {
    P a[R];
    for (int r = 0; r < R; ++r) a[r] = ei::ploadu<P>(w + k * ldw + i0 + r * n);
    for (int c = 0; c < C; ++c) {
      const P b = ei::pset1<P>(x[(j0 + c) * ldx + k]);
      for (int r = 0; r < R; ++r) into[r][c] = ei::pmadd(a[r], b, into[r][c]);
    }
  };
  Eigen::Index k = k0;
  if constexpr (EvenOdd) {
    static_assert(R == 1 && C == 4);
    P odd[R][C];
    for (int c = 0; c < C; ++c) odd[0][c] = ei::pset1<P>(S(0));
    for (const Eigen::Index runs = k0 + ((k1 - k0) & ~Eigen::Index(7)); k < runs; k += 2) {
      step(k, acc);
      step(k + 1, odd);
    }
    for (int c = 0; c < C; ++c) acc[0][c] = ei::padd(acc[0][c], odd[0][c]);
  }
  for (; k < k1; ++k) step(k, acc);
  for (int c = 0; c < C; ++c) {
    for (int r = 0; r < R; ++r) {
      S* out = z + (j0 + c) * ldz + i0 + r * n;
      // Added to zero when assigning, as Eigen does (so that −0 comes out as +0 alike).
      ei::pstoreu(out, ei::padd(add ? ei::ploadu<P>(out) : ei::pset1<P>(S(0)), acc[r][c]));
    }
  }
}

// All columns of the rows [i0, i0 + R·packet): six at a time (two packets by six columns keep
// twelve sums in registers, as fast as it measured), or as Eigen's one-packet tile.
template <typename S, int R, bool EigenOnePacket = false>
inline void row_tiles(const S* w, Eigen::Index ldw, Eigen::Index k0, Eigen::Index k1, const S* x, Eigen::Index ldx,
                      Eigen::Index cols, S* z, Eigen::Index ldz, Eigen::Index i0, bool add) {
  Eigen::Index j = 0;
  if constexpr (EigenOnePacket) {
    for (; j + 4 <= cols; j += 4) tile<S, 1, 4, true>(w, ldw, k0, k1, x, ldx, z, ldz, i0, j, add);
    for (; j < cols; ++j) tile<S, 1, 1>(w, ldw, k0, k1, x, ldx, z, ldz, i0, j, add);
    return;
  }
  for (; j + 6 <= cols; j += 6) tile<S, R, 6>(w, ldw, k0, k1, x, ldx, z, ldz, i0, j, add);
  // The last columns in one tile (the active columns of a step shrink as sequences end).
  switch (cols - j) {
    case 5: tile<S, R, 5>(w, ldw, k0, k1, x, ldx, z, ldz, i0, j, add); break;
    case 4: tile<S, R, 4>(w, ldw, k0, k1, x, ldx, z, ldz, i0, j, add); break;
    case 3: tile<S, R, 3>(w, ldw, k0, k1, x, ldx, z, ldz, i0, j, add); break;
    case 2: tile<S, R, 2>(w, ldw, k0, k1, x, ldx, z, ldz, i0, j, add); break;
    case 1: tile<S, R, 1>(w, ldw, k0, k1, x, ldx, z, ldz, i0, j, add); break;
    default: break;
  }
}

// z = w · x (accumulate = false) or z += w · x, w given as the column-major array `wp`
// (leading dimension ldw) holding it; `eigen(accumulate)` computes the same with Eigen's own
// product, for the shapes Eigen treats otherwise. x and z column-major with unit inner
// stride (matrices, maps and column blocks of them); z must not overlap w or x.
template <typename S, typename X, typename Z, typename Eigen_product>
void tiled_product(const S* wp, Eigen::Index ldw, Eigen::Index rows, Eigen::Index depth, const X& x, Z&& z,
                   bool accumulate, const Eigen_product& eigen) {
  constexpr Eigen::Index n = kPacket<S>;
  const Eigen::Index cols = x.cols();
  // A single column is a matrix-vector product for Eigen, a tiny product a coefficient-wise
  // one (Eigen's threshold of 20); rows not in whole packets end in Eigen's scalar tiles.
  if (cols < 2 || rows % n != 0 || depth + rows + cols < 20) {
    eigen(accumulate);
    return;
  }
  // The blocks Eigen's product would use for this shape.
  Eigen::Index kc = depth, mc = rows, nc = cols;
  Eigen::internal::computeProductBlockingSizes<S, S, 1, Eigen::Index>(kc, mc, nc, Eigen::Index(1));
  using Traits = Eigen::internal::gebp_traits<S, S>;
  if (mc % n != 0 || Traits::LhsProgress != n || Traits::nr != 4) {
    eigen(accumulate);
    return;
  }
  const S* xp = x.data();
  S* zp = z.data();
  const Eigen::Index ldx = x.outerStride(), ldz = z.outerStride();
  for (Eigen::Index k0 = 0; k0 < depth; k0 += kc) {
    const Eigen::Index k1 = std::min(depth, k0 + kc);
    const bool add = accumulate || k0 > 0;
    // Rows in Eigen's blocks of mc. Eigen cuts each into tiles of three packets (where its
    // multiply-add is one instruction), then two, then one; only its one-packet tiles sum in
    // another order.
    for (Eigen::Index i0 = 0; i0 < rows; i0 += mc) {
      const Eigen::Index m = std::min(rows, i0 + mc) - i0;
      constexpr Eigen::Index tile_packets = Traits::mr / n;
      const Eigen::Index three = tile_packets >= 3 ? m / (3 * n) * (3 * n) : 0;
      const Eigen::Index two = tile_packets >= 2 ? three + (m - three) / (2 * n) * (2 * n) : 0;
      Eigen::Index i = i0;
      for (; i + 2 * n <= i0 + two; i += 2 * n) row_tiles<S, 2>(wp, ldw, k0, k1, xp, ldx, cols, zp, ldz, i, add);
      if (i < i0 + two) row_tiles<S, 1>(wp, ldw, k0, k1, xp, ldx, cols, zp, ldz, i, add);
      for (i = i0 + two; i < i0 + m; i += n) row_tiles<S, 1, true>(wp, ldw, k0, k1, xp, ldx, cols, zp, ldz, i, add);
    }
  }
}

}  // namespace weight_product_detail

// z = w · x, or z += w · x when accumulate; w column-major (a matrix or a map of one).
template <typename W, typename X, typename Z>
void weight_product(const W& w, const X& x, Z&& z, bool accumulate) {
  weight_product_detail::tiled_product(w.data(), w.outerStride(), w.rows(), w.cols(), x, z, accumulate, [&](bool add) {
    if (add) {
      z.noalias() += w * x;
    } else {
      z.noalias() = w * x;
    }
  });
}

// z = wᵀ · x, or z += wᵀ · x, read from `wt`, a column-major copy of wᵀ; the same bits as
// Eigen's product of w.transpose().
template <typename W, typename WT, typename X, typename Z>
void transposed_weight_product(const W& w, const WT& wt, const X& x, Z&& z, bool accumulate) {
  weight_product_detail::tiled_product(wt.data(), wt.outerStride(), wt.rows(), wt.cols(), x, z, accumulate,
                                       [&](bool add) {
                                         if (add) {
                                           z.noalias() += w.transpose() * x;
                                         } else {
                                           z.noalias() = w.transpose() * x;
                                         }
                                       });
}

}  // namespace turner::nn_host
