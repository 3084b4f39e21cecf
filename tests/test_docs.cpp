// The documentation's relative links: every [text](target) and ![alt](target) in README.md,
// docs/*.md, models/README.md and renders/README.md names a file or folder that exists, and
// every docs/ page is reachable from the README; a link to a heading (#anchor) names one the page has.
#include "test_files.h"

#include <doctest/doctest.h>

#include <cctype>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using hydroleg::test::kRoot;

std::vector<fs::path> markdownPages() {
    std::vector<fs::path> pages = {kRoot / "README.md", kRoot / "models" / "README.md",
                                   kRoot / "renders" / "README.md"};
    for (const auto& e : fs::directory_iterator(kRoot / "docs"))
        if (e.path().extension() == ".md") pages.push_back(e.path());
    return pages;
}

/// GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens.
std::string anchorOf(const std::string& heading) {
    std::string a;
    for (unsigned char c : heading) {
        if (std::isalnum(c)) a += char(std::tolower(c));
        else if (c == ' ' || c == '-') a += '-';
        else if (c == '_') a += '_';
        else if (c >= 0x80) a += char(c);  // letters beyond ASCII are kept
    }
    return a;
}

/// The anchors of a page's headings.
std::set<std::string> anchorsOf(const std::string& text) {
    std::set<std::string> out;
    const std::regex heading_re(R"((?:^|\n)#+ ([^\n]+))");
    for (std::sregex_iterator m(text.begin(), text.end(), heading_re), end; m != end; ++m)
        out.insert(anchorOf((*m)[1]));
    return out;
}

/// The relative link targets of a page, titles dropped (web and in-page links skipped).
std::vector<std::string> relativeLinks(const std::string& text) {
    std::vector<std::string> out;
    const std::regex link_re(R"(\]\(([^)\s]+)(?:\s+"[^"]*")?\))");
    for (std::sregex_iterator m(text.begin(), text.end(), link_re), end; m != end; ++m) {
        std::string target = (*m)[1];
        if (target.rfind("http://", 0) == 0 || target.rfind("https://", 0) == 0 ||
            target.rfind("mailto:", 0) == 0 || target[0] == '#')
            continue;
        out.push_back(target);
    }
    return out;
}

}  // namespace

TEST_CASE("relative links in the README and docs/ resolve") {
    int links = 0;
    for (const fs::path& page : markdownPages()) {
        REQUIRE(fs::exists(page));
        for (const std::string& link : relativeLinks(hydroleg::test::slurp(page))) {
            INFO(page.string() << " links to " << link);
            const std::string target = link.substr(0, link.find('#'));
            const fs::path file = page.parent_path() / target;
            CHECK(fs::exists(file));
            if (link.find('#') != std::string::npos && fs::is_regular_file(file))
                CHECK(anchorsOf(hydroleg::test::slurp(file)).count(link.substr(link.find('#') + 1)) == 1);
            ++links;
        }
    }
    CHECK(links > 20);
}

TEST_CASE("the README is a front page that links every docs/ page") {
    const std::string readme = hydroleg::test::slurp(kRoot / "README.md");
    CHECK(readme.size() <= 12 * 1024);
    std::set<std::string> linked;
    for (const std::string& t : relativeLinks(readme))
        linked.insert(fs::path(t.substr(0, t.find('#'))).lexically_normal().string());
    for (const auto& e : fs::directory_iterator(kRoot / "docs")) {
        if (e.path().extension() != ".md") continue;
        INFO(e.path().filename().string());
        CHECK(linked.count("docs/" + e.path().filename().string()) == 1);
    }
}

TEST_CASE("the link finder sees links and images, skips web addresses, and makes GitHub's anchors") {
    const auto l = relativeLinks("a [x](docs/a.md#s) ![i](r/p.png \"t\") [w](https://e.org) [h](#top)");
    REQUIRE(l.size() == 2);
    CHECK(l[0] == "docs/a.md#s");
    CHECK(l[1] == "r/p.png");
    CHECK(anchorOf("On the ground (IV.C, Table IV)") == "on-the-ground-ivc-table-iv");
    CHECK(anchorOf("Matching the paper's joint models, and where one rigid leg cannot") ==
          "matching-the-papers-joint-models-and-where-one-rigid-leg-cannot");
    CHECK(anchorsOf("# Top\ntext\n## The scenarios\n") == std::set<std::string>{"top", "the-scenarios"});
}

TEST_CASE("every source, header or test file the pages name exists (a moved test leaves no stale path)") {
    const std::regex path_re(R"(\b(?:tests|src|include)/[A-Za-z0-9_./+-]*\.(?:cpp|h|yaml))");
    int named = 0;
    for (const fs::path& page : markdownPages()) {
        const std::string text = hydroleg::test::slurp(page);
        for (std::sregex_iterator m(text.begin(), text.end(), path_re), end; m != end; ++m) {
            INFO(page.filename().string() << " names " << m->str());
            CHECK(fs::exists(kRoot / m->str()));
            ++named;
        }
    }
    CHECK(named > 100);
}
