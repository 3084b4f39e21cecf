// What every table of parts by name does (controllers, motions, contact laws, disturbances): its
// names in the table's order, for the loaders' choices and their errors, and the entry of a name.
// An entry is any struct with a `name` member; the tables stay each part's own.
#pragma once

#include <string>
#include <vector>

namespace hydroleg {

/// The entries' names, in the table's order.
template <class Entry>
std::vector<std::string> entryNames(const std::vector<Entry>& entries) {
    std::vector<std::string> names;
    names.reserve(entries.size());
    for (const Entry& e : entries) names.push_back(e.name);
    return names;
}

/// The entry of that name, or nullptr.
template <class Entry>
const Entry* findEntry(const std::vector<Entry>& entries, const std::string& name) {
    for (const Entry& e : entries)
        if (e.name == name) return &e;
    return nullptr;
}

}  // namespace hydroleg
