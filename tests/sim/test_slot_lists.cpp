// The calendar's lists against a plain reference: a std::list per list, updated by the
// same random links and unlinks. Every walk must give the same items in the same order
// (newest first), and every item must be linked right after its predecessor.
#include "slot_lists.hpp"

#include <catch2/catch.hpp>

#include <list>
#include <random>
#include <vector>

using granclock::detail::SlotLists;

namespace {

std::vector<int> walk(const SlotLists& lists, int list) {
    std::vector<int> items;
    for (int i = lists.first(list); i != lists.end(); i = lists.next(i))
        items.push_back(i);
    return items;
}

void require_same(const SlotLists& lists, const std::vector<std::list<int>>& reference) {
    for (int list = 0; list < static_cast<int>(reference.size()); ++list) {
        const std::vector<int> items = walk(lists, list);
        REQUIRE(items == std::vector<int>(reference[list].begin(), reference[list].end()));
        REQUIRE(lists.empty(list) == items.empty());
        for (std::size_t k = 0; k < items.size(); ++k)
            REQUIRE(lists.linked_after(items[k], k == 0 ? -1 : items[k - 1], list));
    }
}

} // namespace

TEST_CASE("slot lists keep the items and order of plain lists", "[calendar]") {
    constexpr int kItems = 40, kLists = 7;
    SlotLists lists;
    lists.reset(kItems, kLists);
    std::vector<std::list<int>> reference(kLists);
    std::vector<int> list_of(kItems, -1);
    std::mt19937 rng(7);
    for (int step = 0; step < 4000; ++step) {
        const int item = static_cast<int>(rng() % kItems);
        if (list_of[item] >= 0) {
            lists.unlink(item);
            reference[list_of[item]].remove(item);
            list_of[item] = -1;
        }
        if (rng() % 4 != 0) { // mostly moved to another list, sometimes left out
            const int list = static_cast<int>(rng() % kLists);
            lists.link(item, list);
            reference[list].push_front(item);
            list_of[item] = list;
        }
        require_same(lists, reference);
    }
}

TEST_CASE("a cleared slot list is empty and its items can be linked again", "[calendar]") {
    SlotLists lists;
    lists.reset(3, 2);
    for (int item = 0; item < 3; ++item)
        lists.link(item, 0);
    lists.clear(0);
    CHECK(lists.empty(0));
    for (int item = 0; item < 3; ++item)
        lists.link(item, 1);
    CHECK(walk(lists, 1) == std::vector<int>{2, 1, 0});
    lists.unlink(1);
    CHECK(walk(lists, 1) == std::vector<int>{2, 0});
    CHECK(walk(lists, 0).empty());
}
