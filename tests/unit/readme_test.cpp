// readme_test.cpp: the documentation cannot drift from the code or lose its pages.
// docs/parameters.md shows the parameter table exactly as `furlab params --markdown`
// prints it, and README.md links to every page in docs/ (a page nobody links to is a
// page nobody finds) and to no page that is not there. Not a spelling or style check.
#include "renderer/shader_files.hpp"
#include "tests/cli_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = FURLAB_TEST_SOURCE_DIR;

std::string read_doc(const fs::path& path) {
    std::string err;
    auto text = furlab::read_text_file(path, err);
    EXPECT_TRUE(text) << err;
    return text ? *text : std::string();
}

// The targets of the Markdown links `](docs/NAME.md...)` in `text`, as NAME.md.
std::set<std::string> linked_docs_pages(const std::string& text) {
    static const std::regex link(R"(\]\(docs/([A-Za-z0-9_.-]+\.md)[)#])");
    std::set<std::string> pages;
    for (std::sregex_iterator it(text.begin(), text.end(), link), end; it != end; ++it) pages.insert((*it)[1]);
    return pages;
}

}  // namespace

TEST(Docs, ParameterTableMatchesFieldTable) {
    const std::string page = read_doc(kSource / "docs" / "parameters.md");
    ASSERT_FALSE(page.empty());
    furlab::test::CliRun r = furlab::test::run_cli({"params", "--markdown"});
    ASSERT_EQ(r.rc, 0);
    EXPECT_NE(page.find(r.out), std::string::npos)
        << "docs/parameters.md's parameter table is out of date; paste the output of 'build/furlab params --markdown'";
}

TEST(Docs, ReadmeLinksEveryDocsPage) {
    const std::set<std::string> linked = linked_docs_pages(read_doc(kSource / "README.md"));
    std::set<std::string> pages;
    for (const auto& e : fs::directory_iterator(kSource / "docs"))
        if (e.is_regular_file() && e.path().extension() == ".md") pages.insert(e.path().filename().string());
    ASSERT_FALSE(pages.empty()) << "no pages in " << (kSource / "docs");
    for (const std::string& page : pages)
        EXPECT_TRUE(linked.count(page)) << "README.md does not link to docs/" << page << "; add a link '](docs/" << page << ")'";
    for (const std::string& page : linked)
        EXPECT_TRUE(pages.count(page)) << "README.md links to docs/" << page << ", which does not exist";
}

TEST(Docs, LinkFinderSeesOnlyMarkdownLinksToDocsPages) {
    // The finder the test above relies on: a link, with or without an anchor, counts;
    // a picture, a bare mention and another folder's page do not.
    const std::set<std::string> found = linked_docs_pages(
        "[a](docs/method.md) [b](docs/speed.md#where-the-time-goes) ![c](docs/editor.png) "
        "docs/bare.md [d](presets/README.md) [e](docs/live-shaders.md)");
    EXPECT_EQ(found, (std::set<std::string>{"live-shaders.md", "method.md", "speed.md"}));
}
