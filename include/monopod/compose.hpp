// Series composition of blocks: a | b | c.
//
// A Chain<Bs...> is flat (a fold over an index sequence, never nested): `chain | block`
// appends. It evaluates every block on one shared bus, in an order sorted at compile time
// from the blocks' read/write table: first the blocks without direct feedthrough (their
// outputs come from state), then the others, each after the blocks whose outputs it reads
// (a topological sort; a chain written in that order is evaluated as written). So
// `use | source` computes what `source | use` does.
// The checks at the join, each one static_assert with a one-line message:
//   - size mismatch: two blocks give one tag different sizes;
//   - algebraic loop: a cycle of direct-feedthrough blocks, each reading the next one's
//     output (close such feedback through UnitDelay or a stateful block);
//   - duplicate output: two blocks write the same signal;
//   - scalar mismatch: blocks use different scalar types.
// A signal that nothing in the chain produces is an external input; the closed-loop runner
// checks that the plant provides it ("missing signal", naming the block that reads it).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include <monopod/block.hpp>
#include <monopod/type_list.hpp>

namespace monopod {

namespace check {
template <class Reader, class Sig, class Producer>
struct no_algebraic_loop {
  static constexpr bool value = false;
};
template <class First, class Second, class Sig>
struct single_producer {
  static constexpr bool value = false;
};
template <class Block, class Scalar, class ChainScalar>
struct scalars_agree {
  static constexpr bool value = false;
};
}  // namespace check

namespace detail {
// Checks one input Sig of block Reader against the chain's producers: the sizes agree.
// (Order is not checked here: the chain evaluates producers first, see evaluation_graph.)
template <class Reader, class Sig, class... Bs>
constexpr bool check_input() {
  constexpr int j = producer_of<typename Sig::tag, Bs...>();
  if constexpr (j >= 0) {
    using Producer = std::tuple_element_t<static_cast<std::size_t>(j), std::tuple<Bs...>>;
    using Produced = typename signal_with_tag<typename Sig::tag, typename Producer::outputs>::type;
    static_assert(Produced::size == Sig::size || check::signal_sizes_agree<Reader, Sig, Produced>::value,
                  "monopod: size mismatch: a block's port and the signal it connects to differ in size");
    return Produced::size == Sig::size;
  } else {
    return true;
  }
}

template <class Reader, class... Bs, class... Ins>
constexpr bool check_block_inputs(signals<Ins...>) {
  return (check_input<Reader, Ins, Bs...>() && ...);
}

// Outputs of block K must not be written by any earlier block.
template <int K, class Writer, class Sig, class... Bs>
constexpr bool check_output() {
  constexpr int j = producer_of<typename Sig::tag, Bs...>();
  using First = std::tuple_element_t<static_cast<std::size_t>(j), std::tuple<Bs...>>;
  static_assert(j == K || check::single_producer<First, Writer, Sig>::value,
                "monopod: duplicate output: two blocks of a chain write the same signal");
  return j == K;
}
template <int K, class Writer, class... Bs, class... Outs>
constexpr bool check_block_outputs(signals<Outs...>) {
  return (check_output<K, Writer, Outs, Bs...>() && ...);
}

template <class... Bs, std::size_t... K>
constexpr bool check_chain(std::index_sequence<K...>) {
  return ((check_block_inputs<Bs, Bs...>(typename Bs::inputs{}) &&
           check_block_inputs<Bs, Bs...>(typename optional_inputs_of<Bs>::type{}) &&
           check_block_outputs<static_cast<int>(K), Bs, Bs...>(typename Bs::outputs{})) && ...);
}

// What a block's input view declares: its inputs, then its optional inputs.
template <class B>
using readable_t = typename concat<typename B::inputs, typename optional_inputs_of<B>::type>::type;

template <class B>
struct state_or_empty {
  struct type {};
};
template <class B>
  requires requires { typename B::state; }
struct state_or_empty<B> {
  using type = typename B::state;
};
template <class B>
struct scalar_or_double {
  using type = double;
};
template <class B>
  requires requires { typename B::scalar; }
struct scalar_or_double<B> {
  using type = typename B::scalar;
};
template <class B>
constexpr bool feedthrough_of() {
  if constexpr (requires { { B::direct_feedthrough } -> std::convertible_to<bool>; }) {
    return B::direct_feedthrough;
  } else {
    return true;
  }
}
template <class First, class... Rest>
struct first_scalar {
  using type = typename scalar_or_double<First>::type;
};

// reads[k][j]: block k reads a signal that block j writes; external[k]: block k reads a
// signal no block of the chain writes (a plant output or another outside input; time is
// not counted: every block may read it).
template <class... Bs>
struct dependency_table {
  static constexpr int n = sizeof...(Bs);
  template <class Ins, class Outs>
  struct reads_any;
  template <class... Ins, class Outs>
  struct reads_any<signals<Ins...>, Outs>
      : std::bool_constant<(list_has_tag<typename Ins::tag, Outs>::value || ...)> {};
  template <class Ins, class AllOuts>
  struct reads_outside;
  template <class... Ins, class AllOuts>
  struct reads_outside<signals<Ins...>, AllOuts>
      : std::bool_constant<((!list_has_tag<typename Ins::tag, AllOuts>::value &&
                             !std::is_same_v<typename Ins::tag, tag::t>) || ...)> {};
  using all_outputs = typename concat<typename Bs::outputs...>::type;
  template <class Reader>
  static constexpr std::array<bool, sizeof...(Bs)> row() {
    return {reads_any<readable_t<Reader>, typename Bs::outputs>::value...};
  }
  static constexpr std::array<std::array<bool, sizeof...(Bs)>, sizeof...(Bs)> reads{row<Bs>()...};
  static constexpr std::array<bool, sizeof...(Bs)> external{
      reads_outside<typename Bs::inputs, all_outputs>::value...};
  // The same counting the optional inputs too (a signal an enclosing loop may provide).
  static constexpr std::array<bool, sizeof...(Bs)> external_readable{
      reads_outside<readable_t<Bs>, all_outputs>::value...};

  // Blocks whose inputs come, through the chain, from sources alone (no plant signal):
  // a command generator and the filters behind it. A fixed point over the table.
  // With_optional: an optional input from outside the chain counts as a plant signal.
  static constexpr std::array<bool, sizeof...(Bs)> plant_independent(bool with_optional = false) {
    std::array<bool, sizeof...(Bs)> dep{};  // dep[k]: k depends on something outside
    for (int k = 0; k < n; ++k)
      dep[static_cast<std::size_t>(k)] =
          with_optional ? external_readable[static_cast<std::size_t>(k)] : external[static_cast<std::size_t>(k)];
    for (int pass = 0; pass < n; ++pass)
      for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
          if (reads[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] && dep[static_cast<std::size_t>(j)])
            dep[static_cast<std::size_t>(k)] = true;
    std::array<bool, sizeof...(Bs)> out{};
    for (int k = 0; k < n; ++k) out[static_cast<std::size_t>(k)] = !dep[static_cast<std::size_t>(k)];
    return out;
  }
};

// The evaluation order, sorted from the read/write table. Block k must be evaluated after
// block j when k has direct feedthrough and reads a signal j writes (needs[k][j]); a block
// without direct feedthrough computes its outputs from its state, so it needs nothing and
// all of them go first, in the written order. The blocks with direct feedthrough follow in
// a topological order of `needs` that keeps the written order wherever the table allows
// (Kahn's algorithm taking the lowest ready index), so a chain written in dependency order
// is evaluated exactly as written. A cycle of `needs` is an algebraic loop: block k is on
// one when it reaches itself (reach[k][k], the transitive closure).
template <class... Bs>
struct evaluation_graph {
  static constexpr std::size_t n = sizeof...(Bs);
  using matrix = std::array<std::array<bool, n>, n>;
  static constexpr std::array<bool, n> feedthrough{feedthrough_of<Bs>()...};

  static constexpr matrix needs = [] {
    matrix m{};
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t j = 0; j < n; ++j) m[k][j] = feedthrough[k] && dependency_table<Bs...>::reads[k][j];
    return m;
  }();
  static constexpr matrix reach = [] {
    matrix r = needs;
    for (std::size_t m = 0; m < n; ++m)
      for (std::size_t k = 0; k < n; ++k)
        for (std::size_t j = 0; j < n; ++j) r[k][j] = r[k][j] || (r[k][m] && r[m][j]);
    return r;
  }();

  // The first block on a cycle, or -1; and a block it reads from on that cycle.
  static constexpr int looped = [] {
    for (std::size_t k = 0; k < n; ++k)
      if (reach[k][k]) return static_cast<int>(k);
    return -1;
  }();
  static constexpr int looped_producer = [] {
    if (looped < 0) return -1;
    const auto k = static_cast<std::size_t>(looped);
    for (std::size_t j = 0; j < n; ++j)
      if (needs[k][j] && (j == k || reach[j][k])) return static_cast<int>(j);
    return -1;
  }();

  // order[i]: the index of the i-th block to evaluate (on a cycle, the remaining blocks in
  // written order; the chain then refuses to compile).
  static constexpr std::array<std::size_t, n> order = [] {
    std::array<std::size_t, n> o{};
    std::array<bool, n> placed{};
    std::size_t count = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (!feedthrough[k]) {
        o[count++] = k;
        placed[k] = true;
      }
    for (std::size_t pass = 0; pass < n; ++pass) {
      for (std::size_t k = 0; k < n; ++k) {
        if (placed[k]) continue;
        bool ready = true;
        for (std::size_t j = 0; j < n; ++j)
          if (needs[k][j] && !placed[j]) ready = false;
        if (ready) {
          o[count++] = k;
          placed[k] = true;
          break;  // rescan from the lowest index: the written order wins ties
        }
      }
    }
    for (std::size_t k = 0; k < n; ++k)
      if (!placed[k]) o[count++] = k;
    return o;
  }();
};

// The first readable signal of Reader that Producer writes.
template <class Reader, class Producer, class List = readable_t<Reader>>
struct first_read_from;
template <class Reader, class Producer, class First, class... Rest>
struct first_read_from<Reader, Producer, signals<First, Rest...>>
    : std::conditional<list_has_tag<typename First::tag, typename Producer::outputs>::value, First,
                       typename first_read_from<Reader, Producer, signals<Rest...>>::type> {};
template <class Reader, class Producer>
struct first_read_from<Reader, Producer, signals<>> {
  using type = void;
};

// One line for an algebraic loop, naming a block on the cycle, the signal it reads and the
// block on the cycle that writes it.
template <class... Bs>
constexpr bool check_no_algebraic_loop() {
  using graph = evaluation_graph<Bs...>;
  if constexpr (graph::looped >= 0) {
    using Reader = std::tuple_element_t<static_cast<std::size_t>(graph::looped), std::tuple<Bs...>>;
    using Producer = std::tuple_element_t<static_cast<std::size_t>(graph::looped_producer), std::tuple<Bs...>>;
    using Sig = typename first_read_from<Reader, Producer>::type;
    static_assert(check::no_algebraic_loop<Reader, Sig, Producer>::value,
                  "monopod: algebraic loop: a block reads a signal computed from its own output through "
                  "direct-feedthrough blocks, close the loop through monopod::UnitDelay or a stateful block");
    return false;
  } else {
    return true;
  }
}

}  // namespace detail

// A string usable as a template argument: chain.named<"preview_filter">().
template <std::size_t N>
struct fixed_string {
  char text[N]{};
  constexpr fixed_string(const char (&s)[N]) {
    for (std::size_t i = 0; i < N; ++i) text[i] = s[i];
  }
  constexpr std::string_view view() const { return std::string_view(text, N - 1); }
};

namespace detail {
template <class B>
constexpr std::string_view name_of() {
  if constexpr (requires { { B::name } -> std::convertible_to<std::string_view>; }) {
    return B::name;
  } else {
    return {};
  }
}
template <fixed_string Name, class... Bs>
constexpr int count_named() {
  return ((name_of<Bs>() == Name.view() ? 1 : 0) + ... + 0);
}
template <fixed_string Name, class... Bs>
constexpr int index_of_named() {
  constexpr bool hits[] = {(name_of<Bs>() == Name.view())..., false};
  for (int i = 0; i < static_cast<int>(sizeof...(Bs)); ++i)
    if (hits[i]) return i;
  return 0;
}
}  // namespace detail

namespace check {
template <class Chain, std::size_t N>
struct chain_holds_block_named_once {
  static constexpr bool value = false;
};
template <class Wanted, class Chain>
struct chain_holds_block_once {
  static constexpr bool value = false;
};
}  // namespace check

template <class... Bs>
class Chain {
  static_assert(sizeof...(Bs) >= 1, "monopod: a chain holds at least one block");

 public:
  // Every block satisfies the block concept (one readable error for the first that does not).
  static constexpr bool blocks_ok = (check_block<Bs>() && ...);
  using scalar = typename detail::first_scalar<Bs...>::type;
  using outputs = typename detail::concat<typename Bs::outputs...>::type;
  using inputs = typename detail::subtract_unique<typename detail::concat<typename Bs::inputs...>::type,
                                                  outputs>::type;
  // Optional inputs no block of the chain writes (an enclosing chain may provide them).
  using optional_inputs = typename detail::subtract_unique<
      typename detail::concat<typename optional_inputs_of<Bs>::type...>::type, outputs>::type;
  using blocks_type = std::tuple<Bs...>;
  static constexpr bool direct_feedthrough = (detail::feedthrough_of<Bs>() || ...);
  static constexpr std::size_t size = sizeof...(Bs);
  // The blocks' continuous states, joined in chain order: z = (z_0, z_1, ...).
  static constexpr int continuous_size = (continuous_size_of<Bs>() + ... + 0);
  using cvector = Eigen::Matrix<scalar, continuous_size, 1>;

 private:
  static constexpr bool compute_wiring() {
    if constexpr (blocks_ok) {
      return detail::check_chain<Bs...>(std::index_sequence_for<Bs...>{}) &&
             detail::check_no_algebraic_loop<Bs...>();
    } else {
      return false;
    }
  }
  static constexpr std::array<int, sizeof...(Bs) + 1> offsets() {
    constexpr int sizes[] = {continuous_size_of<Bs>()...};
    std::array<int, sizeof...(Bs) + 1> o{};
    for (std::size_t k = 0; k < sizeof...(Bs); ++k) o[k + 1] = o[k] + sizes[k];
    return o;
  }
  static constexpr std::array<int, sizeof...(Bs) + 1> z_offset = offsets();

 public:
  // True when every join check passed; the evaluation code is only instantiated then, so
  // a wiring error yields its one static_assert and nothing else.
  static constexpr bool wiring_ok = compute_wiring();
  // Blocks fed by sources alone (see detail::dependency_table): prime() warms them up.
  static constexpr std::array<bool, sizeof...(Bs)> plant_independent =
      detail::dependency_table<Bs...>::plant_independent();
  // Blocks that read nothing from outside the chain, optional inputs included, through any
  // path: their outputs are functions of (state, t) alone (evaluate_plant_dependent).
  static constexpr std::array<bool, sizeof...(Bs)> time_only =
      detail::dependency_table<Bs...>::plant_independent(true);
  // The order evaluate() runs the blocks in: those without direct feedthrough, then the
  // others sorted by what they read (detail::evaluation_graph).
  static constexpr std::array<std::size_t, sizeof...(Bs)> evaluation_order =
      detail::evaluation_graph<Bs...>::order;

  struct state {
    std::tuple<typename detail::state_or_empty<Bs>::type...> blocks;
  };

  constexpr explicit Chain(Bs... bs) : blocks_{std::move(bs)...} {
    if constexpr (blocks_ok) {
      static_assert(((std::is_same_v<typename Bs::scalar, scalar> ||
                      check::scalars_agree<Bs, typename Bs::scalar, scalar>::value) && ...),
                    "monopod: scalar mismatch: the blocks of a chain use different scalar types");
    }
    [[maybe_unused]] constexpr bool checked = wiring_ok;  // runs the join checks here
  }
  constexpr explicit Chain(std::tuple<Bs...> bs) : Chain(std::make_from_tuple<Chain>(std::move(bs))) {}

  state initial_state() const {
    if constexpr (blocks_ok) {
      return std::apply([](const Bs&... b) { return state{{b.initial_state()...}}; }, blocks_);
    } else {
      return state{};
    }
  }
  cvector initial_continuous() const {
    cvector z = cvector::Zero();
    if constexpr (continuous_size > 0 && blocks_ok) init_z(z, std::index_sequence_for<Bs...>{});
    return z;
  }

  // Computes every block's outputs on `bus`, which must hold the chain's inputs and outputs.
  template <class Bus>
  void evaluate(const state& s, Bus& bus, double t) const
    requires(continuous_size == 0)
  {
    evaluate(s, cvector{}, bus, t);
  }
  template <class Bus>
  void evaluate(const state& s, const cvector& z, Bus& bus, double t) const {
    if constexpr (wiring_ok) {
      evaluate_in_order<false>(s, z, bus, t, std::index_sequence_for<Bs...>{});
    }
  }

  // evaluate() of the blocks that depend on the plant only: the others (time_only, a
  // command and the filters behind it) are skipped, their outputs on
  // `bus` kept from an earlier evaluate() at the same t with the same state s (the caller
  // knows; sim::ClosedLoop uses it for RK4's two stages at t + h/2). Those blocks are
  // functions of (state, t) alone, so the bus ends as evaluate() would leave it. Only for
  // chains without continuous state (a plant-independent block's output may depend on z).
  template <class Bus>
  void evaluate_plant_dependent(const state& s, Bus& bus, double t) const
    requires(continuous_size == 0)
  {
    if constexpr (wiring_ok) {
      const cvector z{};
      evaluate_dependent_in_order(s, z, bus, t, std::index_sequence_for<Bs...>{});
    }
  }

  // dz/dt of every block with continuous state, from the bus evaluate() filled.
  template <class Bus>
  void derivative(const state& s, const cvector& z, const Bus& bus, cvector& dz, double t) const {
    if constexpr (wiring_ok && continuous_size > 0) derivative_all(s, z, bus, dz, t, std::index_sequence_for<Bs...>{});
  }

  // One discrete tick of every block that has state to advance.
  template <class Bus>
  void update(state& s, const Bus& bus, double t, double dt) const {
    if constexpr (wiring_ok) update_all<false>(s, bus, t, dt, std::index_sequence_for<Bs...>{});
  }

  // Ticks the warm-up needs: the largest preroll_ticks() of the plant-independent blocks.
  int preroll_ticks() const {
    int n = 0;
    std::apply([&](const Bs&... b) {
      std::size_t k = 0;
      ((n = plant_independent[k++] ? std::max(n, preroll_ticks_of(b)) : n), ...);
    }, blocks_);
    return n;
  }

  // Warm-up before t0: runs preroll_ticks() ticks of period `tick` of the plant-independent
  // blocks only (evaluate, then update, at t0 - n tick, ..., t0 - tick), so that a preview
  // window is full at t0 with the command's values at t0, t0 + tick, ... Blocks that read
  // plant signals keep their state. Not for the hot loop: call it once, at start.
  template <class Bus>
  void prime(state& s, Bus& bus, double t0, double tick) const {
    if constexpr (wiring_ok) {
      const int n = preroll_ticks();
      const cvector z = initial_continuous();
      for (int k = n; k >= 1; --k) {
        const double t = t0 - k * tick;
        if constexpr (Bus::template has<sig::t>) get<sig::t>(bus) = t;
        evaluate_in_order<true>(s, z, bus, t, std::index_sequence_for<Bs...>{});
        update_all<true>(s, bus, t, tick, std::index_sequence_for<Bs...>{});
      }
    }
  }

  const blocks_type& blocks() const noexcept { return blocks_; }
  template <std::size_t I>
  const auto& block() const noexcept {
    return std::get<I>(blocks_);
  }
  // The block of type B (it must appear exactly once), and its state in s.
  template <class B>
  const B& block() const noexcept {
    static_assert(detail::count_type<B, Bs...>() == 1 || check::chain_holds_block_once<B, Chain>::value,
                  "monopod: block lookup: the chain must hold exactly one block of the type asked for");
    if constexpr (detail::count_type<B, Bs...>() == 1) {
      return std::get<static_cast<std::size_t>(detail::index_of_type<B, Bs...>())>(blocks_);
    } else {
      return *static_cast<const B*>(nullptr);  // unreachable: the static_assert fired
    }
  }
  template <class B>
  static auto& state_of(state& s) noexcept {
    static_assert(detail::count_type<B, Bs...>() == 1 || check::chain_holds_block_once<B, Chain>::value,
                  "monopod: block lookup: the chain must hold exactly one block of the type asked for");
    constexpr int k = detail::count_type<B, Bs...>() == 1 ? detail::index_of_type<B, Bs...>() : 0;
    return std::get<static_cast<std::size_t>(k)>(s.blocks);
  }
  template <class B>
  static const auto& state_of(const state& s) noexcept {
    return state_of<B>(const_cast<state&>(s));
  }
  // The block whose `static constexpr std::string_view name` is Name (exactly one), and
  // its state: chain.named<"preview_filter">(), Chain::named_state<"balance_law">(s).
  template <fixed_string Name>
  const auto& named() const noexcept {
    static_assert(detail::count_named<Name, Bs...>() == 1 ||
                      check::chain_holds_block_named_once<Chain, sizeof(Name.text)>::value,
                  "monopod: block lookup: the chain must hold exactly one block of the name asked for");
    return std::get<static_cast<std::size_t>(detail::index_of_named<Name, Bs...>())>(blocks_);
  }
  template <fixed_string Name>
  static auto& named_state(state& s) noexcept {
    static_assert(detail::count_named<Name, Bs...>() == 1 ||
                      check::chain_holds_block_named_once<Chain, sizeof(Name.text)>::value,
                  "monopod: block lookup: the chain must hold exactly one block of the name asked for");
    return std::get<static_cast<std::size_t>(detail::index_of_named<Name, Bs...>())>(s.blocks);
  }
  // Block B's part of the joined continuous state.
  template <class B>
  static auto continuous_of(const cvector& z) noexcept {
    constexpr auto k = static_cast<std::size_t>(detail::index_of_type<B, Bs...>());
    return z.template segment<continuous_size_of<B>()>(z_offset[k]);
  }

 private:
  template <std::size_t... K>
  void init_z(cvector& z, std::index_sequence<K...>) const {
    (
        [&] {
          using B = std::tuple_element_t<K, blocks_type>;
          if constexpr (continuous_size_of<B>() > 0)
            z.template segment<continuous_size_of<B>()>(z_offset[K]) = std::get<K>(blocks_).initial_continuous();
        }(),
        ...);
  }
  template <bool OnlyIndependent, class Bus, std::size_t... I>
  void evaluate_in_order(const state& s, const cvector& z, Bus& bus, double t, std::index_sequence<I...>) const {
    (evaluate_one<OnlyIndependent, evaluation_order[I]>(s, z, bus, t), ...);
  }
  template <class Bus, std::size_t... I>
  void evaluate_dependent_in_order(const state& s, const cvector& z, Bus& bus, double t,
                                   std::index_sequence<I...>) const {
    (
        [&] {
          if constexpr (!time_only[evaluation_order[I]]) evaluate_one<false, evaluation_order[I]>(s, z, bus, t);
        }(),
        ...);
  }
  template <bool OnlyIndependent, std::size_t K, class Bus>
  void evaluate_one(const state& s, const cvector& z, Bus& bus, double t) const {
    using B = std::tuple_element_t<K, blocks_type>;
    if constexpr (!OnlyIndependent || plant_independent[K]) {
      const port_view<B, Bus, detail::readable_t<B>, false> in{bus};
      const port_view<B, Bus, typename B::outputs, true> out{bus};
      constexpr int nz = continuous_size_of<B>();
      if constexpr (nz > 0) {
        const Eigen::Matrix<scalar, nz, 1> zk = z.template segment<nz>(z_offset[K]);
        std::get<K>(blocks_).output(std::get<K>(s.blocks), zk, in, out, t);
      } else {
        std::get<K>(blocks_).output(std::get<K>(s.blocks), in, out, t);
      }
    }
  }
  template <class Bus, std::size_t... K>
  void derivative_all(const state& s, const cvector& z, const Bus& bus, cvector& dz, double t,
                      std::index_sequence<K...>) const {
    (
        [&] {
          using B = std::tuple_element_t<K, blocks_type>;
          constexpr int nz = continuous_size_of<B>();
          if constexpr (nz > 0) {
            const port_view<B, Bus, detail::readable_t<B>, false> in{bus};
            const Eigen::Matrix<scalar, nz, 1> zk = z.template segment<nz>(z_offset[K]);
            Eigen::Matrix<scalar, nz, 1> dzk;
            std::get<K>(blocks_).derivative(std::get<K>(s.blocks), zk, in, dzk, t);
            dz.template segment<nz>(z_offset[K]) = dzk;
          }
        }(),
        ...);
  }
  template <bool OnlyIndependent, class Bus, std::size_t... K>
  void update_all(state& s, const Bus& bus, double t, double dt, std::index_sequence<K...>) const {
    (update_one<OnlyIndependent, K>(s, bus, t, dt), ...);
  }
  template <bool OnlyIndependent, std::size_t K, class Bus>
  void update_one(state& s, const Bus& bus, double t, double dt) const {
    using B = std::tuple_element_t<K, blocks_type>;
    using In = port_view<B, Bus, detail::readable_t<B>, false>;
    if constexpr (HasUpdate<B, In> && (!OnlyIndependent || plant_independent[K])) {
      const In in{bus};
      std::get<K>(blocks_).update(std::get<K>(s.blocks), in, t, dt);
    }
  }

  blocks_type blocks_;
};

template <class T>
struct is_chain : std::false_type {};
template <class... Bs>
struct is_chain<Chain<Bs...>> : std::true_type {};

// Operands need only declare their ports here; the rest of the block concept is checked
// inside Chain, one readable line per missing member.
template <HasPorts A, HasPorts B>
  requires(!is_chain<A>::value && !is_chain<B>::value)
constexpr auto operator|(A a, B b) {
  return Chain<A, B>{std::move(a), std::move(b)};
}
template <class... As, HasPorts B>
  requires(!is_chain<B>::value)
constexpr auto operator|(Chain<As...> a, B b) {
  return Chain<As..., B>{std::tuple_cat(a.blocks(), std::tuple<B>{std::move(b)})};
}
template <class... As, class... Bs>
constexpr auto operator|(Chain<As...> a, Chain<Bs...> b) {
  return Chain<As..., Bs...>{std::tuple_cat(a.blocks(), b.blocks())};
}

// A single block used where a chain is expected.
template <HasPorts B>
constexpr auto as_chain(B b) {
  if constexpr (is_chain<B>::value) {
    return b;
  } else {
    return Chain<B>{std::move(b)};
  }
}

}  // namespace monopod
