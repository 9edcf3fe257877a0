// Restart support of the contact side: ContactStore and NeighbourLists state (their state structs sit beside them).
#include "contact/contact_store.h"
#include "contact/neighbour_lists.h"
#include "core/error.h"

namespace pdamp {

void ContactStore::save_state(ContactStoreState& s) const {
  s.stride = stride_;
  s.active = static_cast<long long>(active_);
  s.data = data_;
  s.free = free_;
}

void ContactStore::restore_state(const ContactStoreState& s) {
  if (s.stride != stride_)
    throw RunError("restart: the contact history has " + std::to_string(s.stride) + " values per contact, this model " +
                   std::to_string(stride_));
  active_ = static_cast<size_t>(s.active);
  data_ = s.data;
  free_ = s.free;
}

void NeighbourLists::save_state(NeighbourListsState& s) const {
  s.pairs = pairs;
  s.walls = walls;
  s.offset_at_build = offset_at_build_;
  s.builds = builds_;
}

void NeighbourLists::restore_state(const NeighbourListsState& s) {
  pairs = s.pairs;
  walls = s.walls;
  offset_at_build_ = s.offset_at_build;
  builds_ = s.builds;
}

}  // namespace pdamp
