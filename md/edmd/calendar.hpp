#pragma once
// Event calendar with one entry per particle: a bucketed calendar queue in the spirit of Paul,
// J. Comput. Phys. 221, 615 (2007). Buckets of width w cover a window [base, base + nb w); later
// events wait in an overflow list that is redistributed when the window is used up, at which
// point w is re-tuned to the measured event rate (about two events per bucket near the front).
//
// The lists are intrusive and singly linked: the time, the link and the bucket of particle i live
// in storage the caller provides (the engine keeps them in the particle's own 128-byte block,
// which the event touches anyway), so the calendar itself holds only the bucket heads, 4-8 bytes
// per particle. Insert writes the bucket head and the particle's own fields, nothing else; remove
// walks the particle's bucket (O(1) entries). The minimum is found by scanning the current bucket.
//
// Order: a strict total order on (time, particle index), so the sequence of pops depends only on
// the entries, never on insertion history or bucket width, and a calendar rebuilt from a
// checkpoint pops in exactly the same order.
//
// Links must provide, for particle index i:
//   double time(std::uint32_t i) const;  std::int32_t& next(std::uint32_t i);
//   std::int32_t& bucket(std::uint32_t i);  // the calendar's record of i's bucket, or calendar_absent

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "md/common/huge_buffer.hpp"

namespace haff::md {

// Marker for a particle that is not in the calendar (stored as its bucket).
inline constexpr std::int32_t calendar_absent = std::numeric_limits<std::int32_t>::min();

template <class Links>
class Calendar {
 public:
  static constexpr double never = std::numeric_limits<double>::infinity();
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  Calendar() = default;
  Calendar(Links links, std::uint32_t particles) : links_(links) {
    buckets_ = std::bit_ceil(std::max<std::uint32_t>(particles, 64));
    heads_.assign(buckets_, -1);
  }
  void set_links(Links links) { links_ = links; }

  // Forgets every entry (the caller resets the particles' buckets to calendar_absent, or
  // reinserts all of them) and restarts the window at `base` with bucket width `width`.
  void reset(double base, double width) {
    if (size_ != 0) std::fill(heads_.begin(), heads_.end(), -1);  // empty: all heads are -1 already
    overflow_.clear();
    size_ = 0;
    current_ = 0;
    cached_min_ = none;
    base_ = base;
    width_ = width > 0.0 && std::isfinite(width) ? width : 1.0;
    inverse_width_ = 1.0 / width_;
    last_popped_ = base;
    window_start_ = base;
    popped_in_window_ = 0;
  }

  [[nodiscard]] std::uint32_t size() const { return size_; }
  [[nodiscard]] double bucket_width() const { return width_; }
  [[nodiscard]] std::size_t memory_bytes() const {
    return heads_.capacity() * sizeof(std::int32_t) +
           (overflow_.capacity() + pending_.capacity()) * sizeof(std::uint32_t);
  }

  // Adds particle i, whose time the caller has set (i must be absent). The time must not precede
  // the last popped time.
  void insert(std::uint32_t i) {
    link(i, bucket_of(links_.time(i)));
    ++size_;
  }
  void remove(std::uint32_t i) {
    unlink(i);
    links_.bucket(i) = calendar_absent;
    --size_;
    cached_min_ = none;
  }

  // Index of the earliest entry (lowest index among equal times), or `none` if empty.
  [[nodiscard]] std::uint32_t top() {
    if (cached_min_ == none) cached_min_ = find_min();
    return cached_min_;
  }
  // Removes the entry returned by top().
  void pop() {
    const std::uint32_t i = top();
    last_popped_ = links_.time(i);
    ++popped_in_window_;
    remove(i);
  }

  // Prefetch hint: calls f(i) for the first particle of each of the next `buckets` non-empty
  // buckets after the current one (events that come soon).
  template <class F>
  void upcoming(std::uint32_t buckets, F&& f) const {
    for (std::uint32_t b = current_ + 1, seen = 0; b < buckets_ && b <= current_ + 8 && seen < buckets; ++b)
      if (heads_[b] >= 0) {
        f(static_cast<std::uint32_t>(heads_[b]));
        ++seen;
      }
  }

 private:
  [[nodiscard]] std::uint32_t bucket_of(double t) const {
    const double offset = (t - base_) * inverse_width_;
    if (!(offset < static_cast<double>(buckets_))) return buckets_;  // overflow (also +inf, NaN)
    const auto b = offset > 0.0 ? static_cast<std::uint32_t>(offset) : 0u;
    return b < current_ ? current_ : b;
  }
  void link(std::uint32_t i, std::uint32_t b) {
    links_.bucket(i) = static_cast<std::int32_t>(b);
    if (b == buckets_) {
      // The overflow is an array; the particle's link holds its position there.
      links_.next(i) = static_cast<std::int32_t>(overflow_.size());
      overflow_.push_back(i);
      return;
    }
    links_.next(i) = heads_[b];
    heads_[b] = static_cast<std::int32_t>(i);
    if (b == current_) cached_min_ = none;
  }
  void unlink(std::uint32_t i) {
    const auto b = static_cast<std::uint32_t>(links_.bucket(i));
    if (b == buckets_) {
      const auto pos = static_cast<std::size_t>(links_.next(i));
      const std::uint32_t last = overflow_.back();
      overflow_[pos] = last;
      links_.next(last) = static_cast<std::int32_t>(pos);
      overflow_.pop_back();
      return;
    }
    std::int32_t* p = &heads_[b];
    while (*p != static_cast<std::int32_t>(i)) p = &links_.next(static_cast<std::uint32_t>(*p));
    *p = links_.next(i);
  }

  std::uint32_t find_min() {
    if (size_ == 0) return none;
    for (;;) {
      while (current_ < buckets_ && heads_[current_] < 0) ++current_;
      if (current_ == buckets_) {
        // Only the overflow is left: stop if it holds nothing but `never`.
        bool finite = false;
        for (const std::uint32_t i : overflow_)
          if (links_.time(i) < never) {
            finite = true;
            break;
          }
        if (!finite) return none;
        advance_window();
        continue;
      }
      auto best = static_cast<std::uint32_t>(heads_[current_]);
      double best_time = links_.time(best);
      for (std::int32_t s = links_.next(best); s >= 0; s = links_.next(static_cast<std::uint32_t>(s))) {
        const auto i = static_cast<std::uint32_t>(s);
        const double t = links_.time(i);
        if (t < best_time || (t == best_time && i < best)) {
          best = i;
          best_time = t;
        }
      }
      return best;
    }
  }

  void advance_window() {
    // Re-tune the width to about two events per bucket at the measured pop rate, then start the
    // next window at the overflow's earliest entry and redistribute the overflow.
    const double elapsed = last_popped_ - window_start_;
    if (popped_in_window_ > 64 && elapsed > 0.0) {
      width_ = 2.0 * elapsed / static_cast<double>(popped_in_window_);
      inverse_width_ = 1.0 / width_;
    }
    double earliest = never;
    for (const std::uint32_t i : overflow_) earliest = std::min(earliest, links_.time(i));
    base_ = std::max(earliest, last_popped_);
    window_start_ = last_popped_;
    popped_in_window_ = 0;
    current_ = 0;
    pending_.swap(overflow_);
    overflow_.clear();
    for (const std::uint32_t i : pending_) link(i, bucket_of(links_.time(i)));
    pending_.clear();
    cached_min_ = none;
  }

  Links links_{};
  std::vector<std::int32_t> heads_;                // bucket heads
  std::vector<std::uint32_t> overflow_, pending_;  // particles beyond the window
  std::uint32_t buckets_ = 0;
  std::uint32_t current_ = 0;
  std::uint32_t size_ = 0;
  std::uint32_t cached_min_ = none;
  double base_ = 0.0;
  double width_ = 1.0;
  double inverse_width_ = 1.0;
  double last_popped_ = 0.0;
  double window_start_ = 0.0;
  std::uint64_t popped_in_window_ = 0;
};

// Links held in plain arrays (tests and benchmarks).
struct ArrayLinks {
  std::vector<double>* times = nullptr;
  std::vector<std::int32_t>* nexts = nullptr;
  std::vector<std::int32_t>* buckets = nullptr;
  [[nodiscard]] double time(std::uint32_t i) const { return (*times)[i]; }
  std::int32_t& next(std::uint32_t i) { return (*nexts)[i]; }
  std::int32_t& bucket(std::uint32_t i) { return (*buckets)[i]; }
};

// A calendar together with its own link arrays.
class CalendarQueue {
 public:
  static constexpr double never = Calendar<ArrayLinks>::never;
  static constexpr std::uint32_t none = Calendar<ArrayLinks>::none;

  explicit CalendarQueue(std::uint32_t n)
      : times_(n, never),
        nexts_(n, -1),
        buckets_(n, calendar_absent),
        cal_(ArrayLinks{&times_, &nexts_, &buckets_}, n) {}
  CalendarQueue(const CalendarQueue&) = delete;
  CalendarQueue& operator=(const CalendarQueue&) = delete;

  void reset(double base, double width) {
    std::fill(buckets_.begin(), buckets_.end(), calendar_absent);
    cal_.reset(base, width);
  }
  [[nodiscard]] bool contains(std::uint32_t i) const { return buckets_[i] != calendar_absent; }
  [[nodiscard]] double key(std::uint32_t i) const { return times_[i]; }
  [[nodiscard]] std::uint32_t size() const { return cal_.size(); }
  void insert(std::uint32_t i, double t) {
    times_[i] = t;
    cal_.insert(i);
  }
  void remove(std::uint32_t i) { cal_.remove(i); }
  void update(std::uint32_t i, double t) {
    if (contains(i)) remove(i);
    insert(i, t);
  }
  [[nodiscard]] std::uint32_t top() { return cal_.top(); }
  void pop() { cal_.pop(); }

 private:
  std::vector<double> times_;
  std::vector<std::int32_t> nexts_, buckets_;
  Calendar<ArrayLinks> cal_;
};

}  // namespace haff::md
