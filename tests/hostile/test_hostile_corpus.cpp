// Replays the hostile-input corpus: every case of tests/hostile/*.manifest
// runs the build's ovoid in a fresh working folder and must
//   - end with the expected exit status, within 20 s (no hang);
//   - print a message matching the case's regex (it names the cause);
//   - write nothing outside its --out folder (the working folder's listing
//     before and after), and leave the corpus's own folder as it was;
//   - leave no NaN or inf in any output file;
//   - print no control character (escape sequences from the input are
//     escaped) and no line over 4000 bytes (long echoes are cut).
// Manifest lines: name :: exit status :: regex :: arguments (see input.manifest).
#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <boost/filesystem.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "ovoid_testing.hpp"

namespace fs = boost::filesystem;
using ovoid::testing::read_file;
using ovoid::testing::write_file;

namespace {

const std::string corpus = ovoid::testing::source_dir() + "/tests/hostile";
const std::string cases = corpus + "/cases";

struct Case {
  std::string where;  // manifest:line
  std::string name;
  int status = 0;
  std::string regex;
  std::vector<std::string> args;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// "\x1b" in an argument is the byte 0x1b (escape sequences on a command line).
std::string decode(const std::string& token) {
  std::string out;
  for (std::size_t k = 0; k < token.size(); ++k) {
    if (token.compare(k, 2, "\\x") == 0 && k + 3 < token.size() && std::isxdigit(token[k + 2]) &&
        std::isxdigit(token[k + 3])) {
      out += static_cast<char>(std::stoi(token.substr(k + 2, 2), nullptr, 16));
      k += 3;
    } else {
      out += token[k];
    }
  }
  return out;
}

std::vector<Case> read_manifests() {
  std::vector<std::string> files;
  for (fs::directory_iterator it(corpus), end; it != end; ++it)
    if (it->path().extension() == ".manifest") files.push_back(it->path().string());
  std::sort(files.begin(), files.end());
  std::vector<Case> all;
  for (const auto& f : files) {
    std::ifstream in(f);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      if (trim(line).empty() || trim(line)[0] == '#') continue;
      std::vector<std::string> fields;
      for (std::size_t pos = 0;;) {
        const auto sep = line.find(" ::", pos);
        fields.push_back(trim(line.substr(pos, sep == std::string::npos ? std::string::npos : sep - pos)));
        if (sep == std::string::npos) break;
        pos = sep + 3;
      }
      Case c;
      c.where = fs::path(f).filename().string() + ":" + std::to_string(number);
      if (fields.size() != 4) {
        ADD_FAILURE() << c.where << ": expected 'name :: status :: regex :: arguments'";
        continue;
      }
      c.name = fields[0];
      c.status = std::stoi(fields[1]);
      c.regex = fields[2];
      std::istringstream words(fields[3]);
      for (std::string w; words >> w;) c.args.push_back(decode(w));
      all.push_back(c);
    }
  }
  return all;
}

std::string text_with(const std::string& base, const std::string& from, const std::string& to) {
  std::string t = read_file(cases + "/" + base);
  const auto at = t.find(from);
  if (at == std::string::npos) throw std::runtime_error(base + " holds no '" + from + "'");
  return t.replace(at, from.size(), to);
}

// Inputs that cannot sit in the corpus as plain files (10 MB lines, control
// bytes) or that differ from a base scene by more than a --set.
const std::map<std::string, std::function<std::string()>>& generators() {
  static const std::map<std::string, std::function<std::string()>> g = {
      {"invalid_line", [] { return std::string("[run]\ndt = 1e-5\nthis is not a key\n"); }},
      {"unterminated_header", [] { return std::string("[run\ndt = 1\n"); }},
      {"empty_key", [] { return std::string("[run]\n= 3\n"); }},
      {"key_outside_section", [] { return std::string("dt = 1e-5\n[run]\nsteps = 1\n"); }},
      {"duplicate_key", [] { return text_with("base.ini", "dt = 1e-5", "dt = 1e-5\ndt = 2e-5"); }},
      {"byte_order_mark", [] { return "\xEF\xBB\xBF" + read_file(cases + "/base.ini"); }},
      {"ten_megabyte_line", [] { return "[run]\n" + std::string(10'000'000, 'x') + "\n"; }},
      {"ten_megabyte_value", [] { return text_with("base.ini", "dt = 1e-5", "dt = " + std::string(10'000'000, '1')); }},
      {"escape_in_value", [] { return text_with("base.ini", "dt = 1e-5", "dt = \x1b[31m1e-5"); }},
      {"escape_in_section", [] { return read_file(cases + "/base.ini") + "\n[\x1b]0;owned\x07]\nkey = 1\n"; }},
      {"escape_in_key", [] { return text_with("base.ini", "dt = 1e-5", "dt = 1e-5\n\x1b[5mdt = 1"); }},
      {"nul_bytes", [] { return text_with("base.ini", "dt = 1e-5", std::string("dt = 1e-5\0\0", 11)); }},
      {"binary_garbage", [] {
         std::string s;
         for (int k = 0; k < 4096; ++k) s += static_cast<char>(k % 256);
         return s;
       }},
      {"empty_file", [] { return std::string(); }},
      {"only_comments", [] { return std::string("# nothing\n# here\n"); }},
      {"section_without_name", [] { return read_file(cases + "/base.ini") + "\n[type]\ndensity = 1\n"; }},
      {"five_thousand_inserts", [] {
         std::string s = read_file(cases + "/base.ini");
         for (int k = 0; k < 5000; ++k)
           s += "\n[insert.i" + std::to_string(k) +
                "]\ntype = a\ncount = 1\nregion_lo = 0,0,0\nregion_hi = 0.02,0.02,0.02\ntime = 1\n";
         return s;
       }},
      {"no_end", [] { return text_with("base.ini", "steps = 40", ""); }},
      {"domain_no_lo", [] { return text_with("base.ini", "lo = 0, 0, 0", ""); }},
      {"fluid_without_drag", [] { return text_with("gas.ini", "[drag]\nmodel = gidaspow", ""); }},
      {"d_v_tiny", [] { return read_file(cases + "/base.ini") + "\n[type.b]\nd_v = 1e-300\ndensity = 2500\n"; }},
      {"type_without_density", [] { return read_file(cases + "/base.ini") + "\n[type.b]\nsemi_axes = 0.001,0.001,0.001\n"; }},
      {"particle_a", [] { return read_file(cases + "/base.ini") + "\n[particle.a]\ntype = a\nposition = 0.015, 0.015, 0.015\n"; }},
      {"no_contact", [] { return text_with("base.ini", "[contact]\nmodel = hertz-mindlin", ""); }},
      {"series_prefix_escape", [] { return read_file(cases + "/base.ini") + "\n[output.s2]\nwriter = series\nprefix = \x1b[31m\n"; }},
  };
  return g;
}

// Replaces {cases}, {out}, {tmp} and {gen:NAME} (a file or folder made in tmp).
std::string expand(std::string arg, const std::string& tmp) {
  const std::map<std::string, std::string> plain = {{"{cases}", cases}, {"{out}", tmp + "/out"}, {"{tmp}", tmp}};
  for (const auto& [key, value] : plain)
    for (auto at = arg.find(key); at != std::string::npos; at = arg.find(key)) arg.replace(at, key.size(), value);
  const auto at = arg.find("{gen:");
  if (at == std::string::npos) return arg;
  const auto end = arg.find('}', at);
  const std::string name = arg.substr(at + 5, end - at - 5);
  std::string path;
  if (name == "broken_plugin_dir") {  // a file named like a plugin that is no shared library
    path = tmp + "/plugins";
    fs::create_directories(path);
    write_file(path + "/ovoid-hertz-mindlin.so", "not a shared library\n");
  } else {
    const auto g = generators().find(name);
    if (g == generators().end()) throw std::runtime_error("no generator " + name);
    path = tmp + "/" + name + ".ini";
    write_file(path, g->second());
  }
  return arg.replace(at, end - at + 1, path);
}

std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> out;
  for (fs::recursive_directory_iterator it(dir), end; it != end; ++it)
    out.insert(fs::relative(it->path(), dir).string());
  return out;
}

struct Result {
  int status = -1;
  std::string text;  // stdout then stderr
  double seconds = 0;
};

// Runs bin/ovoid in cwd with a 20 s alarm (SIGALRM ends a hang).
Result run_in(const std::string& cwd, const std::vector<std::string>& args, const std::string& logs) {
  const std::string out = logs + "/stdout", err = logs + "/stderr";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(126);
    std::vector<char*> argv;
    // OVOID_HOSTILE_BINARY: replay the corpus against another build's ovoid
    // (to see which cases an older version fails).
    const char* other = std::getenv("OVOID_HOSTILE_BINARY");
    const std::string bin = other ? other : ovoid::testing::ovoid_binary();
    argv.push_back(const_cast<char*>(bin.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr)) _exit(127);
    alarm(20);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  Result r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.text = read_file(out) + read_file(err);
  return r;
}

// A NaN or inf written as text ("nan", "-inf", "inf", "infinity", any case)
// as a word of its own. A plain scan: std::regex recurses per character and
// overflows the stack on megabytes.
bool has_non_finite(const std::string& text) {
  const auto word_char = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; };
  for (std::size_t k = 0; k < text.size();) {
    if (!std::isalpha(static_cast<unsigned char>(text[k]))) { ++k; continue; }
    std::size_t end = k;
    while (end < text.size() && word_char(text[end])) ++end;
    std::string w = text.substr(k, end - k);
    for (auto& ch : w) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if ((k == 0 || !word_char(text[k - 1])) && (w == "nan" || w == "inf" || w == "infinity")) return true;
    k = end;
  }
  return false;
}

std::vector<std::string> problems_of(const Case& c, const Result& r, const std::string& tmp,
                                     const std::set<std::string>& before) {
  std::vector<std::string> p;
  if (r.status != c.status) p.push_back("exit status " + std::to_string(r.status) + ", expected " + std::to_string(c.status));
  // Messages are matched up to 16 kB (std::regex overflows the stack on
  // megabytes; a longer message fails the line-length check below anyway).
  // A value given with --set is named "[run] dt (from --set)": the regex may leave that out.
  const std::string head = r.text.substr(0, 16384);
  const std::string plain = std::regex_replace(head, std::regex(" \\(from --set\\)"), "");
  if (!std::regex_search(head, std::regex(c.regex)) && !std::regex_search(plain, std::regex(c.regex)))
    p.push_back("message does not match /" + c.regex + "/");
  if (r.text.size() > 16384) p.push_back("message of " + std::to_string(r.text.size()) + " bytes");
  for (const auto& f : listing(tmp))
    if (!before.count(f) && f != "out" && f.rfind("out/", 0) != 0) p.push_back("wrote " + f + " outside --out");
  if (fs::is_directory(tmp + "/out"))
    for (fs::recursive_directory_iterator it(tmp + "/out"), end; it != end; ++it)
      if (fs::is_regular_file(it->path()) && it->path().extension() != ".ovoid" &&
          has_non_finite(read_file(it->path().string())))
        p.push_back(it->path().filename().string() + " holds NaN or inf");
  std::size_t line = 0;
  for (char ch : r.text) {
    const auto u = static_cast<unsigned char>(ch);
    if ((u < 0x20 && ch != '\n' && ch != '\t') || u == 0x7f) {
      p.push_back("message holds control character " + std::to_string(u));
      break;
    }
    line = ch == '\n' ? 0 : line + 1;
    if (line > 4000) {
      p.push_back("message has a line over 4000 bytes");
      break;
    }
  }
  return p;
}

TEST(HostileCorpus, EveryCaseIsAnsweredAsExpected) {
  const std::vector<Case> all = read_manifests();
  ASSERT_GE(all.size(), 100u) << "the corpus shrank";
  const std::set<std::string> corpus_before = listing(corpus);
  int failed = 0;
  double total = 0;
  for (const auto& c : all) {
    const std::string tmp = ovoid::testing::temp_dir("hostile-" + c.name);
    const std::string logs = ovoid::testing::temp_dir("hostile-log");
    std::vector<std::string> args;
    for (const auto& a : c.args) args.push_back(expand(a, tmp));
    const std::set<std::string> before = listing(tmp);
    const Result r = run_in(tmp, args, logs);
    total += r.seconds;
    const auto problems = problems_of(c, r, tmp, before);
    if (!problems.empty()) {
      ++failed;
      std::string head = r.text.substr(0, 600);
      ADD_FAILURE() << c.where << " " << c.name << ": " << ::testing::PrintToString(problems) << "\n  output: " << head;
    }
    fs::remove_all(tmp);
    fs::remove_all(logs);
  }
  EXPECT_EQ(listing(corpus), corpus_before) << "a case wrote into the corpus folder";
  std::cout << all.size() << " cases, " << all.size() - failed << " answered as expected, " << failed
            << " not; " << total << " s of runs\n";
}

}  // namespace
