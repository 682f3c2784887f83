// The option parsing every magfx command shares (options.hpp).
#include "options.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "magfx/analysis/parallel_for.hpp"
#include "magfx/ref/number_text.hpp"

namespace magfx::app {

std::uint64_t parse_whole_number(const std::string& option, const std::string& text,
                                 std::uint64_t lo, std::uint64_t hi) {
  const std::string shown = ref::shown_text(text);
  std::uint64_t n = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  const auto r = std::from_chars(b, e, n);
  const bool digits = !text.empty() && std::isdigit(static_cast<unsigned char>(text[0])) != 0;
  if (!digits || r.ptr != e || (r.ec != std::errc{} && r.ec != std::errc::result_out_of_range))
    throw std::invalid_argument("--" + option + " '" + shown + "': not a whole number" +
                                (text.starts_with('-') ? " (it must not be negative)" : ""));
  if (r.ec == std::errc::result_out_of_range || n < lo || n > hi)
    throw std::invalid_argument("--" + option + " " + shown + ": must be " + std::to_string(lo) +
                                ".." + std::to_string(hi));
  return n;
}

shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos)
    throw std::invalid_argument("--shard '" + ref::shown_text(text) + "': expected i/n, e.g. 0/4");
  const std::uint64_t n = parse_whole_number("shard", text.substr(slash + 1), 1, max_shards);
  const std::uint64_t i = parse_whole_number("shard", text.substr(0, slash), 0, max_shards - 1);
  if (i >= n) throw std::invalid_argument("--shard " + text + ": need 0 <= i < n");
  return {static_cast<int>(i), static_cast<int>(n)};
}

std::string cli_value(const std::string& option, const std::string& value) {
  std::string v = value;
  std::replace(v.begin(), v.end(), '_', '-');
  if (v != value)
    std::fprintf(stderr, "magfx: warning: --%s %s is deprecated, write %s\n", option.c_str(),
                 value.c_str(), v.c_str());
  return v;
}

int default_threads(unsigned limit) {
  return static_cast<int>(std::max(1U, std::min(limit, std::thread::hardware_concurrency())));
}

command_options::command_options(const std::string& caption) : desc_(caption) {
  desc_.add_options()("help,h", "show this help");
}

command_options& command_options::spec(std::string* name, const std::string& what, bool required) {
  auto* v = po::value(name);
  if (required) v->required();
  if (!required && !name->empty()) v->default_value(*name);
  desc_.add_options()("spec", v, what.c_str());
  return *this;
}

command_options& command_options::specs(const std::string& what) {
  desc_.add_options()("spec", po::value<std::vector<std::string>>()->composing(), what.c_str());
  return *this;
}

command_options& command_options::seed(std::uint64_t* seed, std::uint64_t default_seed,
                                       const std::string& what) {
  *seed = default_seed;
  desc_.add_options()("seed", whole_number<std::uint64_t>("seed", seed, 0, UINT64_MAX),
                      what.c_str());
  return *this;
}

command_options& command_options::count(std::uint64_t* count, std::uint64_t default_count,
                                        const std::string& what) {
  *count = default_count;
  desc_.add_options()("count", whole_number<std::uint64_t>("count", count, 1, max_count),
                      what.c_str());
  return *this;
}

command_options& command_options::count(std::optional<std::uint64_t>* count,
                                        const std::string& what) {
  desc_.add_options()("count", whole_number<std::uint64_t>("count", count, 1, max_count),
                      what.c_str());
  return *this;
}

command_options& command_options::shard(const std::string& what) {
  desc_.add_options()("shard", po::value<std::string>(), what.c_str());
  return *this;
}

command_options& command_options::threads(int* threads, int default_threads) {
  *threads = default_threads;
  // parallel_for's limit, so that every --threads is refused by the same rule and message.
  desc_.add_options()("threads",
                      whole_number<int>("threads", threads, 1, analysis::max_parallel_threads),
                      "worker threads");
  return *this;
}

command_options& command_options::out(std::string* path, const std::string& what, bool required) {
  auto* v = po::value(path);
  if (required) v->required();
  desc_.add_options()("out", v, what.c_str());
  return *this;
}

command_options& command_options::json(std::string* path, const std::string& what) {
  desc_.add_options()("json", po::value(path), what.c_str());
  return *this;
}

command_options& command_options::deprecated(const std::string& old_name,
                                             const std::string& new_name) {
  deprecated_.emplace_back(old_name, new_name);
  return *this;
}

bool command_options::parse(std::vector<std::string> args) {
  // Old option names become the new ones before parsing, with a warning.
  for (std::size_t i = 1; i < args.size(); ++i)
    for (const auto& [old_name, new_name] : deprecated_) {
      const std::string o = "--" + old_name;
      if (args[i] != o && args[i].rfind(o + "=", 0) != 0) continue;
      std::fprintf(stderr, "magfx %s: warning: %s is deprecated, write --%s\n", args[0].c_str(),
                   o.c_str(), new_name.c_str());
      args[i] = "--" + new_name + args[i].substr(o.size());
    }
  std::vector<const char*> av;
  for (const auto& a : args) av.push_back(a.c_str());
  po::store(po::parse_command_line(static_cast<int>(av.size()), av.data(), desc_), vm_);
  if (has("help")) {
    std::cout << desc_ << "\n";
    return false;
  }
  po::notify(vm_);
  return true;
}

shard command_options::get_shard() const {
  return has("shard") ? parse_shard(get<std::string>("shard")) : magfx::app::shard{};
}

std::string command_options::help() const {
  std::ostringstream os;
  os << desc_;
  return os.str();
}

}  // namespace magfx::app
