#include "hydroleg/io/csv_table.h"

#include "hydroleg/io/yaml_check.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hydroleg {

int CsvTable::column(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return static_cast<int>(i);
    return -1;
}

const std::vector<double>& CsvTable::at(const std::string& name) const {
    const int c = column(name);
    if (c < 0) throw InputError(file, "no column '" + name + "'");
    return columns[c];
}

CsvTable readCsv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot open");
    CsvTable t;
    t.file = path;
    std::string line;
    if (!std::getline(in, line) || line.empty()) throw InputError(path, "empty file (no header)");
    {
        std::stringstream ss(line);
        std::string name;
        while (std::getline(ss, name, ',')) t.header.push_back(name);
    }
    t.columns.assign(t.header.size(), {});
    long line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty()) continue;
        const char* p = line.c_str();
        size_t c = 0;
        while (true) {
            char* end = nullptr;
            const double v = std::strtod(p, &end);
            if (end == p || c >= t.header.size())
                throw InputError(InputWhere{path, static_cast<int>(line_no), 0, {}}, "not a row of " +
                                 std::to_string(t.header.size()) + " numbers");
            t.columns[c++].push_back(v);
            if (*end == '\0') break;
            if (*end != ',')
                throw InputError(InputWhere{path, static_cast<int>(line_no), 0, {}}, "unexpected '" +
                                 std::string(1, *end) + "'");
            p = end + 1;
        }
        if (c != t.header.size())
            throw InputError(InputWhere{path, static_cast<int>(line_no), 0, {}}, std::to_string(c) +
                             " values, the header has " + std::to_string(t.header.size()));
    }
    return t;
}

}  // namespace hydroleg
