// The option parsing every magfx command shares (Boost.Program_options): one spelling and one
// behaviour for help, --spec, --seed, --shard, --threads, --count, --out and --json, deprecated
// spellings of options and of mode values, and one parser of --shard i/n.
#pragma once

#include <boost/program_options.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace magfx::app {

namespace po = boost::program_options;

/// Part i of n of a sweep (--shard i/n).
struct shard {
  int index = 0, count = 1;
};

/// Parses "i/n" with 0 <= i < n <= max_shards; throws std::invalid_argument naming the value
/// otherwise.
shard parse_shard(const std::string& text);
inline constexpr std::uint64_t max_shards = 1000000;

/// The value of an unsigned whole-number option --`option`: decimal digits only, so "-1" is
/// refused instead of being read as 2^64 - 1, and within lo..hi. Throws std::invalid_argument
/// "--option 'TEXT': not a whole number" or "--option N: must be lo..hi". The one rule of every
/// count, width, seed and thread option.
std::uint64_t parse_whole_number(const std::string& option, const std::string& text,
                                 std::uint64_t lo, std::uint64_t hi);

/// A Program_options value for such an option: read as text, checked by parse_whole_number when
/// command_options::parse() stores it into *target.
template <class T>
po::typed_value<std::string>* whole_number(const std::string& option, T* target, T lo, T hi) {
  static_assert(std::is_integral_v<T>);
  auto* v = po::value<std::string>()->default_value(std::to_string(*target));
  v->notifier([=](const std::string& text) {
    *target = static_cast<T>(parse_whole_number(option, text, static_cast<std::uint64_t>(lo),
                                                static_cast<std::uint64_t>(hi)));
  });
  return v;
}
/// The same without a default: *target stays nullopt unless the option is given.
template <class T>
po::typed_value<std::string>* whole_number(const std::string& option, std::optional<T>* target,
                                           T lo, T hi) {
  static_assert(std::is_integral_v<T>);
  auto* v = po::value<std::string>();
  v->notifier([=](const std::string& text) {
    *target = static_cast<T>(parse_whole_number(option, text, static_cast<std::uint64_t>(lo),
                                                static_cast<std::uint64_t>(hi)));
  });
  return v;
}

/// The largest --count a command takes: more is a typo, not a run anyone waits for.
inline constexpr std::uint64_t max_count = 1000000000000;

/// A mode value in the CLI spelling (words joined by '-', e.g. half-to-even); the old spelling
/// with '_' is accepted with a deprecation warning on stderr naming `option`.
std::string cli_value(const std::string& option, const std::string& value);

/// One command's options: add them through add(), then parse(). Every command gets -h/--help, and
/// old option names (e.g. --samples for --count) keep working with a one-line warning.
class command_options {
 public:
  explicit command_options(const std::string& caption);

  po::options_description_easy_init add() { return desc_.add_options(); }

  // The shared options, spelled and described the same in every command.
  command_options& spec(std::string* name, const std::string& what, bool required = true);
  command_options& specs(const std::string& what);  // repeatable --spec, read with get<>()
  command_options& seed(std::uint64_t* seed, std::uint64_t default_seed, const std::string& what);
  command_options& count(std::uint64_t* count, std::uint64_t default_count,
                         const std::string& what);
  command_options& count(std::optional<std::uint64_t>* count,
                         const std::string& what);  // no default
  command_options& shard(const std::string& what);  // read with get_shard()
  command_options& threads(int* threads, int default_threads);
  command_options& out(std::string* path, const std::string& what, bool required = true);
  command_options& json(std::string* path, const std::string& what);

  /// `old_name` (without dashes) is the deprecated spelling of `new_name`.
  command_options& deprecated(const std::string& old_name, const std::string& new_name);

  /// Parses argv (argv[0] is the command name). Prints the help and returns false when -h/--help
  /// is given; otherwise checks required options and stores the values (notify) and returns true.
  bool parse(int argc, char** argv) { return parse(std::vector<std::string>(argv, argv + argc)); }
  bool parse(std::vector<std::string> args);  // args[0] is the command name

  [[nodiscard]] bool has(const std::string& name) const { return vm_.count(name) != 0; }
  template <class T>
  [[nodiscard]] T get(const std::string& name) const {
    return vm_[name].as<T>();
  }
  /// --shard if given, else the whole sweep (0/1).
  [[nodiscard]] magfx::app::shard get_shard() const;
  /// The help text (caption and options).
  [[nodiscard]] std::string help() const;

 private:
  po::options_description desc_;
  std::vector<std::pair<std::string, std::string>> deprecated_;
  po::variables_map vm_;
};

/// Default worker threads: the hardware's, at most `limit`, at least one.
int default_threads(unsigned limit);

}  // namespace magfx::app
