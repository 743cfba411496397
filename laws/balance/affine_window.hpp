// AffineWindow<S, W>: the composition of the last W affine maps pushed, x -> e x + g, kept
// with a worst-case constant number of operations per push and per query (no amortised
// flip), for the preview filter's backward sweep (laws/balance/preview_filter.hpp).
//
// Problem. Maps a_1, a_2, ... arrive one per tick; the query is the ordered composition of
// the last W of them, A = a_{k-W+1} o ... o a_k (oldest outermost: the oldest interval is
// the one nearest "now" in the backward sweep y_near = e y_far + g). Composition is
// associative but not commutative, and an affine map with e = exp(-h/Tc) < 1 has an inverse
// whose gain 1/e^W (e^{16} for a 16 Tc window) would amplify rounding: "subtract on
// evict" is not an option, so this is sliding-window aggregation without inverses.
//
// Scheme. Tangwongsan, Hirzel and Schneider (DEBS 2017, "Low-latency sliding-window
// aggregation in worst-case constant time") de-amortise the two-stack algorithm for windows
// of any size (DABA). Here the window size is fixed, which allows a simpler scheme with the
// same worst-case bound: cut the stream into blocks of B = floor(W/2) maps. While block b
// fills, the last W maps are
//     (a suffix of block b-2) o (all of block b-1) o (the prefix of block b pushed so far)
// (i + 1 maps of block b after its (i+1)-th push, B of block b-1 and W - B - i - 1 in
// [0, B] of block b-2), so a query is   S_{b-2}[i + 1 - (W - 2B)] o F_{b-1} o P_b   with
// P_b the running prefix (one composition per push), F_{b-1} = P_{b-1} at the block's end,
// and S_{b-2}[j] the suffix compositions of block b-2. Those suffixes are computed in the
// background while block b-1 is filled: push i of a block computes suffix B-1-i of the
// previous block from its element (2i + 1 pushes back) and the suffix after it, so all B
// suffixes are ready when the block after that starts. Per push: 2 compositions and a
// slot swap at block ends; per query: 2 compositions (or 3 map applications to a value).
// Every aggregate is recomputed from the raw maps within 2 blocks, so rounding does not
// accumulate over time: the error is that of composing at most W maps in a fixed order,
// whatever the number of ticks.
//
// Before W maps have been pushed the missing older maps count as the identity. The raw
// maps are not stored here: push() reads the one it needs (d pushes back, d <= W - 1) from
// the caller's own ring through a callable, so memory is 2 (B + 1) maps.
#pragma once

#include <array>
#include <cstddef>

namespace monopod::laws {

// x -> e x + g.
template <class S>
struct AffineMap {
  S e = S(1), g = S(0);
  [[nodiscard]] S operator()(const S& x) const noexcept { return e * x + g; }
};
// (near o far)(x) = near(far(x)).
template <class S>
[[nodiscard]] inline AffineMap<S> compose(const AffineMap<S>& near, const AffineMap<S>& far) noexcept {
  return {near.e * far.e, near.e * far.g + near.g};
}

template <class S, int W>
struct AffineWindow {
  static_assert(W >= 2, "monopod: AffineWindow needs a window of at least 2 maps");
  static constexpr int window = W;
  static constexpr int block = W / 2;          // B
  static constexpr int odd = W - 2 * block;    // 0 or 1

  using map = AffineMap<S>;
  std::array<std::array<map, block + 1>, 2> suffix{};  // [done]: block b-2, complete; [1 - done]: block b-1, in progress
  map full{};    // F_{b-1}
  map prefix{};  // P_b
  int filled = block;  // maps of block b pushed so far (block: the next push starts a block)
  int done = 0;

  // raw_back(d): the map pushed d pushes before x (d >= 1; return the identity for maps
  // that were never pushed).
  template <class RawBack>
  void push(const map& x, RawBack&& raw_back) noexcept {
    if (filled == block) {  // block b complete: b -> b-1, b-1 -> b-2 (its suffixes are ready)
      full = prefix;
      prefix = map{};
      filled = 0;
      done = 1 - done;
    }
    const int i = filled++;
    prefix = compose(prefix, x);
    auto& building = suffix[static_cast<std::size_t>(1 - done)];
    const auto j = static_cast<std::size_t>(block - 1 - i);
    building[j] = compose(map(raw_back(2 * i + 1)), building[j + 1]);
  }

  // The composition of the last W maps.
  [[nodiscard]] map aggregate() const noexcept { return compose(compose(oldest(), full), prefix); }
  // The same applied to x (3 multiply-adds, no composition).
  [[nodiscard]] S apply(const S& x) const noexcept { return oldest()(full(prefix(x))); }

 private:
  [[nodiscard]] const map& oldest() const noexcept {
    // `filled` maps of block b are in the window; at a block's end (filled == block) the
    // next push rolls over first, so queries see filled in [1, block] after any push.
    const int start = filled - odd;  // suffix index into block b-2: i + 1 - (W - 2B)
    return suffix[static_cast<std::size_t>(done)][static_cast<std::size_t>(start < 0 ? 0 : start)];
  }
};

}  // namespace monopod::laws
