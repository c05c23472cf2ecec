#pragma once
// A hand-made particle state with a View on it, for checking observers against values computed
// by hand.

#include <array>
#include <cstdint>
#include <vector>

#include "md/common/view.hpp"
#include "md/edmd/particles.hpp"

namespace haff::md::testing {

template <int D>
struct FakeState {
  std::vector<ParticleBlock<D>> blocks;
  std::vector<std::array<std::int32_t, D>> images;
  Box<D> box{};
  Counters counters{};
  double time = 0.0;
  double mass = 1.0;

  explicit FakeState(double L = 10.0) { box.edge.fill(L); }

  // A particle with identity `id` at x (folded) with velocity v and periodic images `image`.
  void add(const Vec<D>& x, const Vec<D>& v, std::uint32_t id, std::array<std::int32_t, D> image = {}) {
    ParticleBlock<D> b;
    b.hot.x = x;
    b.hot.v = v;
    b.hot.t = time;
    b.slot.id = id;
    blocks.push_back(b);
    images.push_back(image);
  }
  void clear() {
    blocks.clear();
    images.clear();
  }
  [[nodiscard]] View<D> view() const {
    return View<D>(block_arrays<D>(blocks.data(), images.data()), blocks.size(), box, 1.0, mass, time, counters);
  }
};

}  // namespace haff::md::testing
