// A file written so that a failed run leaves no half-written file and every write error is
// reported with the path: the bytes go to a temporary file beside the target, renamed over it by
// commit(); without commit() (an exception) the temporary file is removed. A target that exists
// and is not a regular file (a device such as /dev/full or /dev/stdout, a pipe) is written in
// place, since it cannot be replaced.
//
//   magfx::ref::output_file f("out.txt");
//   f.stream() << "text\n";      // or f.write(bytes)
//   f.commit();                  // throws std::runtime_error("out.txt: write failed: No space
//   ...")
#pragma once

#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace magfx::ref {

/// What to do when the target path is a symbolic link.
enum class link_rule {
  follow,  ///< write the file it points to (an explicitly named single output file)
  refuse,  ///< throw: a file inside an output folder is never replaced through a link
};

class output_file {
 public:
  /// Opens the temporary file (or the device); throws std::runtime_error naming `path`.
  explicit output_file(std::string path, link_rule links = link_rule::follow);
  ~output_file();
  output_file(const output_file&) = delete;
  output_file& operator=(const output_file&) = delete;

  /// A buffered stream into the file; a failed write shows in commit() or close().
  [[nodiscard]] std::ostream& stream();
  void write(std::string_view bytes);
  /// Flushes and closes (the file keeps its temporary name); throws on any write error so far.
  void close();
  /// close(), then the temporary file replaces the target.
  void commit();
  [[nodiscard]] const std::string& path() const noexcept { return path_; }

 private:
  struct impl;
  std::string path_;
  std::unique_ptr<impl> p_;
};

/// A command's input file, by option name ("in") and path (empty: not given).
struct named_input {
  std::string option, path;
};

/// Throws std::invalid_argument when the output `out` (given as --`out_option`) is the same file
/// (std::filesystem::equivalent, so links and other spellings count) as one of the inputs:
/// writing it would replace the input. Called before anything is written.
void refuse_output_over_input(const std::string& out_option, const std::string& out,
                              const std::vector<named_input>& inputs);

/// Replaces `path` with `text` through an output_file.
void write_file(const std::string& path, std::string_view text,
                link_rule links = link_rule::follow);

}  // namespace magfx::ref
