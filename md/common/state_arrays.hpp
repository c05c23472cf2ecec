#pragma once
// The complete event-relevant state of an engine as named plain arrays, for checkpoints.
//
// Every entry is a flat vector of double, int64 or uint64 with a column count (per-particle
// arrays have N rows; vectors of D components have D columns, row-major). A checkpoint writer
// stores each entry as one dataset under its name and gives them back in any order; the engine
// restores from them and continues bit for bit (tests/md/test_checkpoint.cpp).

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace haff::md {

struct StateArray {
  std::string name;
  std::variant<std::vector<double>, std::vector<std::int64_t>, std::vector<std::uint64_t>> values;
  std::size_t columns = 1;
};

class StateArrays {
 public:
  template <class T>
  void put(std::string name, std::vector<T> values, std::size_t columns = 1) {
    entries_.push_back(StateArray{std::move(name), std::move(values), columns});
  }
  void put_scalar(std::string name, double v) { put(std::move(name), std::vector<double>{v}); }
  void put_scalar(std::string name, std::int64_t v) { put(std::move(name), std::vector<std::int64_t>{v}); }
  void put_scalar(std::string name, std::uint64_t v) { put(std::move(name), std::vector<std::uint64_t>{v}); }

  [[nodiscard]] const std::vector<StateArray>& entries() const { return entries_; }
  std::vector<StateArray>& entries() { return entries_; }
  [[nodiscard]] bool has(const std::string& name) const {
    for (const auto& e : entries_)
      if (e.name == name) return true;
    return false;
  }

  // The entry `name` as a vector of T with `rows` rows (0: any) and `columns` columns; throws
  // std::runtime_error naming the entry when it is missing or has another type or shape.
  template <class T>
  [[nodiscard]] const std::vector<T>& get(const std::string& name, std::size_t rows = 0,
                                          std::size_t columns = 1) const {
    for (const auto& e : entries_) {
      if (e.name != name) continue;
      const auto* v = std::get_if<std::vector<T>>(&e.values);
      if (v == nullptr) throw std::runtime_error("checkpoint entry '" + name + "' has the wrong type");
      if (e.columns != columns || (rows != 0 && v->size() != rows * columns))
        throw std::runtime_error("checkpoint entry '" + name + "' has the wrong shape");
      return *v;
    }
    throw std::runtime_error("checkpoint entry '" + name + "' is missing");
  }
  template <class T>
  [[nodiscard]] T scalar(const std::string& name) const {
    return get<T>(name, 1).front();
  }

 private:
  std::vector<StateArray> entries_;
};

}  // namespace haff::md
