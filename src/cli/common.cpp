#include "common.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace heed::cli {

void add_assembly_option(CLI::App& app, std::string& spec) {
  spec = kDefaultAssembly;
  std::string names;
  for (const auto& n : builtin_assembly_names()) names += (names.empty() ? "" : ", ") + n;
  app.add_option("-a,--assembly", spec, fmt::format("A built-in assembly ({}) or a TOML file", names))
      ->capture_default_str();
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
