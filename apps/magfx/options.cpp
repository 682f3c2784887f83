// The option parsing every magfx command shares (options.hpp).
#include "options.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace magfx::app {

shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const char* b = text.data();
  const char* e = b + text.size();
  shard s{-1, -1};
  const bool has_slash = slash != std::string::npos;
  const auto r1 = std::from_chars(b, has_slash ? b + slash : e, s.index);
  const auto r2 = has_slash ? std::from_chars(b + slash + 1, e, s.count) : r1;
  if (!has_slash || r1.ec != std::errc{} || r2.ec != std::errc{} || r1.ptr != b + slash ||
      r2.ptr != e)
    throw std::invalid_argument("--shard '" + text + "': expected i/n, e.g. 0/4");
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw std::invalid_argument("--shard " + text + ": need 0 <= i < n");
  return s;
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
  desc_.add_options()("seed", po::value(seed)->default_value(default_seed), what.c_str());
  return *this;
}

command_options& command_options::count(std::uint64_t* count, std::uint64_t default_count,
                                        const std::string& what) {
  desc_.add_options()("count", po::value(count)->default_value(default_count), what.c_str());
  return *this;
}

command_options& command_options::count(std::string* count, const std::string& what) {
  desc_.add_options()("count", po::value(count), what.c_str());
  return *this;
}

command_options& command_options::shard(const std::string& what) {
  desc_.add_options()("shard", po::value<std::string>(), what.c_str());
  return *this;
}

command_options& command_options::threads(int* threads, int default_threads) {
  desc_.add_options()("threads", po::value(threads)->default_value(default_threads),
                      "worker threads");
  threads_ = threads;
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
  if (threads_ != nullptr && *threads_ < 1)
    throw std::invalid_argument("--threads must be at least 1");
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
