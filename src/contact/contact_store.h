#pragma once
// The contact history store, one for particle-particle and particle-wall contacts: a flat array of
// fixed-stride slots. A slot is taken on first touch (zeroed) and given back on separation; the free
// list is LIFO so the same run always hands out the same slots.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace pdamp {

/// Contact history store: the slot array, the LIFO free list and the number of active slots.
struct ContactStoreState {
  int stride = 1;
  long long active = 0;
  std::vector<double> data;
  std::vector<int> free;

  template <class Self, class Visit>
  static void fields(Self& s, Visit&& visit) {
    visit("stride", s.stride);
    visit("active", s.active);
    visit("data", s.data);
    visit("free", s.free);
  }
};

class ContactStore {
 public:
  explicit ContactStore(int stride = 1) : stride_(stride) {}

  int stride() const { return stride_; }
  size_t active() const { return active_; }

  int allocate() {
    ++active_;
    if (!free_.empty()) {
      const int slot = free_.back();
      free_.pop_back();
      std::fill(data_.begin() + static_cast<std::ptrdiff_t>(slot) * stride_,
                data_.begin() + static_cast<std::ptrdiff_t>(slot + 1) * stride_, 0.0);
      return slot;
    }
    const int slot = static_cast<int>(data_.size() / static_cast<size_t>(stride_));
    data_.resize(data_.size() + static_cast<size_t>(stride_), 0.0);
    return slot;
  }
  void release(int slot) {
    --active_;
    free_.push_back(slot);
  }
  /// Renumbers the active slots 0, 1, ... in the order given (each active slot once), so that
  /// contacts listed together sit together in memory; the free list empties.
  void compact(const std::vector<int>& order) {
    std::vector<double> packed(order.size() * static_cast<size_t>(stride_));
    for (size_t k = 0; k < order.size(); ++k)
      std::copy_n(slot(order[k]), stride_, packed.data() + k * static_cast<size_t>(stride_));
    data_.swap(packed);
    free_.clear();
    active_ = order.size();
  }
  /// Restart support (solver/solver_state.h, contact/restart_state.cpp): the whole store, and back.
  void save_state(ContactStoreState& s) const;
  void restore_state(const ContactStoreState& s);

  double* slot(int s) { return data_.data() + static_cast<std::ptrdiff_t>(s) * stride_; }
  const double* slot(int s) const { return data_.data() + static_cast<std::ptrdiff_t>(s) * stride_; }

 private:
  int stride_;
  size_t active_ = 0;
  std::vector<double> data_;
  std::vector<int> free_;
};

}  // namespace pdamp
