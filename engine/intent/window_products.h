#pragma once

// Window log-likelihoods from block products, for the classifier's K = 4
// states: the same quantity as ForwardWindow at a fraction of its cost.
//
// With M_u = A · diag(b̃_u), a window [s, t] has
//   log P = m_s + Σ_{u=s+1..t} m_u + log((π ∘ b̃_s)ᵀ M_{s+1} ⋯ M_t 1).
// The trial's frames are cut into blocks of W frames (the window length;
// block 0 starts at frame 1, since M_0 is never used). Keeping, for every
// frame u, the product from its block's start to u (prefix) and from u to its
// block's end (suffix), any window of ≤ W frames is one suffix times one
// prefix: two 4 × 4 products per frame and a few dot products per window,
// instead of a W-step recursion per window. Products are renormalized by
// powers of two (exact), so they neither underflow nor round differently
// from one caller to the next: WindowClassifier and StreamingPredictor build
// them with these functions in the same order and agree bit for bit. Where a
// product vanishes (a window only an improbable path explains) the caller
// falls back to the log-space recursion, as ForwardWindow does.

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Core>

#include "engine/hmm/kernel_dispatch.h"
#include "engine/intent/products_avx2.h"
#include "engine/intent/window_forward.h"

namespace intentscope::intent {

/// A product of M matrices over consecutive frames: matrix · 2^exponent, and
/// the sum of the frames' shifts m_u.
struct BlockProduct {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Zero();
  int exponent = 0;
  double shift_sum = 0;
};

/// First frame of the block that contains frame u ≥ 1.
inline int BlockStart(int u, int w) { return u < w ? 1 : (u / w) * w; }
/// Last frame of the block that contains frame u.
inline int BlockEnd(int u, int w) { return (u / w + 1) * w - 1; }

namespace detail {

// The products' kernel: the AVX2 one wherever the HMM kernels use AVX2, so
// the classifier and the streaming predictor always share one.
inline bool UseAvx2() { return hmm::ActiveKernel() == hmm::Kernel::kAvx2Fma; }

inline void Renormalize(BlockProduct& p) {
  const double max = p.matrix.maxCoeff();
  if (!(max > 0) || !std::isfinite(max)) return;  // zero stays zero; −inf shifts carry the verdict
  // frexp's exponent and ldexp(1, −e) read and written as bits (the calls
  // cost more than the 4 × 4 product): the same e and the same power of two
  // for every normal max whose 2^−e is normal, frexp/ldexp otherwise.
  const auto biased = static_cast<int>((std::bit_cast<std::uint64_t>(max) >> 52) & 0x7FF);
  const int e = biased - 1022;  // max = m · 2^e with m in [0.5, 1)
  if (biased == 0 || e <= -1022 || e >= 1022) {
    int e2 = 0;
    std::frexp(max, &e2);
    p.matrix *= std::ldexp(1.0, -e2);
    p.exponent += e2;
    return;
  }
  p.matrix *= std::bit_cast<double>(static_cast<std::uint64_t>(1023 - e) << 52);
  p.exponent += e;
}

inline Eigen::Map<const Eigen::Vector4d> B4(const ScaledEmission& e) {
  return Eigen::Map<const Eigen::Vector4d>(e.b.data());
}

}  // namespace detail

/// prefix = M_u (the block's first frame).
inline void StartProduct(BlockProduct& p, const Eigen::Matrix4d& a, const ScaledEmission& e) {
  p.matrix = a * detail::B4(e).asDiagonal();
  p.exponent = 0;
  p.shift_sum = e.shift;
  detail::Renormalize(p);
}

/// prefix ← prefix · M_u.
inline void ExtendPrefix(BlockProduct& p, const Eigen::Matrix4d& a, const ScaledEmission& e) {
  if (detail::UseAvx2()) {
    avx2::PrefixStep(p.matrix.data(), a.data(), e.b.data(), p.matrix.data());
  } else {
    const Eigen::Matrix4d pa = p.matrix * a;
    p.matrix = pa * detail::B4(e).asDiagonal();
  }
  p.shift_sum += e.shift;
  detail::Renormalize(p);
}

/// suffix ← M_u · next (next is the suffix from u + 1).
inline void ExtendSuffix(BlockProduct& s, const BlockProduct& next, const Eigen::Matrix4d& a, const ScaledEmission& e) {
  if (detail::UseAvx2()) {
    avx2::SuffixStep(a.data(), e.b.data(), next.matrix.data(), s.matrix.data());
  } else {
    const Eigen::Matrix4d scaled = detail::B4(e).asDiagonal() * next.matrix;
    s.matrix = a * scaled;
  }
  s.exponent = next.exponent;
  s.shift_sum = e.shift + next.shift_sum;
  detail::Renormalize(s);
}

/// The prefix product at frame u ≥ 1, `p` holding the one at u − 1 (not read
/// when u starts a block). Every caller builds prefixes with this, so they
/// agree bit for bit.
inline void AdvancePrefix(BlockProduct& p, int u, int w, const Eigen::Matrix4d& a, const ScaledEmission& e) {
  if (u == BlockStart(u, w)) {
    StartProduct(p, a, e);
  } else {
    ExtendPrefix(p, a, e);
  }
}

/// The suffix products of the block that ends at frame `end`, from `end` down
/// to `low` ≥ its start; suffix(u) returns frame u's BlockProduct&, emission(u)
/// its const ScaledEmission&.
template <typename SuffixAt, typename EmissionAt>
void BuildSuffixes(int end, int low, const Eigen::Matrix4d& a, SuffixAt&& suffix, EmissionAt&& emission) {
  StartProduct(suffix(end), a, emission(end));
  for (int u = end - 1; u >= low; --u) ExtendSuffix(suffix(u), suffix(u + 1), a, emission(u));
}

/// The products a window needs: which of the suffix of a = s + 1 and the
/// prefix of t, or none when the window is a single frame.
struct WindowSplit {
  bool suffix = false;  ///< uses the suffix product at frame s + 1
  bool prefix = false;  ///< uses the prefix product at frame t
  bool valid = true;    ///< false: longer than a block allows (use ForwardWindow)
};

inline WindowSplit SplitWindow(int s, int t, int w) {
  const int a = s + 1;  // the products cover frames a..t
  if (a > t) return {false, false, true};
  const int ka = a / w, kb = t / w;
  if (ka == kb) {  // within one block: a prefix (from its start) or a suffix (to its end)
    if (a == BlockStart(a, w)) return {false, true, true};
    if (t == BlockEnd(t, w)) return {true, false, true};
    return {false, false, false};
  }
  if (kb == ka + 1) return {true, true, true};  // a suffix of a's block times a prefix of t's
  return {false, false, false};
}

/// log P(window [s, t]) from the start distribution, the emission of frame s
/// and the products SplitWindow asked for (null where not used). Returns NaN
/// where the scaled value vanishes — the caller's cue for the log-space
/// fallback — and −inf for a window with an impossible frame.
inline double WindowFromProducts(const Eigen::Ref<const Eigen::VectorXd>& start, const ScaledEmission& first,
                                 const BlockProduct* suffix, const BlockProduct* prefix) {
  constexpr double kNegInf = -std::numeric_limits<double>::infinity();
  double shifts = first.shift;
  int exponent = 0;
  Eigen::Vector4d y = Eigen::Vector4d::Ones();
  if (prefix) {
    y = prefix->matrix.rowwise().sum();
    shifts += prefix->shift_sum;
    exponent += prefix->exponent;
  }
  if (suffix) {
    y = (suffix->matrix * y).eval();
    shifts += suffix->shift_sum;
    exponent += suffix->exponent;
  }
  if (!std::isfinite(shifts)) return kNegInf;
  const double x = (Eigen::Map<const Eigen::Vector4d>(start.data()).cwiseProduct(detail::B4(first))).dot(y);
  if (!(x > 0)) return std::numeric_limits<double>::quiet_NaN();
  return shifts + (std::log(x) + exponent * 0.69314718055994530942);
}

/// The window [s, t]'s log-likelihood from its products, or from the
/// log-space recursion where they vanish. `emission(u)` returns frame u's
/// `const ScaledEmission&` (trial frame index).
template <typename EmissionAt>
double WindowLogLikelihood(const Eigen::Ref<const Eigen::VectorXd>& start,
                           const Eigen::Ref<const Eigen::MatrixXd>& transmat, int s, int t, const BlockProduct* suffix,
                           const BlockProduct* prefix, EmissionAt&& emission) {
  const double ll = WindowFromProducts(start, emission(s), suffix, prefix);
  if (!std::isnan(ll)) return ll;
  return ForwardWindowLogSpace(start, transmat, t - s + 1,
                               [&](int u) -> const ScaledEmission& { return emission(s + u); });
}

}  // namespace intentscope::intent
