// turner-stack-depth: the deepest static stack use of a firmware image, from the call-graph
// files GCC writes with -fcallgraph-info=su (one .ci per object, VCG format).
//
// For each root (main, interrupt handlers) it follows the call edges and reports the path
// that needs the most stack, summing each function's frame from -fstack-usage. Calls it
// cannot follow are listed rather than guessed: functions without a frame size (library
// code built without the flag), indirect calls, and recursion. The worst case of the image is
// the deepest path of main plus the deepest interrupt path plus the exception frame the core
// pushes (26 words when the FPU context is stacked, which lazy stacking reserves).
#include <cxxabi.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Function {
  std::string label;
  std::optional<long> frame_bytes;  // absent: no .ci defines it
  bool dynamic = false;
  std::set<std::string> callees;
};

struct Path {
  long bytes = 0;
  std::vector<std::string> chain;
};

class CallGraph {
 public:
  bool load(const std::string& path) {
    std::ifstream in(path);
    if (!in) return false;
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    static const std::regex node(R"re(node: \{ title: "([^"]+)" label: "([^"]*)")re");
    static const std::regex edge(R"re(edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)")re");
    static const std::regex frame(R"re(\\n([0-9]+) bytes \(([a-z,]+)\))re");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), node); it != std::sregex_iterator(); ++it) {
      Function& f = functions_[(*it)[1]];
      const std::string label = (*it)[2];
      std::smatch m;
      if (std::regex_search(label, m, frame)) {
        f.frame_bytes = std::stol(m[1]);
        f.dynamic = m[2].str().find("dynamic") != std::string::npos && m[2].str().find("bounded") == std::string::npos;
        f.label = label.substr(0, label.find("\\n"));
      }
    }
    for (auto it = std::sregex_iterator(s.begin(), s.end(), edge); it != std::sregex_iterator(); ++it) {
      functions_[(*it)[1]].callees.insert((*it)[2]);
    }
    return true;
  }

  bool has(const std::string& name) const { return functions_.count(name) != 0; }

  Path deepest(const std::string& name) {
    std::set<std::string> active;
    return walk(name, active);
  }

  const std::set<std::string>& unknown() const { return unknown_; }
  const std::set<std::string>& indirect() const { return indirect_; }
  const std::set<std::string>& recursive() const { return recursive_; }
  const std::set<std::string>& dynamic() const { return dynamic_; }

  std::string display(const std::string& name) const {
    const auto it = functions_.find(name);
    if (it != functions_.end() && !it->second.label.empty()) return it->second.label;
    int status = 0;
    char* demangled = abi::__cxa_demangle(name.c_str(), nullptr, nullptr, &status);
    std::string out = status == 0 && demangled != nullptr ? demangled : name;
    std::free(demangled);
    return out;
  }

 private:
  Path walk(const std::string& name, std::set<std::string>& active) {
    if (name == "__indirect_call") return {};
    if (const auto it = memo_.find(name); it != memo_.end()) return it->second;
    auto found = functions_.find(name);
    if (found == functions_.end() || !found->second.frame_bytes) found = find_alias(name);
    if (found == functions_.end() || !found->second.frame_bytes) {
      unknown_.insert(name);
      return Path{0, {name + " (?)"}};
    }
    const Function& f = found->second;
    if (f.dynamic) dynamic_.insert(name);
    active.insert(name);
    Path best;
    for (const std::string& callee : f.callees) {
      if (callee == "__indirect_call") {
        indirect_.insert(name);
        continue;
      }
      if (active.count(callee) != 0) {
        recursive_.insert(callee);
        continue;
      }
      Path p = walk(callee, active);
      if (p.bytes > best.bytes || best.chain.empty()) best = std::move(p);
    }
    active.erase(name);
    Path result{*f.frame_bytes + best.bytes, {name}};
    result.chain.insert(result.chain.end(), best.chain.begin(), best.chain.end());
    memo_[name] = result;
    return result;
  }

  // GCC emits one body for a class's complete (C1/D1) and base (C2/D2) constructor or
  // destructor and names only one in the call graph; calls may name the other.
  std::map<std::string, Function>::iterator find_alias(const std::string& name) {
    for (const auto& [from, to] : {std::pair{"C1E", "C2E"}, {"C2E", "C1E"}, {"D1E", "D2E"}, {"D2E", "D1E"}}) {
      const auto at = name.find(from);
      if (at == std::string::npos) continue;
      std::string other = name;
      other.replace(at, 3, to);
      const auto it = functions_.find(other);
      if (it != functions_.end() && it->second.frame_bytes) return it;
    }
    return functions_.end();
  }

  std::map<std::string, Function> functions_;
  std::map<std::string, Path> memo_;
  std::set<std::string> unknown_, indirect_, recursive_, dynamic_;
};

std::string join(const std::set<std::string>& names, const CallGraph& graph) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + graph.display(n);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string image = "image";
  std::vector<std::string> roots;
  CallGraph graph;
  int files = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--image" && i + 1 < argc) {
      image = argv[++i];
    } else if (arg == "--root" && i + 1 < argc) {
      roots.emplace_back(argv[++i]);
    } else if (!graph.load(arg)) {
      std::fprintf(stderr, "turner-stack-depth: cannot read call graph %s\n", arg.c_str());
      return 2;
    } else {
      ++files;
    }
  }
  if (files == 0 || roots.empty()) {
    std::fprintf(stderr, "usage: turner-stack-depth [--image NAME] --root FUNCTION... FILE.ci...\n");
    return 2;
  }
  constexpr long kExceptionFrameBytes = 26 * 4 + 4;  // FPU context plus alignment padding
  long thread_bytes = 0;
  long interrupt_bytes = 0;
  for (const std::string& root : roots) {
    if (!graph.has(root)) continue;
    const Path p = graph.deepest(root);
    std::string chain;
    for (const auto& f : p.chain) chain += (chain.empty() ? "" : " > ") + graph.display(f);
    std::printf("-- %s: deepest stack from %s: %ld B: %s\n", image.c_str(), root.c_str(), p.bytes, chain.c_str());
    if (root == "main") {
      thread_bytes = p.bytes;
    } else {
      interrupt_bytes = std::max(interrupt_bytes, p.bytes + kExceptionFrameBytes);
    }
  }
  std::printf("-- %s: worst-case stack %ld B (main %ld B + deepest interrupt with exception frame %ld B)",
              image.c_str(), thread_bytes + interrupt_bytes, thread_bytes, interrupt_bytes);
  if (!graph.unknown().empty())
    std::printf("; plus library calls without frame data: %s", join(graph.unknown(), graph).c_str());
  if (!graph.indirect().empty()) std::printf("; indirect calls in: %s", join(graph.indirect(), graph).c_str());
  if (!graph.recursive().empty()) std::printf("; RECURSION through: %s", join(graph.recursive(), graph).c_str());
  if (!graph.dynamic().empty()) std::printf("; unbounded dynamic frames in: %s", join(graph.dynamic(), graph).c_str());
  std::printf("\n");
  return 0;
}
