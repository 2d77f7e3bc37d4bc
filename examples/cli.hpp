#pragma once
// Support for hosm's example programs (paper_figures, accuracy_order, law_comparison): a small
// command-line parser for `--name VALUE` or `--name=VALUE` options with strict number parsing,
// validated in full before the program computes anything; output written to a staging
// directory inside --out and renamed into place only when everything succeeded; and the
// PASS/FAIL table of the paper's claims.
//
// Exit statuses (every message is one line, "<program>: error: <what>"):
//   0  success
//   1  an unexpected internal error
//   2  a bad command line or setting (nothing was computed or written)
//   3  an I/O error (the path and the OS error are named; --out keeps its previous contents)
//   4  a run diverged (non-finite σ; the scenario or law is named; nothing is written)

#include "hosm/paper/scenarios.hpp"

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <unistd.h>

namespace hosm::examples {

/// Exit statuses of the example programs (see the top of this file).
inline constexpr int status_usage = 2;
inline constexpr int status_io = 3;
inline constexpr int status_diverged = 4;

/// A bad command line or setting: one line on stderr, status 2.
struct UsageError {
  std::string what;
};
/// A file or directory that cannot be created, written or renamed: status 3.
struct IoError {
  std::string what;
};
/// A run whose σ became non-finite: status 4.
struct DivergedError {
  std::string what;
};

/// `text` for a one-line message: printable ASCII as is, a backslash, newline, tab or
/// carriage return as \\, \n, \t, \r, any other byte as \xNN; cut after `limit` characters
/// of the original with "..." appended.
[[nodiscard]] inline std::string escaped(std::string_view text, std::size_t limit = 40) {
  std::string out;
  std::size_t n = 0;
  for (const char c : text) {
    if (n++ == limit) {
      out += "...";
      break;
    }
    const auto b = static_cast<unsigned char>(c);
    if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (b >= 0x20 && b < 0x7f) out += c;
    else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned>(b));
      out += hex;
    }
  }
  return out;
}

/// 'text', escaped and truncated (for messages).
[[nodiscard]] inline std::string quote_arg(std::string_view text) {
  // Appended, not `"'" + escaped(text) + "'"`: GCC 12 at -O3 reports a false -Wrestrict
  // on operator+(const char*, std::string&&), an error under -Werror.
  std::string out(1, '\'');
  out += escaped(text);
  out += '\'';
  return out;
}

/// "--name" for a message; `option` is given without the dashes.
[[nodiscard]] inline std::string dashed(std::string_view option) {
  std::string out("--");  // appended for the same reason as in quote_arg
  out += escaped(option);
  return out;
}

/// The options of one command line, as raw strings, in order.
class CommandLine {
 public:
  /// `with_value` lists the options that take a value, `flags` those that do not. Anything
  /// else starting with "--", or a bare word, is a UsageError.
  CommandLine(int argc, char** argv, const std::vector<std::string_view>& with_value,
              const std::vector<std::string_view>& flags) {
    for (int i = 1; i < argc; ++i) {
      std::string_view arg = argv[i];
      if (arg.size() < 3 || arg.substr(0, 2) != "--")
        throw UsageError{"unexpected argument " + quote_arg(arg)};
      std::string_view name = arg.substr(2);
      std::optional<std::string> value;
      if (const auto eq = name.find('='); eq != std::string_view::npos) {
        value = std::string(name.substr(eq + 1));
        name = name.substr(0, eq);
      }
      const bool takes_value = contains(with_value, name);
      if (!takes_value && !contains(flags, name))
        throw UsageError{"unknown option '" + dashed(name) + "'"};
      if (!takes_value) {
        if (value) throw UsageError{"option '" + dashed(name) + "' takes no value"};
        options_.emplace_back(std::string(name), std::string());
        continue;
      }
      if (!value) {
        if (i + 1 >= argc) throw UsageError{"option '" + dashed(name) + "' needs a value"};
        value = argv[++i];
      }
      options_.emplace_back(std::string(name), std::move(*value));
    }
  }

  [[nodiscard]] bool has(std::string_view name) const {
    for (const auto& [n, v] : options_)
      if (n == name) return true;
    return false;
  }

  /// The last value given for `name` (a later option overrides an earlier one).
  [[nodiscard]] std::optional<std::string> last(std::string_view name) const {
    std::optional<std::string> value;
    for (const auto& [n, v] : options_)
      if (n == name) value = v;
    return value;
  }

  /// Every value given for a repeatable option, in order.
  [[nodiscard]] std::vector<std::string> all(std::string_view name) const {
    std::vector<std::string> values;
    for (const auto& [n, v] : options_)
      if (n == name) values.push_back(v);
    return values;
  }

 private:
  static bool contains(const std::vector<std::string_view>& names, std::string_view name) {
    for (const auto n : names)
      if (n == name) return true;
    return false;
  }

  std::vector<std::pair<std::string, std::string>> options_;
};

/// A number as short text ("0.004", "1e-07").
[[nodiscard]] inline std::string to_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

/// True when `text` is, as a whole, a decimal floating-point literal:
/// [-] (digits [. [digits]] | . digits) [(e|E) [+|-] digits]. No hex, no inf/nan, no leading
/// '+', no space anywhere.
[[nodiscard]] inline bool is_decimal_literal(std::string_view text) noexcept {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t from = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    return i - from;
  };
  if (i < text.size() && text[i] == '-') ++i;
  std::size_t mantissa = digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == text.size();
}

/// A finite number written as a decimal literal (is_decimal_literal), the whole text; else a
/// UsageError naming the option (without its dashes in `option`).
[[nodiscard]] inline double parse_finite(std::string_view option, const std::string& text) {
  if (is_decimal_literal(text)) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() + text.size() && std::isfinite(v)) return v;
  }
  throw UsageError{dashed(option) + " must be a finite decimal number, got " + quote_arg(text)};
}

/// The value of --out as a directory path: not empty.
[[nodiscard]] inline std::filesystem::path parse_out_dir(const std::string& text) {
  if (text.empty()) throw UsageError{"--out must not be empty"};
  return text;
}

/// A finite number > 0.
[[nodiscard]] inline double parse_positive(std::string_view option, const std::string& text) {
  const double v = parse_finite(option, text);
  if (!(v > 0.0)) throw UsageError{dashed(option) + " must be > 0, got " + quote_arg(text)};
  return v;
}

/// A finite number > 0 within [lo, hi]; `range` says so in the message ("from 4 to 200 s").
[[nodiscard]] inline double parse_in_range(std::string_view option, const std::string& text,
                                           double lo, double hi, std::string_view range) {
  const double v = parse_positive(option, text);
  if (v < lo || v > hi)
    throw UsageError{dashed(option) + " must be " + std::string(range) + ", got " +
                     quote_arg(text)};
  return v;
}

/// An integer in [1, max], decimal digits only (no sign, no space).
[[nodiscard]] inline int parse_count(std::string_view option, const std::string& text,
                                     long max) {
  bool ok = !text.empty() && text.size() <= 10;
  long v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') {
      ok = false;
      break;
    }
    v = v * 10 + (c - '0');
  }
  if (!ok || v < 1 || v > max)
    throw UsageError{dashed(option) + " must be an integer from 1 to " + std::to_string(max) +
                     ", got " + quote_arg(text)};
  return static_cast<int>(v);
}

/// The number of samples t_k = k·T, k < ceil(tf/T), that SampledDataLoop::samples_until(tf)
/// gives (the same 1e-9 relative allowance), for checks made before a loop exists.
[[nodiscard]] inline double sample_count(double tf, double T) noexcept {
  const double ratio = tf / T;
  return std::ceil(ratio - 1e-9 * (ratio > 1.0 ? ratio : 1.0));
}

/// Ceilings on the size of one run of an example program, so that a mistyped --T, --tf or
/// --substeps is rejected at once instead of running for minutes or exhausting memory.
inline constexpr double max_samples_per_run = 1e7;     ///< samples (recorded traces: memory)
inline constexpr double max_substeps_per_run = 2e8;    ///< plant sub-steps (time, ~10 s)

/// Rejects a run of `samples` samples with `substeps` sub-steps each beyond the ceilings
/// (what names the run, e.g. "for smooth").
inline void require_run_size(double samples, int substeps, const std::string& what) {
  if (samples > max_samples_per_run)
    throw UsageError{"--tf/--T give " + to_text(samples) + " samples " + what +
                     ", more than the ceiling of " + to_text(max_samples_per_run)};
  if (samples * substeps > max_substeps_per_run)
    throw UsageError{"--tf/--T/--substeps give " + to_text(samples * substeps) +
                     " plant sub-steps " + what + ", more than the ceiling of " +
                     to_text(max_substeps_per_run)};
}

/// Runs `body`; maps what it throws to one line on stderr and the documented status: a
/// UsageError or a configuration error (std::invalid_argument) 2, an IoError 3, a
/// DivergedError 4, anything else 1.
[[nodiscard]] inline int run_main(const char* program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: error: %s (see --help)\n", program, e.what.c_str());
    return status_usage;
  } catch (const std::invalid_argument& e) {  // a hosm configuration error: a bad value
    std::fprintf(stderr, "%s: error: %s\n", program, escaped(e.what(), 400).c_str());
    return status_usage;
  } catch (const IoError& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what.c_str());
    return status_io;
  } catch (const DivergedError& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what.c_str());
    return status_diverged;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, escaped(e.what(), 400).c_str());
    return 1;
  }
}

/// main() of an example with options, as run_main: `parse(argc, argv, help)` reads the command
/// line into the example's Options; on --help it calls `print_help()` and returns 0, else it
/// returns `run(options)`.
template <class Parse, class PrintHelp, class Run>
[[nodiscard]] int run_main(const char* program, int argc, char** argv, Parse parse,
                           PrintHelp print_help, Run run) {
  return run_main(program, [&] {
    bool help = false;
    const auto options = parse(argc, argv, help);
    if (help) {
      print_help();
      return 0;
    }
    return run(options);
  });
}

/// "cannot <what> '<path>': <OS error>" as an IoError.
[[noreturn]] inline void io_failure(const std::string& what, const std::filesystem::path& p,
                                    int error) {
  throw IoError{"cannot " + what + " '" + escaped(p.native(), 200) + "': " +
                std::strerror(error)};
}

/// A file opened for writing, closed when it goes out of scope. Opening or closing failures
/// throw an IoError naming the path and the OS error.
class OutputFile {
 public:
  explicit OutputFile(const std::filesystem::path& path)
      : path_(path), file_(std::fopen(path.c_str(), "w")) {
    if (file_ == nullptr) io_failure("write", path_, errno);
  }
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile() {
    if (file_ != nullptr) std::fclose(file_);
  }

  [[nodiscard]] std::FILE* get() const noexcept { return file_; }

  /// Flushes and closes; throws if anything written was lost.
  void close() {
    errno = 0;
    const bool bad = std::ferror(file_) != 0;
    const int rc = std::fclose(file_);
    file_ = nullptr;
    if (bad || rc != 0) io_failure("write", path_, errno != 0 ? errno : EIO);
  }

 private:
  std::filesystem::path path_;
  std::FILE* file_;
};

/// The output directory of one run, all or nothing. Construction creates --out (and its
/// parents) if needed and a private staging directory `.partial-XXXXXX` inside it; the
/// program writes every file to `path(name)`; `commit()` renames each into --out (a rename
/// within one file system, atomic per file) and removes the staging directory. Without a
/// commit (an error, an exception), the staging directory is removed and so is --out if this
/// run created it: --out keeps exactly its previous contents. A kill leaves only the hidden
/// staging directory behind, never a partial or truncated file under its final name.
class StagedOutput {
 public:
  explicit StagedOutput(std::filesystem::path out) : out_(std::move(out)) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(out_, ec);
    if (fs::exists(st) && !fs::is_directory(st)) io_failure("use as --out", out_, ENOTDIR);
    if (!fs::exists(st)) {
      created_ = fs::create_directories(out_, ec);
      if (ec) io_failure("create the output directory", out_, ec.value());
    }
    std::string pattern = (out_ / ".partial-XXXXXX").native();
    if (::mkdtemp(pattern.data()) == nullptr) {
      const int error = errno;
      remove_created();
      io_failure("write into the output directory", out_, error);
    }
    staging_ = pattern;
  }
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  ~StagedOutput() {
    if (committed_) return;
    std::error_code ec;
    std::filesystem::remove_all(staging_, ec);
    remove_created();
  }

  /// Where to write the output file `name` (recorded for commit()).
  [[nodiscard]] std::filesystem::path path(const std::string& name) {
    names_.push_back(name);
    return staging_ / name;
  }
  /// Where `name` will be once committed (for messages).
  [[nodiscard]] std::filesystem::path final_path(const std::string& name) const {
    return out_ / name;
  }

  /// Renames every file into --out and removes the staging directory. A destination that a
  /// rename cannot replace (a directory in the way) is found before any file is moved.
  void commit() {
    for (const std::string& name : names_) {
      std::error_code ec;
      if (std::filesystem::is_directory(out_ / name, ec)) io_failure("replace", out_ / name, EISDIR);
    }
    for (const std::string& name : names_) {
      const std::filesystem::path from = staging_ / name;
      const std::filesystem::path to = out_ / name;
      if (std::rename(from.c_str(), to.c_str()) != 0) io_failure("rename into place", to, errno);
    }
    committed_ = true;
    std::error_code ec;
    std::filesystem::remove_all(staging_, ec);
  }

 private:
  void remove_created() noexcept {
    if (!created_) return;
    std::error_code ec;
    std::filesystem::remove(out_, ec);  // only if empty
  }

  std::filesystem::path out_;
  std::filesystem::path staging_;
  std::vector<std::string> names_;
  bool created_ = false;
  bool committed_ = false;
};

/// Prints a stability warning (hosm::StabilityReport) on stderr, one line per finding.
template <class Report>
void print_stability_warnings(const char* program, const std::string& what, const Report& r) {
  for (const auto& w : r.warnings)
    std::fprintf(stderr, "%s: warning: %s: %s\n", program, what.c_str(), w.c_str());
}

/// Prints the claims as a table with PASS/FAIL per claim; returns the number that failed.
inline std::size_t print_claims(const std::vector<paper::ClaimCheck>& claims) {
  std::size_t failed = 0;
  std::printf("%-10s  %-58s  %-52s  %11s  %2s %-9s  %s\n", "figure", "the paper says",
              "measured", "value", "", "bound", "result");
  for (const paper::ClaimCheck& c : claims) {
    const bool ok = c.pass();
    if (!ok) ++failed;
    std::printf("%-10.*s  %-58.*s  %-52.*s  %11.4g  %2.*s %-9.3g  %s\n",
                static_cast<int>(c.figures.size()), c.figures.data(),
                static_cast<int>(c.paper_says.size()), c.paper_says.data(),
                static_cast<int>(c.measure.size()), c.measure.data(), c.measured,
                static_cast<int>(symbol(c.relation).size()), symbol(c.relation).data(), c.bound,
                ok ? "PASS" : "FAIL");
  }
  std::printf("claims: %zu of %zu PASS\n", claims.size() - failed, claims.size());
  return failed;
}

}  // namespace hosm::examples
