// Items kept in numbered lists, each item in one list at a time, added and removed in
// O(1): the calendar's buckets. (The cells' lists of spheres stay in the sphere's own
// record, read with its motion by every neighbour scan: kept here, they cost 22 % more
// misses of a 2 MiB cache over the engine bench's scaling runs.)
//
// One array of nodes holds, for each item, its successor and the node that points at it
// (side by side, so that an update touches few cache lines in a large run), then an end
// marker's node, then each list's head (its first item). So linking and unlinking take no
// branch on a list's ends: the end marker is an item number one past the last, whose
// node takes the writes at a list's end. (Measured on the calendar: a branch there,
// mispredicted about as often as taken, cost more than the two writes.)
#pragma once

#include <vector>

namespace granclock::detail {

class SlotLists {
  public:
    // `items` items, in none of `lists` empty lists.
    void reset(int items, int lists) {
        items_ = items;
        nodes_.assign(static_cast<std::size_t>(items) + 1 + lists, Node{items, items});
    }

    void link(int item, int list) {
        const int slot = head_slot(list);
        const int first = nodes_[slot].next;
        nodes_[item] = {first, slot};
        nodes_[first].prev = item;
        nodes_[slot].next = item;
    }

    void unlink(int item) {
        const Node node = nodes_[item];
        nodes_[node.prev].next = node.next;
        nodes_[node.next].prev = node.prev;
    }

    // Walks: for (int i = first(list); i != end(); i = next(i)).
    int first(int list) const { return nodes_[head_slot(list)].next; }
    int next(int item) const { return nodes_[item].next; }
    int end() const { return items_; }
    bool empty(int list) const { return first(list) == end(); }
    // Empties a list without unlinking its items one by one (they must be linked again).
    void clear(int list) { nodes_[head_slot(list)].next = end(); }
    // Whether `item` is linked right after `before` (an item, or -1 for its list's head).
    bool linked_after(int item, int before, int list) const {
        return nodes_[item].prev == (before < 0 ? head_slot(list) : before);
    }

  private:
    int head_slot(int list) const { return items_ + 1 + list; }

    struct Node {
        int next; // the item after this one, or the end marker
        int prev; // the node whose `next` is this one: an item's, or a list's head
    };
    int items_ = 0;
    std::vector<Node> nodes_; // per item, the end marker, then per list
};

} // namespace granclock::detail
