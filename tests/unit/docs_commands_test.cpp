// docs_commands_test.cpp: every furlab command line the documentation shows is one the
// command line takes. It finds each `furlab ...` / `build/furlab ...` command in the
// fenced code blocks of README.md, docs/*.md, CONTRIBUTING.md and presets/README.md,
// and asks the real dispatcher and option parsers (in-process, tests/cli_runner.hpp)
// whether the subcommand exists, whether a subcommand's own word (`preset check`) is
// one of its forms, whether every `--option` is one that command accepts, and whether
// every `--set KEY=...` names a parameter. It is not a run of the commands: values,
// files and output are not checked (the GL tests run real renders), and commands in
// inline code or prose are not looked at.
#include "params/fur_params.hpp"
#include "renderer/shader_files.hpp"
#include "tests/cli_runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = FURLAB_TEST_SOURCE_DIR;
constexpr int kOk = 0, kBadInput = 1;

// One command line from a code block: where it is, and its words after the program
// name, with the synopsis brackets taken off ("[--size" is "--size").
struct DocCommand {
    std::string where;
    std::vector<std::string> args;
};

std::vector<std::string> words_of(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    return words;
}

bool is_program(const std::string& word) {
    return word == "furlab" || (word.size() > 7 && word.compare(word.size() - 7, 7, "/furlab") == 0);
}

// The furlab commands in one logical line of a code block: the line is cut into shell
// commands at `&&`, `||`, `;` and a pipe outside synopsis brackets (`[--json | --markdown]`
// is one command), a `#` word starts a comment, and a redirection ends the arguments.
void commands_in_line(const std::string& line, const std::string& where, std::vector<DocCommand>& found) {
    std::vector<std::string> segment;
    auto flush = [&] {
        for (size_t i = 0; i < segment.size(); ++i) {
            if (!is_program(segment[i])) continue;
            DocCommand c{where, {}};
            for (size_t j = i + 1; j < segment.size(); ++j) {
                const std::string& w = segment[j];
                if (w[0] == '>' || w[0] == '<' || w.rfind("2>", 0) == 0) break;
                std::string bare;
                for (char ch : w)
                    if (ch != '[' && ch != ']') bare += ch;
                if (!bare.empty() && bare != "..." && bare != "|") c.args.push_back(bare);
            }
            found.push_back(std::move(c));
            break;
        }
        segment.clear();
    };
    int depth = 0;
    for (const std::string& w : words_of(line)) {
        if (w[0] == '#') break;
        if (depth == 0 && (w == "&&" || w == "||" || w == ";" || w == "|")) {
            flush();
            continue;
        }
        for (char ch : w) depth += ch == '[' ? 1 : ch == ']' ? -1 : 0;
        if (depth < 0) depth = 0;
        segment.push_back(w);
    }
    flush();
}

// Every furlab command in the fenced code blocks of `text` (named `name` in messages).
// A line ending in `\`, or an indented line that starts with `[` or `-` under a command
// (a synopsis wrapped over lines), continues the line before.
std::vector<DocCommand> commands_in_markdown(const std::string& text, const std::string& name) {
    std::vector<DocCommand> found;
    std::istringstream in(text);
    bool fenced = false;
    std::string logical, where;
    int number = 0;
    auto finish = [&] {
        if (!logical.empty()) commands_in_line(logical, where, found);
        logical.clear();
    };
    for (std::string line; std::getline(in, line);) {
        ++number;
        const size_t start = line.find_first_not_of(" \t");
        const std::string trimmed = start == std::string::npos ? "" : line.substr(start);
        if (trimmed.rfind("```", 0) == 0 || trimmed.rfind("~~~", 0) == 0) {
            finish();
            fenced = !fenced;
            continue;
        }
        if (!fenced) continue;
        const bool continues = !logical.empty() && start > 0 && (trimmed[0] == '[' || trimmed[0] == '-');
        const bool joined = !logical.empty() && logical.back() == '\\';
        if (joined) logical.pop_back();
        if (!continues && !joined) {
            finish();
            where = name + ":" + std::to_string(number);
        }
        logical += " " + trimmed;
    }
    finish();
    return found;
}

// What the CLI says about one option of one command, asked once: "" when it takes it.
// The probe is PREFIX OPT VALUE SENTINEL SENTINEL: a value option takes VALUE and a flag
// leaves VALUE over, so either way the parser goes on and refuses a later word (or the
// value), and no probe ever reaches a command's work. An option it does not know is
// refused by name; a command that takes no options at all refuses without naming it.
std::string option_problem(const std::vector<std::string>& prefix, const std::string& option) {
    static std::map<std::vector<std::string>, std::string> asked;
    std::vector<std::string> key = prefix;
    key.push_back(option);
    if (auto it = asked.find(key); it != asked.end()) return it->second;
    const std::string value = "docs-probe-value", sentinel = "--docs-probe-sentinel";
    std::vector<std::string> probe = key;
    probe.insert(probe.end(), {value, sentinel, sentinel});
    const furlab::test::CliRun r = furlab::test::run_cli(probe);
    const bool named = r.err.find("unknown option '" + option + "'") != std::string::npos;
    const bool went_on = r.rc == kOk || r.rc == kBadInput ||
                         r.err.find("unknown option '" + value + "'") != std::string::npos ||
                         r.err.find("unknown option '" + sentinel + "'") != std::string::npos;
    std::string command = "furlab";
    for (const std::string& p : prefix) command += " " + p;
    std::string problem;
    if (named || !went_on) problem = "'" + command + "' does not take " + option;
    return asked[key] = problem;
}

// The problems with one documented command, each a message; empty when the CLI takes it.
std::vector<std::string> command_problems(const DocCommand& c) {
    std::vector<std::string> problems;
    std::vector<std::string> prefix;
    size_t i = 0;
    if (!c.args.empty() && c.args[0][0] != '-') {
        const std::string& sub = c.args[i++];
        const furlab::test::CliRun help = furlab::test::run_cli({sub, "--help"});
        if (help.rc != kOk) return {"furlab has no command '" + sub + "'"};
        prefix.push_back(sub);
        // A command whose usage lines name forms ("furlab preset check", "... schema")
        // needs one of them: the first word after it that is not an option.
        std::set<std::string> forms;
        const std::regex form("furlab " + sub + " ([a-z]+)(?=[ \\n])");
        for (std::sregex_iterator it(help.out.begin(), help.out.end(), form), end; it != end; ++it)
            forms.insert((*it)[1]);
        if (!forms.empty()) {
            while (i < c.args.size() && c.args[i][0] == '-') ++i;
            if (i < c.args.size() && forms.count(c.args[i])) prefix.push_back(c.args[i]);
            else if (i < c.args.size()) problems.push_back("furlab " + sub + " has no form '" + c.args[i] + "'");
            else if (std::find(c.args.begin(), c.args.end(), "--help") == c.args.end())
                problems.push_back("furlab " + sub + " needs one of its forms");
        }
    }
    for (size_t j = 0; j < c.args.size(); ++j) {
        const std::string& a = c.args[j];
        if (a.rfind("--", 0) != 0 || a == "--help") continue;
        const std::string option = a.substr(0, a.find('='));
        if (std::string p = option_problem(prefix, option); !p.empty()) problems.push_back(p);
        // --set KEY=VALUE: KEY must be a parameter ("key" is the synopsis' placeholder).
        std::string assignment = a.find('=') != std::string::npos ? a.substr(a.find('=') + 1) : "";
        if (a.find('=') == std::string::npos && j + 1 < c.args.size()) assignment = c.args[j + 1];
        const std::string name = assignment.substr(0, assignment.find('='));
        if (option == "--set" && assignment.find('=') != std::string::npos && name != "key" &&
            !furlab::find_field(name))
            problems.push_back("--set " + name + ": no such parameter ('furlab params' lists them)");
    }
    return problems;
}

std::string read_doc(const fs::path& path) {
    std::string err;
    auto text = furlab::read_text_file(path, err);
    EXPECT_TRUE(text) << err;
    return text ? *text : std::string();
}

std::string joined(const std::vector<std::string>& words) {
    std::string s;
    for (const std::string& w : words) s += (s.empty() ? "" : " ") + w;
    return s;
}

}  // namespace

TEST(DocsCommands, EveryCommandInTheDocsIsOneTheCliTakes) {
    std::vector<fs::path> pages = {kSource / "README.md", kSource / "CONTRIBUTING.md",
                                   kSource / "presets" / "README.md"};
    for (const auto& e : fs::directory_iterator(kSource / "docs"))
        if (e.is_regular_file() && e.path().extension() == ".md") pages.push_back(e.path());
    size_t seen = 0;
    for (const fs::path& page : pages) {
        const std::string name = fs::relative(page, kSource).string();
        for (const DocCommand& c : commands_in_markdown(read_doc(page), name)) {
            ++seen;
            for (const std::string& p : command_problems(c))
                ADD_FAILURE() << c.where << ": furlab " << joined(c.args) << "\n  " << p;
        }
    }
    // The docs show dozens; a handful would mean the finder lost them, not that all pass.
    EXPECT_GE(seen, 20u) << "found only " << seen << " furlab commands in the docs' code blocks";
}

TEST(DocsCommands, FinderSeesCommandsInCodeBlocksOnly) {
    const std::string page =
        "Prose: `furlab render --inline` and furlab bench --prose are not looked at.\n"
        "```sh\n"
        "$ build/furlab render --size 400x300 \\\n"
        "    --out a.png   # a comment --not-an-option\n"
        "scripts/example-maps build/maps && /opt/x/build/furlab params --markdown > p.md\n"
        "furlab bench [--model M] [--reload | --sweep KEY=V1,V2,...]\n"
        "             [--json]\n"
        "furlab-event: ready\n"
        "ls build/tests/furlab_tests\n"
        "```\n"
        "  ```\n"
        "  furlab --set antialias=true --screenshot e.png\n"
        "  ```\n"
        "after the block: furlab model x.obj\n";
    const std::vector<DocCommand> found = commands_in_markdown(page, "page.md");
    ASSERT_EQ(found.size(), 4u);
    EXPECT_EQ(found[0].where, "page.md:3");
    EXPECT_EQ(found[0].args, (std::vector<std::string>{"render", "--size", "400x300", "--out", "a.png"}));
    EXPECT_EQ(found[1].args, (std::vector<std::string>{"params", "--markdown"}));
    EXPECT_EQ(found[2].args,
              (std::vector<std::string>{"bench", "--model", "M", "--reload", "--sweep", "KEY=V1,V2,...", "--json"}));
    EXPECT_EQ(found[3].where, "page.md:12");
    EXPECT_EQ(found[3].args,
              (std::vector<std::string>{"--set", "antialias=true", "--screenshot", "e.png"}));
}

TEST(DocsCommands, CheckerCatchesWhatTheCliRefuses) {
    auto problems = [](std::vector<std::string> args) { return command_problems({"test", std::move(args)}); };
    // What the CLI takes passes: each command's own options, the editor's, forms, --help.
    EXPECT_TRUE(problems({"render", "--size", "1x1", "--view=20,14", "--turntable", "90", "--out", "a.png"}).empty());
    EXPECT_TRUE(problems({"bench", "--sweep", "shells=8,16", "--json", "--reload"}).empty());
    EXPECT_TRUE(problems({"params", "--markdown"}).empty());
    EXPECT_TRUE(problems({"preset", "check", "--strict", "FILE"}).empty());
    EXPECT_TRUE(problems({"shaders", "check", "shaders"}).empty());
    EXPECT_TRUE(problems({"model", "FILE", "--preset", "p.json", "--set", "frequency=F"}).empty());
    EXPECT_TRUE(problems({"--model", "teapot", "--edit", "lighting.glsl", "--screenshot", "e.png"}).empty());
    EXPECT_TRUE(problems({"--help-editor"}).empty());
    EXPECT_TRUE(problems({"preset", "--help"}).empty());
    // A made-up option, one of another command, a made-up command or form, a flag the
    // form does not take, an option where a command takes none, an unknown parameter.
    EXPECT_EQ(problems({"render", "--no-such-option", "1", "--out", "a.png"}),
              (std::vector<std::string>{"'furlab render' does not take --no-such-option"}));
    EXPECT_EQ(problems({"bench", "--view", "20,14"}),
              (std::vector<std::string>{"'furlab bench' does not take --view"}));
    EXPECT_EQ(problems({"--turntable", "90"}), (std::vector<std::string>{"'furlab' does not take --turntable"}));
    EXPECT_EQ(problems({"rendr", "--out", "a.png"}), (std::vector<std::string>{"furlab has no command 'rendr'"}));
    EXPECT_EQ(problems({"preset", "chek", "FILE"}), (std::vector<std::string>{"furlab preset has no form 'chek'"}));
    EXPECT_EQ(problems({"preset", "thumbnail", "--strict", "FILE"}),
              (std::vector<std::string>{"'furlab preset thumbnail' does not take --strict"}));
    EXPECT_EQ(problems({"shaders", "check", "--json"}),
              (std::vector<std::string>{"'furlab shaders check' does not take --json"}));
    EXPECT_EQ(problems({"render", "--set", "lenght=0.2", "--out", "a.png"}),
              (std::vector<std::string>{"--set lenght: no such parameter ('furlab params' lists them)"}));
}
