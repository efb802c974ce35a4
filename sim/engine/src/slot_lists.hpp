// Items kept in numbered lists, each item in one list at a time, added and removed in
// O(1): the calendar's buckets and the cells' sphere lists. The lists are singly linked
// through one array, which holds each item's successor and, after an end marker, each
// list's first item; a second array holds, per item, the slot that points at it. So
// linking and unlinking take no branch on a list's ends: the end marker is an item
// number one past the last, whose slot takes the writes at a list's end. (Measured on
// the calendar: a branch there, mispredicted about as often as taken, cost more than
// the two writes.)
#pragma once

#include <vector>

namespace granclock::detail {

class SlotLists {
  public:
    // `items` items, in none of `lists` empty lists.
    void reset(int items, int lists) {
        items_ = items;
        link_.assign(static_cast<std::size_t>(items) + 1 + lists, items);
        prev_.assign(static_cast<std::size_t>(items) + 1, items);
    }

    void link(int item, int list) {
        const int slot = head_slot(list);
        const int first = link_[slot];
        link_[item] = first;
        prev_[first] = item;
        prev_[item] = slot;
        link_[slot] = item;
    }

    void unlink(int item) {
        const int after = link_[item];
        link_[prev_[item]] = after;
        prev_[after] = prev_[item];
    }

    // Walks: for (int i = first(list); i != end(); i = next(i)).
    int first(int list) const { return link_[head_slot(list)]; }
    int next(int item) const { return link_[item]; }
    int end() const { return items_; }
    bool empty(int list) const { return first(list) == end(); }
    // Empties a list without unlinking its items one by one (they must be linked again).
    void clear(int list) { link_[head_slot(list)] = end(); }
    // Whether `item` is linked right after `before` (an item, or -1 for its list's head).
    bool linked_after(int item, int before, int list) const {
        return prev_[item] == (before < 0 ? head_slot(list) : before);
    }

  private:
    int head_slot(int list) const { return items_ + 1 + list; }

    int items_ = 0;
    std::vector<int> link_; // per item, the end marker, then per list
    std::vector<int> prev_; // per item, and the end marker's
};

} // namespace granclock::detail
