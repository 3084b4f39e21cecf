// The tables by name: names in the table's order, an entry found by its name, none for another.
#include "hydroleg/util/registry.h"

#include <doctest/doctest.h>

using namespace hydroleg;

namespace {
struct Entry {
    std::string name;
    int value = 0;
};
}  // namespace

TEST_CASE("a table by name: its names in order, each entry by its name, nullptr for an unknown one") {
    const std::vector<Entry> table = {{"b", 1}, {"a", 2}, {"c", 3}};
    CHECK(entryNames(table) == std::vector<std::string>{"b", "a", "c"});
    REQUIRE(findEntry(table, "a") != nullptr);
    CHECK(findEntry(table, "a")->value == 2);
    CHECK(findEntry(table, "c") == &table[2]);
    CHECK(findEntry(table, "d") == nullptr);
    CHECK(findEntry(table, "") == nullptr);
    CHECK(entryNames(std::vector<Entry>{}).empty());
}
