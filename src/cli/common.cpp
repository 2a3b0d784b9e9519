#include "common.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <fstream>
#include <sstream>

namespace heed::cli {

namespace detail {

namespace {
std::string number_words(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e18) return fmt::format("{:.0f}", v);
  return fmt::format("{}", v);
}
}  // namespace

std::string range_words(double lo, double hi) {
  return fmt::format("between {} and {}", number_words(lo), number_words(hi));
}

std::string range_words(std::uint64_t lo, std::uint64_t hi) { return fmt::format("between {} and {}", lo, hi); }

std::string check_whole(const std::string& name, const std::string& text, std::uint64_t lo, std::uint64_t hi) {
  const std::string range = range_words(lo, hi);
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) {
    const bool negative = text.size() > 1 && text.front() == '-' &&
                          text.find_first_not_of("0123456789", 1) == std::string::npos;
    if (negative) return fmt::format("{} must be {}, not {}", name, range, text);
    return fmt::format("{} must be a whole number {}, not '{}'", name, range, text);
  }
  const auto first = text.find_first_not_of('0');
  const std::string v = first == std::string::npos ? "0" : text.substr(first);
  const std::string top = std::to_string(hi), bottom = std::to_string(lo);
  // Compared as digit strings: no conversion can overflow.
  auto less = [](const std::string& a, const std::string& b) { return a.size() != b.size() ? a.size() < b.size() : a < b; };
  if (less(v, bottom) || less(top, v)) return fmt::format("{} must be {}, not {}", name, range, text);
  return {};
}

std::string check_real(const std::string& name, const std::string& text, double lo, double hi) {
  const std::string range = range_words(lo, hi);
  errno = 0;
  char* end = nullptr;
  const double v = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || std::isspace(static_cast<unsigned char>(text.front())) ||
      !std::isfinite(v))
    return fmt::format("{} must be a number {}, not '{}'", name, range, text);
  if (!(v >= lo && v <= hi)) return fmt::format("{} must be {}, not {}", name, range, text);
  return {};
}

}  // namespace detail

void add_assembly_option(CLI::App& app, std::string& spec) {
  spec = defaults::kAssembly;
  std::string names;
  for (const auto& n : builtin_assembly_names()) names += (names.empty() ? "" : ", ") + n;
  app.add_option("-a,--assembly", spec, fmt::format("A built-in assembly ({}) or a TOML file", names))
      ->capture_default_str();
}

void add_physics_option(CLI::App& app, std::string& physics) {
  app.add_option("--physics", physics,
                 "known: the learner is shaped by the assembly's physics, so its plan is one the cell can build; "
                 "told: the paper's setting, the worker must tell the physics too")
      ->check(CLI::IsMember({"known", "told"}, CLI::ignore_case))
      ->capture_default_str();
}

void add_pace_option(CLI::App& app, double& pace) {
  const std::string range = fmt::format("0, or between {} and {}", detail::number_words(defaults::kMinPace),
                                        detail::number_words(defaults::kMaxPace));
  CLI::Option* opt = app.add_option(
      "--pace", pace, fmt::format("Training episodes per second (the paper's 0.1 s per episode is 10); 0 = full speed ({})", range));
  opt->check(CLI::Validator(
      [range](std::string& text) {
        const bool number = detail::check_real("--pace", text, 0.0, defaults::kMaxPace).empty();
        const double v = number ? std::strtod(text.c_str(), nullptr) : 0.0;
        if (!number || (v > 0.0 && v < defaults::kMinPace))
          throw OptionError(fmt::format("--pace must be {}, not {}", range, text));
        return std::string();
      },
      "", ""));
  opt->capture_default_str();
}

std::optional<Assembly> load_or_report(const std::string& spec, Io& io) {
  auto a = load_assembly(spec);
  if (!a) {
    fmt::print(io.err, "heed: {}\n", format_as(a.error()));
    return std::nullopt;
  }
  return std::move(a).value();
}

bool find_in_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':'))
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
  return false;
}

bool output_possible(const std::string& option, const std::string& path, Io& io) {
  if (path == "-") return true;
  namespace fs = std::filesystem;
  auto refuse = [&](const std::string& why) {
    fmt::print(io.err, "heed: {} {}: {}\n", option, path, why);
    return false;
  };
  // Write bits as well as access(2): root may write anywhere, but a file or directory
  // marked read-only is respected.
  auto read_only = [](const fs::path& p) {
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) return false;
    return (st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 || ::access(p.c_str(), W_OK) != 0;
  };
  if (path.empty()) return refuse("the file name is empty");
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (fs::exists(st)) {
    if (fs::is_directory(st)) return refuse("is a directory, not a file");
    if (read_only(path)) return refuse("the file is read-only");
    return true;
  }
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  const auto dst = fs::status(dir, ec);
  if (!fs::exists(dst)) return refuse(fmt::format("the directory {} does not exist", dir.string()));
  if (!fs::is_directory(dst)) return refuse(fmt::format("{} is not a directory", dir.string()));
  if (read_only(dir)) return refuse(fmt::format("the directory {} is read-only", dir.string()));
  return true;
}

bool write_text_file(const std::string& path, const std::string& text, Io& io) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
  f.close();
  if (!f) {
    fmt::print(io.err, "heed: {}: cannot write the file\n", path);
    return false;
  }
  return true;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::function<void(std::size_t, std::size_t)> progress_bar(Io& io, const char* unit) {
  if (io.err_fd < 0 || ::isatty(io.err_fd) != 1) return {};
  return [&io, unit](std::size_t done, std::size_t total) {
    const std::size_t width = 40, fill = total == 0 ? width : done * width / total;
    fmt::print(io.err, "\r[{}{}] {}/{} {}", std::string(fill, '#'), std::string(width - fill, ' '), done, total, unit);
    if (done == total) fmt::print(io.err, "\n");
    io.err.flush();
  };
}

bool plot_possible(const std::string& output, Io& io) {
  if (!output.ends_with(".svg") && !output.ends_with(".png")) {
    fmt::print(io.err, "heed: --plot {}: the plot file must end in .svg or .png\n", output);
    return false;
  }
  if (!find_in_path("gnuplot")) {
    fmt::print(io.err, "heed: --plot needs gnuplot, which is not on PATH (Debian: apt-get install gnuplot-nox)\n");
    return false;
  }
  return true;
}

bool run_gnuplot(const std::string& script, const std::string& output, Io& io) {
  const std::string path = output + ".gp";
  if (!write_text_file(path, script, io)) return false;
  const int rc = std::system(fmt::format("gnuplot {} 2>&1", shell_quote(path)).c_str());
  if (rc != 0) {
    fmt::print(io.err, "heed: gnuplot failed on {} (status {})\n", path, rc);
    return false;
  }
  return true;
}


}  // namespace heed::cli
